#!/usr/bin/env bash
# Issue 21 output classes (docs/cli.md "Outputs, limits and failures"): one file named by both -o
# and --plot, names that stand for a descriptor, stdout of every command, long names, a FIFO in a
# check directory, check's replay options.   usage: outputs_issue21.sh LUDINGCAL SOURCE_DIR
set -u
bin=$1; src=$2
curve=$src/cases/curve-section5.json
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME WANT_RC WANT_SUBSTRING RC OUTPUT
  if [[ $4 -ne $2 || "$5" != *"$3"* ]]; then echo "FAIL $1: exit $4 (want $2), output: ${5:0:300}"; fail=1; else echo "ok   $1"; fi
}

# -o and --plot naming one file (links resolved): exit 2 before anything is computed, no file.
cd "$tmp"
out=$("$bin" curve "$curve" -o x.svg --plot x.svg 2>&1); check "-o x.svg --plot x.svg" 2 "is the file -o writes too" $? "$out"
out=$("$bin" curve "$curve" -o x.svg --plot ./x.svg 2>&1); check "-o x.svg --plot ./x.svg" 2 "is the file -o writes too" $? "$out"
ln -s x.svg l.svg
out=$("$bin" curve "$curve" -o l.svg --plot x.svg 2>&1); check "-o link --plot its target" 2 "is the file -o writes too" $? "$out"
out=$("$bin" collide "$src/cases/collide-adhesive.json" -o l.svg --plot x.svg 2>&1); check "collide: the same" 2 "is the file -o writes too" $? "$out"
[[ -e x.svg ]] && { echo "FAIL a refused run wrote x.svg"; fail=1; }
rm -f l.svg

# A name for a descriptor is written through: the text reaches the pipe, the link stays a link;
# into a file opened for appending by the shell, what was there stays.
out=$("$bin" curve "$curve" -o /dev/stdout 2>&1 | head -c 200); check "-o /dev/stdout into a pipe" 0 '"configuration"' $? "$out"
[[ -L /dev/stdout ]] || { echo "FAIL /dev/stdout is no longer a link"; fail=1; }
echo previous > app.json
"$bin" curve "$curve" -o /dev/stdout >> app.json; rc=$?
check "-o /dev/stdout appending" 0 "" $rc ""
[[ "$(head -1 app.json)" == previous ]] && grep -q '"vertices"' app.json || { echo "FAIL append through /dev/stdout"; fail=1; }
out=$("$bin" curve "$curve" -o /proc/self/fd/1 2>&1 | grep -c vertices); check "-o /proc/self/fd/1" 0 "1" $? "$out"

# Every command checks its stdout.
if [[ -w /dev/full ]]; then
  out=$("$bin" params 2>&1 >/dev/full); check "params into /dev/full" 1 "No space left" $? "$out"
  out=$("$bin" check "$src/reference" 2>&1 >/dev/full); check "check into /dev/full" 1 "cannot write" $? "$out"
fi
out=$("$bin" params 2>&1 >&-); check "params into a closed stdout" 1 "cannot write stdout" $? "$out"

# Output names of 248-255 bytes (the temporary's name must stay within 255).
for n in 248 250 255; do
  name=$(printf 'n%.0s' $(seq $((n - 5)))).json
  out=$("$bin" curve "$curve" -o "$name" 2>&1); check "a $n-byte output name" 0 "" $? "$out"
  [[ -s "$name" ]] || { echo "FAIL $n-byte name not written"; fail=1; }
  rm -f "$name"
done
if ls -A | grep -v '^app.json$' | grep -q .; then echo "FAIL left $(ls -A)"; fail=1; fi

# Messages: argv bytes are escaped when echoed (0xFF, newlines, terminal escapes), numbers are
# shortest text (never std::to_string's -0.000000 or 300 digits).
raw() { LC_ALL=C grep -c $'[\x01-\x08\x0b-\x1f\x7f\xff]' <<< "$1"; }
for args in "col"$'\xff\nide\e[31m' ; do
  out=$("$bin" "$args" 2>&1); check "unknown command escaped" 2 'col\xff\nide\u001b[31m' $? "$out"
  [[ $(raw "$out") -eq 0 && $(wc -l <<< "$out") -eq 2 ]] || { echo "FAIL raw bytes in: $out"; fail=1; }
