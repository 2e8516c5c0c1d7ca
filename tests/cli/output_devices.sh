#!/usr/bin/env bash
# -o onto device nodes made with mknod (root only; exit 77 = skipped otherwise): a character
# device is written in place and stays a device; a block device is refused (exit 2).
set -u
bin=$1; curve=$2
[[ $(id -u) -eq 0 ]] || { echo "skipped: mknod needs root"; exit 77; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mknod "$tmp/null" c 1 3 && mknod "$tmp/block" b 7 200 || { echo "skipped: mknod refused here"; exit 77; }
fail=0
"$bin" curve "$curve" -o "$tmp/null" || { echo "FAIL: -o character device exit $?"; fail=1; }
[[ -c "$tmp/null" ]] || { echo "FAIL: the character device was replaced"; fail=1; }
out=$("$bin" curve "$curve" -o "$tmp/block" 2>&1); rc=$?
[[ $rc -eq 2 && "$out" == *"a block device"* && -b "$tmp/block" ]] || { echo "FAIL: block device: exit $rc: $out"; fail=1; }
[[ $(ls -A "$tmp" | wc -l) -eq 2 ]] || { echo "FAIL: left $(ls -A "$tmp")"; fail=1; }
exit $fail
