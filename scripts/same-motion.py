#!/usr/bin/env python3
"""Tells whether two motion-suite records files hold the same motions, wall times aside.

usage: scripts/same-motion.py BEFORE.jsonl AFTER.jsonl

Reads records written by `./build/motion_settings --records` (or the motion suite) and compares
every (task, seed) present in both: each step's success, reason, control steps, attempts,
simulated time, the primary term after the retract and every control step's primary and total
cost. A change that should not alter what the controller does (a refactor) must leave them all
equal, since lock-step runs depend only on the seed:

  ./build/motion_settings --tasks t1,t2,t3,t4,t5,t6,t7,t8 --seeds 1 --threads 1 --base-only \\
      --records before.jsonl      # with the binary before the change, then after it
  scripts/same-motion.py before.jsonl after.jsonl

Exit status 0 when every compared seed is the same and at least one was compared, 1 otherwise.
"""
import json
import sys

IGNORED = {"wall_time_s"}


def load(path):
    out = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            row = json.loads(line)
            record = row.get("record", row)
            key = (record.get("task"), record.get("seed"), row.get("variant", ""))
            out[key] = record
    return out


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in IGNORED}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    before, after = load(argv[1]), load(argv[2])
    common = sorted(set(before) & set(after))
    differ = 0
    for key in common:
        a, b = strip(before[key]), strip(after[key])
        if a == b:
            continue
        differ += 1
        print(f"differs: task {key[0]} seed {key[1]} {key[2]}".rstrip())
        for i, (sa, sb) in enumerate(zip(a.get("steps", []), b.get("steps", []))):
            if sa != sb:
                print(f"  step {i + 1} '{sa.get('name')}': {sa.get('control_steps')} -> "
                      f"{sb.get('control_steps')} control steps, "
                      f"{sa.get('reason')} -> {sb.get('reason')}")
    only = sorted(set(before) ^ set(after))
    print(f"{len(common)} task seeds compared, {differ} differ"
          + (f"; {len(only)} in one file only" if only else ""))
    return 0 if common and differ == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