done
out=$("$bin" curve $'/none\n\e[2J.json' 2>&1); check "missing case file escaped" 2 '/none\n\u001b[2J.json' $? "$out"
[[ $(raw "$out") -eq 0 ]] || { echo "FAIL raw bytes in: $out"; fail=1; }
out=$("$bin" curve "$curve" -o $'/nodir\n\e]0;x\a/x.json' 2>&1); check "-o name escaped" 1 '/nodir\n\u001b]0;x\u0007/' $? "$out"
[[ $(raw "$out") -eq 0 ]] || { echo "FAIL raw bytes in: $out"; fail=1; }
out=$("$bin" check $'/no\ndir\xff' 2>&1); check "check directory escaped" 2 'no directory /no\ndir\xff' $? "$out"
python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); c["impact"]["angle_deg"]=1e-300; c["dem"]["code"]="liggghts-hysteresis-3.0.4"; json.dump(c,open("angle.json","w"))' "$src/cases/collide-dem-liggghts.json"
out=$("$bin" collide angle.json 2>&1); check "dem angle shortest" 2 "are not done (its tangential model of LIGGGHTS <= 3.0.4 is not read); got 1e-300" $? "$out"
rm -f angle.json

# check: a FIFO among the reference files is skipped with a note, never opened (it would block).
mkdir ref cases; cp "$src/reference/curve-f0.json" ref/; cp "$src/cases/curve-f0.json" cases/
mkfifo ref/fifo.json
out=$(timeout 20 "$bin" check ref 2>&1); check "check with a FIFO" 0 "skipped fifo.json (not a regular file)" $? "$out"
rm ref/fifo.json
# check's replay options: an object; for curve only points, an integer in [0, 100000].
with_options() {  # with_options JSON: ref/curve-f0.json with "options" replaced
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); r["options"]=json.loads(sys.argv[2]); json.dump(r, open(sys.argv[1], "w"))' ref/curve-f0.json "$1"
}
for bad in '-1' '2.5' '1e30' '100001' '"3"' 'true'; do
  with_options "{\"points\": $bad}"
  out=$("$bin" check ref 2>&1); check "check options.points $bad" 2 "curve-f0.json.options.points: must be an integer in [0, 100000]" $? "$out"
done
for bad in '[]' '3' '"x"' 'null'; do
  with_options "$bad"
  out=$("$bin" check ref 2>&1); check "check options $bad" 2 "curve-f0.json.options: must be an object" $? "$out"
done
with_options '{"point": 3}'
out=$("$bin" check ref 2>&1); check "check options unknown key" 2 "options.point: unknown key" $? "$out"

# Out of memory is exit 1 with a message, never a signal, and leaves no file (not under ASan,
# whose shadow memory does not fit a small address space).
if [[ -z "${ASAN_OPTIONS:-}" ]]; then
  awk 'BEGIN{printf "{\"bodies\":[{\"radius\":0.5},{\"radius\":0.5}],\"contact\":{\"k1\":100,\"kp\":500,\"phi_f\":0.05},\"path\":[0"; for(i=0;i<20;i++) printf ",%s", (i%2?"0":"0.02"); print "]}"}' > long.json
  mkdir oom
  out=$(ulimit -v 100000; "$bin" curve long.json --points 60000 -o oom/r.json 2>&1); check "out of memory in curve" 1 "out of memory" $? "$out"
  # A dem curve of 5e6 routine calls (issue 21: SIGABRT from a destructor that allocated while
  # unwinding): exit 0, 1 or 2 (streamed or refused), never a signal.
  python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); c["dem"]={"code":"liggghts-luding","path_step":1.1e-8,"dt":1e-6}; json.dump(c,open("demcurve.json","w"))' "$src/cases/curve-section5.json"
  (ulimit -v 300000; "$bin" curve demcurve.json -o oom/d.json >/dev/null 2>&1); rc=$?
  [[ $rc -le 2 ]] || { echo "FAIL dem curve out of memory: exit $rc"; fail=1; }
  [[ $rc -eq 0 ]] || ! ls -A oom | grep -q . || { echo "FAIL out of memory left $(ls -A oom)"; fail=1; }
  rm -rf oom long.json demcurve.json
fi
exit $fail
