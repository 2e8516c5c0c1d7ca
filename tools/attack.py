#!/usr/bin/env python3
"""Fresh attack of the issue-12 input and extreme-physics classes (docs/benchmarks.md "Hardening").

Each case runs ludingcal with -o into an empty directory and is classified: signal (exit >= 128
or negative), wrong exit code (want 2 for a refusal; 0 or 2 for a valid extreme), stray or
partial file (anything left in the directory after a non-zero exit), null / NaN in a result
(energies, restitution, capture bounds). usage: tools/attack.py BUILD/ludingcal"""
import copy, json, os, subprocess, sys, tempfile

BIN = sys.argv[1]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
base = json.load(open(os.path.join(ROOT, "cases/collide-adhesive.json")))
obl = json.load(open(os.path.join(ROOT, "cases/collide-oblique.json")))
curve = json.load(open(os.path.join(ROOT, "cases/curve-section5.json")))
target = json.load(open(os.path.join(ROOT, "cases/fit-noisy.json")))
cases = []  # (name, command, text, allowed exit codes)


def add(name, cmd, obj=None, text=None, ok=(2,)):
    cases.append((name, cmd, text if text is not None else json.dumps(obj), ok))


def edit(b, **kw):
    c = copy.deepcopy(b)
    for k, v in kw.items():
        sec, key = k.split("__")
        if v is None: c.setdefault(sec, {}).pop(key, None)
        else: c.setdefault(sec, {})[key] = v
    return c


t = json.dumps(curve)
# Input classes: nesting, duplicates, keys with control characters, UTF-8, sizes.
for d in (33, 64, 1000, 100000):
    add(f"nest [ x{d} top", "curve", text="[" * d + "]" * d)
    add(f"nest {{ x{d} in description", "curve", text='{"description": ' + '{"a":' * d + "1" + "}" * d + "," + t[1:])
nodesc = json.dumps({k: v for k, v in curve.items() if k != "description"})
# 32 levels pass the parser; the description itself must be a string (docs/cli.md), so exit 2 is
# that refusal (by the key), not the nesting limit.
add("nest 32 in description ok", "curve", text='{"description": ' + "[" * 31 + "]" * 31 + "," + nodesc[1:], ok=(0, 2))
for k in ("bodies", "contact", "path"):
    add(f"duplicate top key {k}", "curve", text=t[:-1] + f', "{k}": 1}}')
add("duplicate key deep", "curve", text=t.replace('"contact": {', '"contact": {"kp": 1, "kp": 1, ', 1))
add("duplicate empty key", "curve", text=t.replace("{", '{"": 1, "": 2, ', 1))
for ch in ("\\u0000", "\\u0007", "\\n", "\\u001b]0;x\\u0007", "\\u202e"):
    add(f"key with {ch}", "curve", text=t.replace('"path"', f'"pa{ch}th"'))
add("1 MB key", "curve", text=t.replace('"path"', '"' + "p" * 1000000 + '"'))
add("utf-8 value 4-byte", "curve", text=t.replace('"path": [', '"path": ["' + "\U0001F600" * 30 + '", '))
add("invalid utf-8 byte", "curve", text=t.replace('"path"', '"pa\xff"'))
add("BOM + JSON", "curve", text="\ufeff" + t, ok=(0, 2))
add("empty file", "curve", text="")
add("only whitespace", "curve", text="   \n\t ")
add("trailing garbage", "curve", text=t + " x")
add("33 MiB of spaces", "curve", text=" " * (33 << 20))
add("5e6 values", "curve", text='{"description": [' + ",".join(["0"] * 5000000) + "]," + t[1:])
add("number 1e400", "curve", text=t.replace('"path": [', '"path": [1e400, '))
add("number -0", "curve", text=t.replace('"path": [', '"path": [-0.0, '), ok=(0,))
# One velocity limit.
for v in (999.0, 1001.0, 1e6):
    add(f"sweep list {v}", "sweep", {"bodies": base["bodies"], "contact": base["contact"], "sweep": {"velocities": [0.1, v]}}, ok=(0,))
    add(f"impact {v}", "collide", edit(base, impact__velocity=v), ok=(0,))
for v in (1.000001e6, 1e300, -1.0, 0.0):
    add(f"sweep list {v}", "sweep", {"bodies": base["bodies"], "contact": base["contact"], "sweep": {"velocities": [0.1, v]}})
    add(f"sweep range to {v}", "sweep", {"bodies": base["bodies"], "contact": base["contact"], "sweep": {"velocities": {"from": 0.1, "to": v, "count": 3}}})
    add(f"impact {v}", "collide", edit(base, impact__velocity=v))
# Extreme physics: computed (0) or refused with a reason (2).
for v in (5e-324, 1e-300, 1e-160, 1e-155, 1e-145, 1e-140, 1e-100):
    add(f"velocity {v}", "collide", edit(base, impact__velocity=v), ok=(0, 2))
    add(f"oblique velocity {v}", "collide", edit(obl, impact__velocity=v), ok=(0, 2))
