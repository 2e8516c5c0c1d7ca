#!/usr/bin/env bash
# Runs every file of a malformed-input corpus through a command; each must exit 2, print the
# expected message (manifest: file<TAB>substring[<TAB>command]) and leave no output file behind.
# usage: expect_error.sh LUDINGCAL CORPUS_DIR COMMAND   (COMMAND: the default of the third column)
set -u
bin=$1; dir=$2; cmd=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
while IFS=$'\t' read -r file want command; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  out=$("$bin" "${command:-$cmd}" "$dir/$file" -o "$tmp/out.json" 2>&1); rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL $file: exit $rc (want 2): $out"; fail=1; fi
  if [[ "$out" != *"$want"* ]]; then echo "FAIL $file: message '$out' lacks '$want'"; fail=1; fi
  if [[ -e "$tmp/out.json" ]] || ls -A "$tmp" | grep -q .; then echo "FAIL $file: left an output file"; fail=1; rm -f "$tmp"/* "$tmp"/.??* 2>/dev/null; fi
done < "$dir/expected.tsv"
# A huge array (over the 1e6-point guard) must be refused the same way.
python3 - "$tmp/huge.json" <<'PY' 2>/dev/null || awk 'BEGIN{printf "{\"bodies\":[{\"radius\":0.5},{\"radius\":0.5}],\"contact\":{\"k1\":100,\"kp\":500,\"phi_f\":0.05},\"path\":[0"; for(i=0;i<1000001;i++) printf ",1e-3"; print "]}"}' > "$tmp/huge.json"
import sys, json
json.dump({"bodies": [{"radius": 0.5}, {"radius": 0.5}], "contact": {"k1": 100, "kp": 500, "phi_f": 0.05},
           "path": [1e-3] * 1000002}, open(sys.argv[1], "w"))
PY
out=$("$bin" "$cmd" "$tmp/huge.json" -o "$tmp/out.json" 2>&1); rc=$?
[[ $rc -eq 2 && "$out" == *"path: too many points"* && ! -e "$tmp/out.json" ]] || { echo "FAIL huge array: exit $rc: $out"; fail=1; }
# Input limits (docs/cli.md "Limits"): endless or huge input ends quickly with exit 2 naming the limit.
limit() {  # limit NAME FILE WANT
  local t0=$SECONDS out rc
  out=$(timeout 20 "$bin" "$cmd" "$2" -o "$tmp/out.json" 2>&1); rc=$?
  [[ $rc -eq 2 && "$out" == *"$3"* && ! -e "$tmp/out.json" && $((SECONDS - t0)) -le 10 ]] ||
    { echo "FAIL $1: exit $rc after $((SECONDS - t0)) s: $out"; fail=1; }
}
limit /dev/zero /dev/zero "bytes (input size limit"
limit /dev/urandom /dev/urandom "bytes (input size limit"
head -c 100000 /dev/zero | tr '\0' '[' > "$tmp/deep.json"
limit "1e5 levels of [" "$tmp/deep.json" "nesting deeper than 32 levels"
{ printf '{"description": "'; head -c 34000000 /dev/zero | tr '\0' 'x'; printf '"}'; } > "$tmp/big.json"
limit "34 MB file" "$tmp/big.json" "bytes (input size limit"
rm -f "$tmp"/*.json
limit "a directory" "$tmp" "directory"
echo "$n corpus files + 1 huge array + 5 input limits checked"
exit $fail
