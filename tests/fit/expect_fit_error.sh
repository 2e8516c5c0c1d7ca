#!/usr/bin/env bash
# Every malformed TARGET.json of the corpus: `ludingcal fit` exits 2, prints the expected message
# (manifest: file<TAB>substring) and leaves no output file.  usage: expect_fit_error.sh LUDINGCAL DIR
set -u
bin=$1; dir=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
while IFS=$'\t' read -r file want; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  out=$("$bin" fit "$dir/$file" -q -o "$tmp/out.json" 2>&1); rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL $file: exit $rc (want 2): $out"; fail=1; fi
  if [[ "$out" != *"$want"* ]]; then echo "FAIL $file: message '$out' lacks '$want'"; fail=1; fi
  if [[ -n "$(ls -A "$tmp")" ]]; then echo "FAIL $file: left an output file"; fail=1; rm -rf "${tmp:?}"/* "$tmp"/.??* 2>/dev/null; fi
done < "$dir/expected.tsv"
echo "$n malformed TARGET files checked"
exit $fail