for k1 in (5e-324, 1e-310, 1e-300, 1e-200, 1e200, 1e300):
    add(f"k1 {k1}", "collide", edit(base, contact__elasticStiffness=k1), ok=(0, 2))
for dt in (1e300, 1.0, 1e-3, 1e-5, 5e-324):
    add(f"verlet dt {dt}", "collide", edit(base, solver__method="verlet", solver__dt=dt), ok=(0, 2))
for g in (1e15, 1e8, 1e6, 1e3):
    for b, nm in ((base, ""), (obl, "oblique ")):
        c = edit(b, contact__coefficientRestitution=None, contact__gamma_n=g)
        add(f"{nm}gamma_n {g}", "collide", c, ok=(0, 2))
f0case = json.load(open(os.path.join(ROOT, "cases/collide-f0.json")))
for f0 in (-1e12, -1e3, -10.0, -1e-300):
    for m in ("exact", "rk8pd", "verlet"):
        add(f"f0 {f0} {m}", "collide", edit(f0case, contact__pullOffForce=f0, solver__method=m), ok=(0, 2))
for s in (1e-160, 1e-17, 1e-300):
    tt = copy.deepcopy(target); tt["targets"]["restitution"][0]["sigma"] = s
    add(f"fit sigma {s}", "fit", tt, ok=(2,))
add("synth description list", "synth", text=open(os.path.join(ROOT, "cases/fit-noisy.synth.json")).read().replace('"description": "', '"description": ["', 1).replace('",\n  "case"', '"],\n  "case"', 1))


def bad_numbers(v, path="", stuck=False):
    if isinstance(v, dict) and v.get("stuck") is True:
        stuck = True  # contact_time / restitution_tangential are null by definition (docs/cli.md)
    if isinstance(v, dict):
        for k, x in v.items():
            yield from bad_numbers(x, f"{path}.{k}", stuck)
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from bad_numbers(x, f"{path}[{i}]", stuck)
    elif v is None and any(w in path for w in ("energy", "overlap_", "max_")) or (v is None and path.endswith("contact_time") and not stuck):
        yield path
    elif isinstance(v, float) and v != v:
        yield path


counts = {"cases": 0, "signal": 0, "wrong_exit": 0, "stray_file": 0, "null_or_nan": 0, "slow_over_10s": 0, "ledger_off_1e-9": 0}
for name, cmd, text, ok in cases:
    counts["cases"] += 1
    with tempfile.TemporaryDirectory() as d:
        inp = os.path.join(d, "in.json"); out_dir = os.path.join(d, "out"); os.mkdir(out_dir)
        with open(inp, "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(text)
        args = [BIN, cmd, inp, "-o", os.path.join(out_dir, "r.json")] + (["-q"] if cmd in ("sweep", "fit") else [])
        try:
            p = subprocess.run(args, capture_output=True, timeout=60)
            rc = p.returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
        problems = []
        if rc == "timeout": counts["slow_over_10s"] += 1; problems.append("timeout")
        elif rc < 0 or rc >= 128: counts["signal"] += 1; problems.append(f"signal {rc}")
        elif rc not in ok: counts["wrong_exit"] += 1; problems.append(f"exit {rc} not in {ok}")
        left = os.listdir(out_dir)
        if rc != 0 and left: counts["stray_file"] += 1; problems.append(f"left {left}")
        if rc == 0 and "r.json" in left:
            bad = list(bad_numbers(json.load(open(os.path.join(out_dir, "r.json")))))
            res = json.load(open(os.path.join(out_dir, "r.json")))
            if bad: counts["null_or_nan"] += 1; problems.append(f"null/NaN at {bad[:3]}")
            e = res.get("energy") if isinstance(res, dict) else None
            if e:  # impact = rebound + plastic + viscous + friction + left, 1e-9 of the largest account
                terms = [float("nan") if e[k] is None else e[k] for k in ("rebound", "plastic", "viscous", "friction", "left")]
                big = max([e["impact"] or 0.0] + [abs(x) for x in terms])
                off = abs((e["impact"] or 0.0) - sum(terms)) / big if big > 0 else float("nan")
                if not off <= 1e-9 and res["solver"]["method"] != "verlet":
                    counts["ledger_off_1e-9"] += 1; problems.append(f"ledger off {off:.1e}")
        msg = p.stderr.decode(errors="replace").strip()[:160] if rc != "timeout" else ""
        print(f"{'FAIL' if problems else 'ok  '} {name:40s} rc={rc} {'; '.join(problems)} {msg}")
print(json.dumps(counts))
sys.exit(1 if any(counts[k] for k in counts if k != "cases") else 0)  # verlet: O(w dt), docs/benchmarks.md
