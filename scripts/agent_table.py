#!/usr/bin/env python3
"""Summarises agent run folders (trace.jsonl of `replan run`) as a Markdown table.

usage: scripts/agent_table.py [--jsonl] [--rows FILE.jsonl]... RUN_DIR... > table.md

With --jsonl: one JSON line per finished run instead of the tables. With --bench-records: the
same runs as `replan bench` records (task, method, seed, success, ...), so `replan report` can
tabulate runs made one by one; a failed run's cause is its stop reason or "agent believed it
succeeded", else "not recorded" (a run summary does not keep it). --rows adds the runs of an
earlier --jsonl output (e.g. runs whose folders are gone); a run folder of the same name replaces
such a row. The commit of each run comes from its trace, else from "<run dir>.txt" beside it,
else from the config.json of the bench results folder holding it.

One row per run: task, seed, method, success by the task's predicate, the agent's verdict,
role calls (planner/perceiver/translator/verifier), motion calls, replans, whether a diagnosis
was made, simulated and wall time; then per (task, method) the success count. Reads only the
traces, so a finished run can be re-reported without re-running it.
"""
import json
import os
import sys
from collections import defaultdict


def summarise(run_dir):
    row = {"dir": run_dir, "diagnosis": False, "sim_s": 0.0, "done": False}
    with open(f"{run_dir}/trace.jsonl") as f:
        for line in f:
            e = json.loads(line)
            kind = e.get("event")
            if kind == "config":
                row.update(task=e.get("task"), seed=e.get("seed"), method=e.get("method"))
                if e.get("commit"):
                    row["commit"] = e["commit"][:7]
            elif kind == "motion":
                row["sim_s"] += e.get("result", {}).get("sim_time_s", 0.0)
            elif kind == "consensus":
                row["diagnosis"] = True
            elif kind == "run_end":
                row.update(agent=e.get("agent_success"), replans=e.get("replans"),
                           motions=e.get("motion_calls"), wall_s=e.get("wall_time_s"),
                           stop=e.get("stop_reason", ""),
                           roles={k: v.get("calls", 0) for k, v in e.get("roles", {}).items()})
            elif kind == "task_result":
                row.update(success=e.get("task_success"), done=True)
    # The lane scripts leave "<run dir>.txt" with the exit code and the commit of the binary.
    try:
        with open(f"{run_dir.rstrip('/')}.txt") as f:
            words = f.read().split()
        if "commit" in words and "commit" not in row:
            row["commit"] = words[words.index("commit") + 1]
    except OSError:
        pass
    # A bench cell: <results>/runs/<cell>, with the bench's configuration in <results>/config.json.
    if "commit" not in row:
        try:
            with open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(run_dir))), "config.json")) as f:
                row["commit"] = json.load(f).get("commit", "")[:7]
        except (OSError, ValueError):
            pass
    return row


def main(dirs):
    as_jsonl = "--jsonl" in dirs
    as_records = "--bench-records" in dirs
    dirs = [d for d in dirs if d not in ("--jsonl", "--bench-records")]
    rows = {}
    while "--rows" in dirs:
        i = dirs.index("--rows")
        with open(dirs[i + 1]) as f:
            for line in f:
                r = json.loads(line)
                r["done"] = True
                rows[r["dir"]] = r
        del dirs[i:i + 2]
    for d in dirs:
        try:
            r = summarise(d)
            rows[d.rstrip("/").split("/")[-1]] = r
        except (OSError, json.JSONDecodeError) as err:
            print(f"skipping {d}: {err}", file=sys.stderr)
    rows = [r for r in rows.values() if r["done"]]
    rows.sort(key=lambda r: (r["task"], r["method"], r["seed"]))
    if as_records:
        for r in rows:
            roles = r.get("roles", {})
            cause = "" if r["success"] else (r.get("stop") or
                                             ("agent believed it succeeded" if r.get("agent") else "not recorded"))
            print(json.dumps({"task": r["task"], "method": r["method"], "seed": r["seed"],
                              "success": bool(r["success"]), "agent_success": bool(r.get("agent")),
                              "stop_reason": r.get("stop", ""), "motion_calls": r.get("motions", 0),
                              "replans": r.get("replans", 0), "role_calls": sum(roles.values()),
                              "sim_s": r["sim_s"], "wall_s": r.get("wall_s", 0), "failure_cause": cause,
                              "commit": r.get("commit", ""),
                              "run_dir": r["dir"].rstrip("/").split("/")[-1]}, sort_keys=True))
        return
    if as_jsonl:
        for r in rows:
            r = dict(r)
            r.pop("done", None)
            r["dir"] = r["dir"].rstrip("/").split("/")[-1]
            print(json.dumps(r, sort_keys=True))
        return
    print("| task | seed | method | success | agent says | role calls (plan/perceive/translate/verify) "
          "| motion calls | replans | diagnosis | sim s | wall s | commit |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        roles = r.get("roles", {})
        calls = "/".join(str(roles.get(k, 0)) for k in ("planner", "perceiver", "translator", "verifier"))
        print(f"| {r['task']} | {r['seed']} | {r['method']} | {'yes' if r['success'] else 'no'} | "
              f"{'yes' if r.get('agent') else 'no'}{' (' + r['stop'] + ')' if r.get('stop') else ''} | "
              f"{calls} | {r.get('motions')} | {r.get('replans')} | {'yes' if r['diagnosis'] else 'no'} | "
              f"{r['sim_s']:.1f} | {r.get('wall_s', 0):.0f} | {r.get('commit', '')} |")
    totals = defaultdict(lambda: [0, 0])
    for r in rows:
        t = totals[(r["task"], r["method"])]
        t[0] += bool(r["success"])
        t[1] += 1
    print()
    print("| task | method | success |")
    print("|---|---|---|")
    for (task, method), (ok, n) in sorted(totals.items()):
        print(f"| {task} | {method} | {ok}/{n} |")


if __name__ == "__main__":
    main(sys.argv[1:])
