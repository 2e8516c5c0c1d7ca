#!/bin/bash
# Output speed and memory of `sweep` (issue 9 item 5 targets), end to end: process start to
# file written. Prints one table; record it with the machine load (uptime) in docs/benchmarks.md.
#   tools/bench/output.sh [LUDINGCAL] [REPEATS]      (default build/ludingcal, best of 3)
# The case is cases/sweep-sticking.json (exact solver) with its velocity count raised.
set -euo pipefail
bin=${1:-build/ludingcal}
reps=${2:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for n in 40000 400000 1000000; do
  sed "s/\"count\": 41/\"count\": $n/" "$here/cases/sweep-sticking.json" > "$work/s$n.json"
done
best() {  # best wall time [s] of REPEATS runs of the command
  local b=1e9 t0 t1 t
  for _ in $(seq "$reps"); do
    t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N)
    t=$(echo "$t1 - $t0" | bc -l); b=$(echo "if ($t < $b) $t else $b" | bc -l)
  done
  printf '%.4f' "$b"
}
timing() { grep -A2 '"timing"' "$1" | grep -oP '"seconds": \K[0-9.e+-]+'; }
ratio() { printf '%.2f' "$(echo "$1 / $2" | bc -l)"; }
echo "load: $(uptime | sed 's/.*load average: //')   cores: $(nproc)   binary: $bin"
printf '%-52s %12s %12s %8s\n' measurement value reference target
# 1. 4e4 collisions, all cores: end to end against the run's own timing.seconds.
"$bin" sweep "$work/s40000.json" -q -o "$work/t.json"
t=$(timing "$work/t.json")
w_csv=$(best "$bin" sweep "$work/s40000.json" -q --csv -o "$work/a.csv")
w_json=$(best "$bin" sweep "$work/s40000.json" -q -o "$work/a.json")
printf '%-52s %11ss %11ss %8s\n' "sweep 4e4 CSV end to end / timing.seconds" "$w_csv" "$t" "$(ratio "$w_csv" "$t")x<=3"
printf '%-52s %11ss %11ss %8s\n' "sweep 4e4 JSON end to end / timing.seconds" "$w_json" "$t" "$(ratio "$w_json" "$t")x<=3"
# 2. One core: collisions per second end to end, CSV (4e5 points + the bisection steps).
one=(--threads 1)
command -v taskset >/dev/null && pin=(taskset -c 0) || pin=()
w1=$(best "${pin[@]}" "$bin" sweep "$work/s400000.json" -q --csv "${one[@]}" -o "$work/b.csv")
printf '%-52s %12.0f %12s %8s\n' "collisions/s, one core, CSV, 4e5 points" "$(echo "400000 / $w1" | bc -l)" "-" ">=4e5"
# 3. Peak memory of a 1e6-point sweep to CSV.
kb=$( { /usr/bin/time -f '%M' "$bin" sweep "$work/s1000000.json" -q --csv -o "$work/c.csv"; } 2>&1 | tail -1)
printf '%-52s %10.1fMB %12s %8s\n' "peak RSS, 1e6-point sweep to CSV" "$(echo "$kb / 1024" | bc -l)" "-" "<200MB"
# 4. Two threads against one on 4e5 collisions: end to end (CSV) and compute (timing.seconds).
w2=$(best "$bin" sweep "$work/s400000.json" -q --csv --threads 2 -o "$work/b.csv")
printf '%-52s %11ss %11ss %8s\n' "2 threads vs 1, 4e5, CSV end to end" "$w2" "$w1" "$(ratio "$w1" "$w2")x>=1.8"
"$bin" sweep "$work/s400000.json" -q --threads 1 -o "$work/t1.json"
"$bin" sweep "$work/s400000.json" -q --threads 2 -o "$work/t2.json"
t1=$(timing "$work/t1.json"); t2=$(timing "$work/t2.json")
printf '%-52s %11ss %11ss %8s\n' "2 threads vs 1, 4e5, timing.seconds" "$t2" "$t1" "$(ratio "$t1" "$t2")x>=1.8"
echo "load: $(uptime | sed 's/.*load average: //')"
