#!/usr/bin/env bash
# `ludingcal verify` in the real LIGGGHTS 3.8.0 and Yade 2023.02a (Debian packages), bounded: the
# bundled fits (3 velocities each) with 2-3 start phases. Checks: every run's real e equals the
# replay's to 1e-8 (exit 0), the scripts hold the export text exactly as `export` prints it, a
# tampered code is caught (exit 1), a missing code is exit 2, the time limit ends a run (exit 1).
# usage: verify.sh LUDINGCAL DIR (DIR: tests/io/verify); exit 77 (skip) without liggghts and yade.
set -u
bin=$1; dir=$2
command -v liggghts >/dev/null && command -v yade >/dev/null || { echo "skipped: liggghts or yade not on PATH"; exit 77; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check RESULT.json CODE POINTS PHASES: the contract, every run within 1e-8, rebounds
  python3 - "$@" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); code, n, ph = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
assert r["code"] == code and r["passed"] is True, (r["code"], r["passed"])
assert len(r["points"]) == n and len(r["runs"]) == n * ph and len(r["scripts"]) == n
for p in r["points"]:
    for k in ("pair", "velocity", "data", "replay", "real", "difference"): assert k in p, k
    for b in ("replay", "real"): assert p[b]["min"] <= p[b]["mean"] <= p[b]["max"]
    assert 0.05 < p["real"]["mean"] < 1.0, p  # a real rebound, not a stuck or missing pair
for run in r["runs"]:
    assert abs(run["real"] - run["replay"]) <= 1e-8 * abs(run["replay"]), run
print(sys.argv[1], code, "ok: largest relative difference",
      max(p["largest_relative_difference"] for p in r["points"]))
PY
}
"$bin" verify "$dir/fit-wall.json" --code liggghts-luding --phases 3 --keep "$tmp/keep" -q -o "$tmp/wl.json" || { echo "FAIL liggghts wall: exit $?"; fail=1; }
check "$tmp/wl.json" liggghts-luding 3 3
"$bin" export "$dir/fit-wall.json" --to liggghts-luding -q > "$tmp/export.txt"
python3 -c "import sys; t=open(sys.argv[1]).read(); s=open(sys.argv[2]).read(); sys.exit(0 if t in s else 1)" \
  "$tmp/export.txt" "$tmp/keep/sphere-wall-v1.in" || { echo "FAIL: the script does not hold the export text"; fail=1; }
"$bin" verify "$dir/fit-pair.json" --code liggghts-luding --phases 3 -q --plot "$tmp/pl.svg" -o "$tmp/pl.json" && grep -q "<svg" "$tmp/pl.svg" || { echo "FAIL liggghts pair (or its plot): exit $?"; fail=1; }
check "$tmp/pl.json" liggghts-luding 3 3
"$bin" verify "$dir/fit-pair.json" --code liggghts-hysteresis --phases 2 -q -o "$tmp/ph.json" || { echo "FAIL hysteresis pair: exit $?"; fail=1; }
check "$tmp/ph.json" liggghts-hysteresis 3 2
"$bin" verify "$dir/fit-wall.json" --code yade --phases 2 -q -o "$tmp/wy.json" || { echo "FAIL yade wall: exit $?"; fail=1; }
check "$tmp/wy.json" yade 3 2
# Several pairs (bead-bead types 1 1, bead-wall types 1 2): `fit` gives one block per pair, and
# the N x N export runs in LIGGGHTS and Yade with every pair's replay matched.
"$bin" fit "$dir/fit-pairs.target.json" -q -o "$tmp/pairs-fit.json" || { echo "FAIL fit pairs: exit $?"; fail=1; }
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if [(p['name'], p['types']) for p in r['pairs']] == [('bead-bead', [1, 1]), ('bead-wall', [1, 2])] else 1)" "$tmp/pairs-fit.json" || { echo "FAIL fit pairs: blocks"; fail=1; }
"$bin" verify "$tmp/pairs-fit.json" --code liggghts-luding --phases 2 -q -o "$tmp/pv.json" || { echo "FAIL verify pairs: exit $?"; fail=1; }
check "$tmp/pv.json" liggghts-luding 6 2
# hooke/hysteresis: the per-type youngsModulus (solved through Y*) gives each pair its fitted k1.
"$bin" verify "$tmp/pairs-fit.json" --code liggghts-hysteresis --phases 2 -q -o "$tmp/pvh.json" || { echo "FAIL verify pairs in hysteresis: exit $?"; fail=1; }
check "$tmp/pvh.json" liggghts-hysteresis 6 2
# Yade: one material per type, solved through its 2ab/(a+b) mixing; every run matches its replay.
"$bin" verify "$tmp/pairs-fit.json" --code yade --phases 1 -q -o "$tmp/pvy.json" || { echo "FAIL verify pairs in yade: exit $?"; fail=1; }
check "$tmp/pvy.json" yade 6 1
grep -q 'material=mats\[2\]' "$tmp/pvy.json" || { echo "FAIL verify pairs in yade: the wall is not of type 2's material"; fail=1; }
# A code that is not the export's (restitution 0.5 in place of the fitted one) must be caught.
printf '#!/bin/sh\nsed -i "s/coefficientRestitution peratomtypepair 1 [0-9.e-]*/coefficientRestitution peratomtypepair 1 0.5/" "$2"\nexec liggghts "$@"\n' > "$tmp/tampered"
chmod +x "$tmp/tampered"
"$bin" verify "$dir/fit-wall.json" --code liggghts-luding --phases 1 --executable "$tmp/tampered" -q -o "$tmp/t.json"; rc=$?
[ $rc -eq 1 ] && grep -q '"passed": false' "$tmp/t.json" || { echo "FAIL tampered code: exit $rc"; fail=1; }
# An Open MPI start-up failure (nothing of the script ran) is retried once: the first run fails so, the rest run.
printf '#!/bin/sh\nif mkdir "%s/flaky.once" 2>/dev/null; then echo "Local abort before MPI_INIT completed"; exit 1; fi\nexec liggghts "$@"\n' "$tmp" > "$tmp/flaky"
chmod +x "$tmp/flaky"
"$bin" verify "$dir/fit-wall.json" --code liggghts-luding --phases 1 --executable "$tmp/flaky" -q -o "$tmp/f.json" && [ -d "$tmp/flaky.once" ] || { echo "FAIL MPI start-up retry: exit $?"; fail=1; }
# Not installed: exit 2 naming the option, nothing written.
out=$("$bin" verify "$dir/fit-wall.json" --code liggghts-luding --executable /nonexistent/liggghts -o "$tmp/n.json" 2>&1); rc=$?
[ $rc -eq 2 ] && [[ "$out" == *"--executable"*"not installed"* ]] && [ ! -e "$tmp/n.json" ] || { echo "FAIL missing executable: $rc $out"; fail=1; }
out=$(PATH=/nonexistent "$bin" verify "$dir/fit-wall.json" --code yade 2>&1); rc=$?
[ $rc -eq 2 ] && [[ "$out" == *"\"yade\" is not installed"* ]] || { echo "FAIL yade not on PATH: $rc $out"; fail=1; }
# The time limit ends a run: exit 1, the message names the script and --time-limit.
out=$("$bin" verify "$dir/fit-wall.json" --code yade --phases 1 --time-limit 0.05 -o "$tmp/tl.json" 2>&1); rc=$?
[ $rc -eq 1 ] && [[ "$out" == *"exceeded the time limit"*"--time-limit"* ]] && [ ! -e "$tmp/tl.json" ] || { echo "FAIL time limit: $rc $out"; fail=1; }
exit $fail
