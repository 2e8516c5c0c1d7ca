#!/bin/bash
# Instructions per collision, per case, under valgrind --tool=callgrind (repeatable on a loaded
# machine, unlike time; docs/benchmarks.md "Why the misses"). Two runs per case, 1 and N+1
# collisions, so that start-up cancels: Ir/collision = (Ir(N+1) − Ir(1)) / N.
#   tools/bench/instructions.sh BUILD_DIR [exact|verlet] [N]
# Needs bench_profile (cmake --build BUILD_DIR --target bench_profile) and valgrind.
set -euo pipefail
build=${1:?usage: instructions.sh BUILD_DIR [exact|verlet] [N]}
method=${2:-exact}
n=${3:-$([ "$method" = verlet ] && echo 100 || echo 2000)}
bin=$build/tools/bench/bench_profile
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
ir() {  # Ir of `bench_profile cases METHOD --calls $2 --case $1`
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" cases "$method" --calls "$2" --case "$1" \
    2>&1 >/dev/null | grep -oP 'Collected : \K[0-9]+'
}
for c in adhesive sticking beyond_delta_star damped_wall adhesive_reload kc0 f0_range; do
  a=$(ir "$c" 1)
  b=$(ir "$c" $((n + 1)))
  echo "$c $method $(( (b - a) / n )) instructions/collision"
done
