#!/usr/bin/env bash
# Runs the commands of docs/walkthrough-new-powder.md on cases/walkthrough-*.json and checks that
# the output pasted on that page is what the tool writes now (the page cannot rot).
# usage: walkthrough_new_powder.sh LUDINGCAL SOURCE_DIR        (exit 0: all passed)
set -u
bin=$1; src=$(cd "$2" && pwd); doc=$src/docs/walkthrough-new-powder.md; cases=$src/cases
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
in_doc() {  # in_doc NAME LINES...: every line is a line of the page, verbatim
  local name=$1; shift
  local line
  for line in "$@"; do
    grep -Fxq -- "$line" "$doc" || { bad "$name: not on the page: $line"; return; }
  done
  ok "$name"
}
lines_of() { mapfile -t LINES; }

# 1. the continuum fit and its LIGGGHTS lines (the block of step 2)
"$bin" fit "$cases/walkthrough-fit-limestone.json" --export liggghts-luding -q -o "$tmp/fit.json" || bad "fit exit $?"
/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["export"]["text"])' "$tmp/fit.json" \
  | grep -E '^(fix m|pair_style|pair_coeff|neigh_modify|timestep)' > "$tmp/paste.txt"
lines_of < "$tmp/paste.txt"; [[ ${#LINES[@]} -eq 11 ]] || bad "export: ${#LINES[@]} input lines, want 11"
in_doc "step 2: the pasted LIGGGHTS lines" "${LINES[@]}"

# 3. the dt-aware fit: its export keeps the fit's step
"$bin" fit "$cases/walkthrough-fit-limestone-dem.json" -q -o "$tmp/dem.json" || bad "dem fit exit $?"
out=$("$bin" export "$tmp/dem.json" --to liggghts-luding -q)
[[ $out == *"the fit assumed dt = 5e-08 s (liggghts-luding replay): this export uses the same step"* &&
   $out == *$'\ntimestep 5e-08'* ]] && ok "step 3: export at the fit's dt" || bad "step 3: export text: $out"

# 4. CASE: curve, collide, sweep, continuum and dem
lines_of < <("$bin" curve "$cases/walkthrough-sweep-limestone.json" --csv -q)
in_doc "step 4: curve --csv" "${LINES[@]}"
lines_of < <("$bin" sweep "$cases/walkthrough-sweep-limestone.json" --csv -q | sed -n '1p;2p;12p;22p')
in_doc "step 4: sweep --csv rows" "${LINES[@]}"
lines_of < <("$bin" sweep "$cases/walkthrough-sweep-limestone-dem.json" --csv -q | sed -n '1p;2p;12p;22p')
in_doc "step 4: dem sweep --csv rows" "${LINES[@]}"
e=$("$bin" collide "$cases/walkthrough-sweep-limestone.json" -q | grep -m1 '^  "restitution"')
[[ $e == '  "restitution": 0.4616674248681838,' ]] && ok "step 4: collide e" || bad "step 4: collide: $e"
e=$("$bin" collide "$cases/walkthrough-sweep-limestone-dem.json" -q | grep -m1 '^  "restitution"')
[[ $e == '  "restitution": 0.46129963280527864,' ]] && ok "step 4: dem collide e" || bad "step 4: dem collide: $e"
"$bin" collide "$cases/walkthrough-sweep-limestone-dem.json" --csv -q >/dev/null 2>&1
[[ $? -eq 2 ]] && ok "step 4: dem collide --csv refused" || bad "step 4: dem collide --csv not refused"

# 5. two materials: the export needs one dt, given with --dt
"$bin" fit "$cases/walkthrough-fit-limestone-steel.json" -q -o "$tmp/pairs.json" || bad "pairs fit exit $?"
out=$("$bin" export "$tmp/pairs.json" --to liggghts-luding -q 2>&1); rc=$?
[[ $rc -eq 2 && $out == *"give --dt"* ]] && ok "step 5: pairs export asks for --dt" || bad "step 5: exit $rc: $out"
lines_of < <("$bin" export "$tmp/pairs.json" --to liggghts-luding --dt 5e-8 -q | grep -E '^(fix m3|timestep|fix wall1|#   lime)')
in_doc "step 5: pairs export lines" "${LINES[@]}"

# 7. a reference pin made by check --regenerate
mkdir "$tmp/myref"
printf '{"command": "collide", "case_file": "%s", "fields": ["restitution"], "tolerance": {"rel": 1e-9, "abs": 0}, "source": "s", "generated_by": "g"}' \
  "$cases/walkthrough-sweep-limestone.json" > "$tmp/myref/limestone-collide.json"
"$bin" check "$tmp/myref" >/dev/null 2>&1; rc1=$?
"$bin" check "$tmp/myref" --regenerate >/dev/null 2>&1; rc2=$?
out=$("$bin" check "$tmp/myref" 2>/dev/null); rc3=$?
[[ $rc1 -eq 2 && $rc2 -eq 0 && $rc3 -eq 0 && $out == '{"checked":1,"failed":0,"regenerated":false}' ]] \
  && ok "step 7: check --regenerate pin" || bad "step 7: exits $rc1 $rc2 $rc3: $out"
exit $fail
