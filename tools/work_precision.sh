#!/usr/bin/env bash
# Work-precision benchmark and micro-benchmarks (docs/benchmarks.md). Not part of the test suite.
#   tools/work_precision.sh [--quick] [--skip-micro] [--skip-wp] [extra bench_work_precision options]
# Builds build-bench (Release), writes docs/figures/{work_precision.json, *.dat, *.svg, micro.json,
# machine.txt}. Run it when the machine is quiet: the timings are min-of-N, but a loaded machine
# still inflates them (the load average is recorded before and after).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${LUDINGCAL_BENCH_BUILD:-build-bench}
OUT=${LUDINGCAL_BENCH_OUT:-docs/figures}
micro=1 wp=1 quick=0 args=()
for a in "$@"; do
  case "$a" in
    --skip-micro) micro=0 ;;
    --skip-wp) wp=0 ;;
    --quick) quick=1; args+=("$a") ;;
    *) args+=("$a") ;;
  esac
done
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DLUDINGCAL_BENCHMARKS=ON >/dev/null
cmake --build "$BUILD" --target bench_work_precision bench_micro -j2
mkdir -p "$OUT"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "cores (nproc): $(nproc)"
  lscpu 2>/dev/null | grep -E '^(CPU family|Model:|Thread|Core|Socket|Hypervisor vendor|L2 cache|L3 cache)' || true
  echo "cpu MHz: $(grep -m1 'cpu MHz' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "kernel: $(uname -sr)"
  echo "compiler: $(c++ --version | head -1)"
  for p in libgsl-dev libbenchmark-dev gnuplot-nox cmake; do
    echo "$p: $(dpkg-query -W -f='${Version}' "$p" 2>/dev/null || echo unknown)"
  done
  echo "git: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)" \
       "($(git status --porcelain src 2>/dev/null | wc -l) files modified under src/)"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$OUT/machine.txt"
if [ "$wp" = 1 ]; then
  "$BUILD"/tools/bench/bench_work_precision --out "$OUT" "${args[@]}" | tee "$OUT/work_precision.txt"
  (cd "$OUT" && gnuplot work_precision.gp)
fi
if [ "$micro" = 1 ]; then
  reps=5; [ "$quick" = 1 ] && reps=1
  "$BUILD"/tools/bench/bench_micro --benchmark_repetitions="$reps" --benchmark_min_time=0.2 \
    --benchmark_out="$OUT/micro.json" --benchmark_out_format=json | tee "$OUT/micro.txt"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$OUT/machine.txt"
