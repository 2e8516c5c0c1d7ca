#!/usr/bin/env bash
# Output failure classes (docs/cli.md "Limits and failures"): lost output is never success, no
# temporary survives, planted links are not followed, device nodes are never replaced.
# usage: output_failures.sh LUDINGCAL CASES_DIR        (exit 0: all passed)
set -u
bin=$1; cases=$2
curve=$cases/curve-section5.json; sweep=$cases/sweep-sticking.json
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME WANT_RC WANT_SUBSTRING RC OUTPUT
  if [[ $4 -ne $2 || "$5" != *"$3"* ]]; then echo "FAIL $1: exit $4 (want $2), output: $5"; fail=1; else echo "ok   $1"; fi
}
empty_dir() {  # empty_dir NAME DIR: nothing left behind
  if ls -A "$2" | grep -q .; then echo "FAIL $1: left $(ls -A "$2")"; fail=1; fi
}

if [[ -w /dev/full ]]; then
  out=$("$bin" sweep "$sweep" -q 2>&1 >/dev/full); check "stdout on /dev/full" 1 "No space left" $? "$out"
  out=$("$bin" curve "$curve" -o /dev/full 2>&1); check "-o /dev/full" 1 "cannot write /dev/full" $? "$out"
fi
out=$("$bin" curve "$curve" 2>&1 >&-); check "closed stdout" 1 "cannot write stdout" $? "$out"
out=$("$bin" curve "$curve" -o "" 2>&1); check "-o empty" 2 "empty file name" $? "$out"
mkdir "$tmp/dir"; mkfifo "$tmp/fifo"
out=$("$bin" curve "$curve" -o "$tmp/dir" 2>&1); check "-o directory" 2 "is a directory" $? "$out"
out=$("$bin" curve "$curve" -o "$tmp/fifo" 2>&1); check "-o FIFO" 2 "is a FIFO" $? "$out"
rmdir "$tmp/dir"; rm "$tmp/fifo"

# A planted link at the old predictable temporary name (.NAME.tmpPID; exec keeps the PID) and
# the target itself as a link: the victim is untouched, the target becomes a regular file.
echo precious > "$tmp/victim"
out=$(cd "$tmp" && sh -c 'ln -s victim .out.json.tmp$$ && exec "$0" curve "$1" -o out.json' "$bin" "$curve" 2>&1)
check "planted temporary link" 0 "" $? "$out"
ln -s victim "$tmp/link.json"
out=$("$bin" curve "$curve" -o "$tmp/link.json" 2>&1); check "target is a link" 0 "" $? "$out"
if [[ "$(cat "$tmp/victim")" != precious || -L "$tmp/link.json" ]] || ! grep -q '"vertices"' "$tmp/link.json"; then
  echo "FAIL planted links: victim written through or link kept"; fail=1
fi
rm -f "$tmp"/.out.json.tmp* "$tmp/victim" "$tmp/link.json" "$tmp/out.json"

out=$("$bin" curve "$curve" -o /dev/null 2>&1); check "-o /dev/null in place" 0 "" $? "$out"
[[ -c /dev/null ]] || { echo "FAIL /dev/null is no longer a character device"; fail=1; }

# Limits: threads, curve points; a plot name refused before computing.
out=$("$bin" sweep "$sweep" --threads 100000 -o "$tmp/x.json" 2>&1); check "--threads cap" 2 "256" $? "$out"
awk 'BEGIN{printf "{\"bodies\":[{\"radius\":0.5},{\"radius\":0.5}],\"contact\":{\"k1\":100,\"kp\":500,\"phi_f\":0.05},\"path\":[0"; for(i=0;i<40;i++) printf ",%s", (i%2?"0":"0.02"); print "]}"}' > "$tmp/long.json"
out=$("$bin" curve "$tmp/long.json" --points 100000 -o "$tmp/x.json" 2>&1); check "--points cap" 2 "exceed the limit of 2000000 points" $? "$out"
out=$("$bin" curve "$curve" --plot "$tmp/x.pdf" -o "$tmp/x.json" 2>&1); check "--plot x.pdf" 2 "must end in .svg or .png" $? "$out"
rm -f "$tmp/long.json"; empty_dir "refused runs" "$tmp"

