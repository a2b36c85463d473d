#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target from the repository's own files.

usage: make_seeds.py SOURCE_DIR OUT_DIR   (OUT_DIR/<target>/<n> files, replaced)

Seeds: reward programs from the tasks' reference solutions, the reward API's examples and the
parser's tests; predicates from task files; whole task files and scene catalogues; model answers
from the structured-output and role tests and the prompts' output formats; benchmark and
motion-suite records from docs/results.
"""
import glob
import hashlib
import os
import re
import shutil
import sys

src, out = sys.argv[1], sys.argv[2]


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def files(*patterns):
    found = []
    for p in patterns:
        found += sorted(glob.glob(os.path.join(src, p)))
    return found


CPP_STRING = re.compile(r'R"([^(\s]*)\((.*?)\)\1"|"((?:[^"\\\n]|\\.)*)"', re.S)
ESCAPES = {"n": "\n", "t": "\t", "r": "\r", '"': '"', "\\": "\\", "'": "'", "0": "\0"}


def cpp_strings(path):
    """The string literals of a C++ file, raw strings included, escapes decoded."""
    text = read(path)
    for m in CPP_STRING.finditer(text):
        if m.group(2) is not None:
            yield m.group(2)
        else:
            yield re.sub(r"\\(.)", lambda e: ESCAPES.get(e.group(1), e.group(1)), m.group(3))


def yaml_block_values(text, key):
    """Values of `key:` in a YAML text: inline scalars and `|` blocks (indentation removed)."""
    lines = text.split("\n")
    values = []
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*)(?:- )?" + key + r":\s*(.*)$", line)
        if not m:
            continue
        indent, rest = len(m.group(1)), m.group(2).strip()
        if rest in ("|", ">", "|-", ">-"):
            block = []
            for follow in lines[i + 1:]:
                if follow.strip() and len(follow) - len(follow.lstrip()) <= indent:
                    break
                block.append(follow)
            body = [b for b in block if b.strip()]
            cut = min((len(b) - len(b.lstrip()) for b in body), default=0)
            values.append("\n".join(b[cut:] for b in block).strip("\n") + "\n")
        elif rest:
            values.append(rest.strip("'\""))
    return values


def fenced_blocks(text):
    return re.findall(r"```[a-z]*\n(.*?)```", text, re.S)


seeds = {t: [] for t in ("reward_program", "predicate", "task", "catalogue", "structured", "records")}

for f in files("tasks/rc/*.solution.yaml"):
    seeds["reward_program"] += yaml_block_values(read(f), "program")
for block in fenced_blocks(read(os.path.join(src, "docs/reward-api.md"))):
    if "reward(" in block:
        seeds["reward_program"].append(block)
for f in files("tests/control/reward_program_test.cc", "tests/agent/*_test.cc"):
    seeds["reward_program"] += [s for s in cpp_strings(f) if "reward(" in s]

task_files = [f for f in files("tasks/rc/*.yaml", "tests/bench/data/*.yaml", "tests/reasoner/data/*.yaml")
              if not f.endswith(".solution.yaml")]
for f in task_files:
    seeds["task"].append(read(f))
    for key in ("success", "unlocked_while", "when"):
        seeds["predicate"] += yaml_block_values(read(f), key)
for f in files("tests/bench/predicate*_test.cc"):
    seeds["predicate"] += [s for s in cpp_strings(f) if "(" in s and len(s) < 400]

seeds["catalogue"] += [read(f) for f in files("scenes/*/catalogue.yaml")]

for f in files("tests/llm/structured_test.cc", "tests/agent/llm_roles_test.cc", "tests/agent/*_test.cc"):
    seeds["structured"] += [s for s in cpp_strings(f) if "{" in s or "[" in s]
for f in files("prompts/*.md"):
    seeds["structured"] += re.findall(r"`(\{.*?\})`", read(f))

for f in files("docs/results/*.jsonl", "docs/results/*/*.jsonl"):
    lines = read(f).splitlines(keepends=True)
    seeds["records"] += lines[:8]
    for i in range(0, min(len(lines), 40), 4):
        seeds["records"].append("".join(lines[i:i + 4]))

for target, items in seeds.items():
    d = os.path.join(out, target)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    unique = {hashlib.sha1(s.encode("utf-8", "surrogateescape")).hexdigest(): s for s in items if s}
    for name, s in unique.items():
        with open(os.path.join(d, name), "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(s)
    print(f"{target}: {len(unique)} seeds")
