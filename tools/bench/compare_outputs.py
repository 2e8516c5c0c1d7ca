#!/usr/bin/env python3
"""Compares the result files of two directories (same names): JSON by value (numbers must be the
same double, timing.seconds ignored), CSV cell by cell (numbers as doubles). Prints the number of
byte-identical files, the differing ones, and the largest relative difference of any number.
    tools/bench/compare_outputs.py BEFORE_DIR AFTER_DIR"""
import json, math, os, sys

worst = 0.0

def num(a, b, where):
    global worst
    if isinstance(a, float) or isinstance(b, float):
        a, b = float(a), float(b)
        if a == b or (math.isnan(a) and math.isnan(b)):
            return True
        worst = max(worst, abs(a - b) / max(abs(a), abs(b)))
        print(f"  number differs at {where}: {a!r} vs {b!r}")
        return False
    return a == b

def same(a, b, where=""):
    if isinstance(a, dict) and isinstance(b, dict):
        if list(a) != list(b):
            print(f"  keys differ at {where}: {list(a)} vs {list(b)}")
            return False
        return all(same(a[k], b[k], f"{where}.{k}") for k in a if not (where == "" and k == "timing"))
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y, f"{where}[{i}]") for i, (x, y) in enumerate(zip(a, b)))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return num(a, b, where)
    return a == b

def cell(s):
    try:
        return float(s)
    except ValueError:
        return s

before, after = sys.argv[1], sys.argv[2]
identical = differ = 0
for name in sorted(os.listdir(before)):
    pa, pb = os.path.join(before, name), os.path.join(after, name)
    ta, tb = open(pa).read(), open(pb).read()
    if ta == tb:
        identical += 1
        continue
    if name.endswith(".json"):
        ok = same(json.loads(ta), json.loads(tb))
    else:
        ra = [[cell(c) for c in l.split(",")] for l in ta.splitlines()]
        rb = [[cell(c) for c in l.split(",")] for l in tb.splitlines()]
        ok = len(ra) == len(rb) and all(len(x) == len(y) and all(
            num(u, v, f"{name}:{i}") if isinstance(u, float) and isinstance(v, float) else u == v
            for u, v in zip(x, y)) for i, (x, y) in enumerate(zip(ra, rb)))
    print(f"{name}: {'same numbers, different text' if ok else 'DIFFERENT'}")
    differ += not ok
print(f"{identical} files byte-identical, {differ} different; largest relative difference {worst:.3g}")
sys.exit(1 if differ else 0)