# The plot's scratch directory is private (mkdtemp): a planted /tmp/ludingcal-plot-PID is ignored.
if command -v gnuplot >/dev/null; then
  mkdir "$tmp/t" "$tmp/victim_dir"
  out=$(TMPDIR=$tmp/t sh -c 'ln -s "$3" "$TMPDIR/ludingcal-plot-$$" && exec "$0" curve "$1" --plot "$2/p.svg" -o "$2/p.json"' \
        "$bin" "$curve" "$tmp" "$tmp/victim_dir" 2>&1)
  check "plot with a planted scratch link" 0 "" $? "$out"
  empty_dir "plot victim directory" "$tmp/victim_dir"
  rm "$tmp"/t/ludingcal-plot-*; empty_dir "plot scratch" "$tmp/t"
  grep -q '<svg' "$tmp/p.svg" || { echo "FAIL plot not written"; fail=1; }
  rm -rf "$tmp"/t "$tmp"/victim_dir "$tmp"/p.svg "$tmp"/p.json
  # Issue 21: a newline in the plot's file or directory name (or in $TMPDIR) is never gnuplot
  # text: the script names only files the tool made, and gnuplot runs without a shell.
  mkdir "$tmp/t" "$tmp/inj" "$tmp/inj/"$'d\nsystem("touch PWNED2")\n'
  out=$(cd "$tmp/inj" && TMPDIR=$tmp/t "$bin" curve "$curve" --plot $'p\nsystem("touch PWNED")\n#.svg' -o r.json 2>&1)
  check "plot name with a newline" 0 "" $? "$out"
  out=$(cd "$tmp/inj" && TMPDIR=$tmp/t "$bin" curve "$curve" --plot $'d\nsystem("touch PWNED2")\n/x.svg' 2>&1 >/dev/null)
  check "plot directory with a newline" 0 "" $? "$out"
  if find "$tmp" -name 'PWNED*' | grep -q .; then echo "FAIL gnuplot ran system()"; fail=1; fi
  grep -q '<svg' "$tmp/inj/"$'d\nsystem("touch PWNED2")\n/x.svg' || { echo "FAIL plot in the odd directory not written"; fail=1; }
  # Every failed --plot leaves no scratch directory (here: the target's directory is missing).
  out=$(TMPDIR=$tmp/t "$bin" curve "$curve" --plot "$tmp/nodir/x.svg" -o "$tmp/inj/no.json" 2>&1)
  check "plot into a missing directory" 1 "No such file" $? "$out"
  empty_dir "failed plot scratch" "$tmp/t"
  rm -rf "$tmp"/t "$tmp"/inj
fi

# SIGINT during a long streamed write: the temporary goes, the exit status says SIGINT. The
# temporary is anonymous (O_TMPFILE) where the filesystem has it, so there is nothing to wait
# for: the signal comes after a fixed 1 s of a ~10 s sweep (rk8pd).
# (set -m: a background job of a script would otherwise start with SIGINT ignored, and an ignored
# SIGINT stays ignored, as for nohup.)
sed 's/"count": 41/"count": 1000000/' "$sweep" > "$tmp/long.json"
mkdir "$tmp/sig"
set -m
"$bin" sweep "$tmp/long.json" --csv -q --threads 1 --method rk8pd -o "$tmp/sig/out.csv" & pid=$!
set +m
sleep 1; kill -INT $pid; wait $pid; rc=$?
check "SIGINT during a write" 130 "" $rc ""
empty_dir "SIGINT temporary" "$tmp/sig"
# Issue 21: SIGKILL cannot be handled; with O_TMPFILE it leaves nothing all the same.
if python3 -c 'import os,sys; os.close(os.open(sys.argv[1], os.O_TMPFILE | os.O_WRONLY, 0o600))' "$tmp/sig" 2>/dev/null; then
  "$bin" sweep "$tmp/long.json" --csv -q --threads 1 --method rk8pd -o "$tmp/sig/out.csv" & pid=$!
  sleep 1; kill -KILL $pid; wait $pid; rc=$?
  check "SIGKILL during a write" 137 "" $rc ""
  empty_dir "SIGKILL leaves no temporary" "$tmp/sig"
fi
rm -f "$tmp/long.json"
exit $fail
