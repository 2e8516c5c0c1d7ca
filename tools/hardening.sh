#!/usr/bin/env bash
# Hardening stage of tools/test.sh (and so of CI): issue "Work-precision benchmark and numerical
# stress suite", items 3 and 4.
#  1. One Clang build of the whole suite in build-asan/ with AddressSanitizer + UBSan
#     (-DLUDINGCAL_SANITIZE=ON: -fno-sanitize-recover, so any report fails its test) and libFuzzer
#     coverage instrumentation (-fsanitize=fuzzer-no-link), so the same objects also link the
#     fuzz targets: one build instead of two. -O0 -g0 (assertions on): compiling dominates and
#     -O1 -g1 costs ~1.8x the CPU of -O0 -g0 for the tree; reports keep function names.
#  2. ctest on it (LeakSanitizer on), without the wall-clock benchmarks of the regular build
#     (their time limits mean nothing under sanitizers).
#  3. Each libFuzzer target of tests/fuzz/ for a bounded time from its seed corpus
#     tests/fuzz/corpus/<target>/ (read only; new inputs go to build-asan/fuzz/corpus/<target>/,
#     crashes to build-asan/fuzz/artifacts/). Any crash fails the script; the input to add to
#     tests/fuzz/regressions/<target>/ is named.
#  4. The threaded sweep's tests under ThreadSanitizer (a GCC build of test_engine and test_io).
# Environment: LUDINGCAL_FUZZ_SECONDS (per target, default 30: time cap / 4, and the exploring time),
# LUDINGCAL_FUZZ_EXPLORE, LUDINGCAL_FUZZ_SEED, LUDINGCAL_HARDENING_JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

fuzz_seconds="${LUDINGCAL_FUZZ_SECONDS:-30}"
jobs="${LUDINGCAL_HARDENING_JOBS:-$(nproc)}"
build=build-asan
start=$SECONDS
declare -a timings=()
stage_start=$SECONDS
stage_done() { timings+=("$(printf '%-28s %4d s' "$1" $((SECONDS - stage_start)))"); stage_start=$SECONDS; }
log() { echo "== hardening: $*" >&2; }

# -- 0. toolchain (Debian 12 packages; idempotent like tools/setup.sh) -----------------------------
packages=(clang-14 libclang-rt-14-dev llvm-14)  # llvm-14: llvm-symbolizer for readable reports
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
stage_done "packages"

# -- 1. sanitized build ------------------------------------------------------------------------------
# A build dir configured by another compiler cannot switch to clang in place: start it afresh.
if [ -f "$build/CMakeCache.txt" ] && ! grep -q "^CMAKE_CXX_COMPILER:.*clang++-14" "$build/CMakeCache.txt"; then
  rm -rf "$build"
fi
log "configure + build $build (clang-14, ASan + UBSan + fuzzer coverage, -O0)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O0 -g0" -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" \
      -DLUDINGCAL_SANITIZE=ON -DLUDINGCAL_FUZZ=ON -DLUDINGCAL_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$jobs" >/dev/null
stage_done "build (sanitized)"

# -- 2. the suite under the sanitizers ---------------------------------------------------------------
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
log "ctest on $build"
failed=()
ctest --test-dir "$build" --output-on-failure -j"$jobs" -E "benchmark" || failed+=("ctest")  # fuzz anyway, fail at the end
stage_done "ctest (sanitized)"

# -- 3. bounded fuzzing ------------------------------------------------------------------------------
# libFuzzer's own options: bounded runs and time, RSS and per-input time; -max_len for the JSON
# targets. Reproducible by default: a fixed seed and a fixed number of runs from the checked-in
# seed corpus, so CI replays exactly the inputs this script ran before the commit (a run-count
# bound, unlike a time bound, does not depend on the machine's speed). LUDINGCAL_FUZZ_EXPLORE=1
# searches instead: a random seed for LUDINGCAL_FUZZ_SECONDS per target (local campaigns).
declare -A fuzz_runs=([case]=5000 [law]=40000 [target]=5000)
explore="${LUDINGCAL_FUZZ_EXPLORE:-0}"
declare -a fuzz_lines=()
for target in case law target; do
  exe="$build/tests/fuzz/fuzz_$target"
  corpus="$build/fuzz/corpus/$target"
  artifacts="$build/fuzz/artifacts"
  mkdir -p "$corpus" "$artifacts"
  extra=()
  [ "$target" != law ] && extra=(-dict=tests/fuzz/case.dict -max_len=8192)
  if [ "$explore" = 1 ]; then
    bound=(-seed=0 -max_total_time="$fuzz_seconds")
    log "fuzz_$target exploring for ${fuzz_seconds} s"
  else
    rm -rf "$corpus"; mkdir -p "$corpus"  # the checked-in corpus only: the same inputs everywhere
    bound=(-seed="${LUDINGCAL_FUZZ_SEED:-1}" -runs="${fuzz_runs[$target]}" -max_total_time=$((4 * fuzz_seconds)))
    log "fuzz_$target: ${fuzz_runs[$target]} runs, seed ${LUDINGCAL_FUZZ_SEED:-1}"
  fi
  fuzz_log="$build/fuzz/$target.log"
  rc=0
  "$exe" "$corpus" "tests/fuzz/corpus/$target" "${extra[@]}" "${bound[@]}" \
         -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
         >"$fuzz_log" 2>&1 || rc=$?
  runs=$(grep -oE 'number_of_executed_units: +[0-9]+' "$fuzz_log" | grep -oE '[0-9]+$' || echo "?")
  rate=$(grep -oE 'average_exec_per_sec: +[0-9]+' "$fuzz_log" | grep -oE '[0-9]+$' || echo "?")
  fuzz_lines+=("$(printf 'fuzz_%-7s %10s runs %7s exec/s  %s' "$target" "$runs" "$rate" "$([ $rc = 0 ] && echo ok || echo FAILED)")")
  if [ $rc != 0 ]; then
    failed+=("$target")
    grep -E "fuzz check failed|ERROR: |SUMMARY|Test unit written" "$fuzz_log" >&2 || tail -n 30 "$fuzz_log" >&2
    log "fuzz_$target failed: replay with $exe <artifact>; keep a minimal input in tests/fuzz/regressions/$target/"
  fi
  stage_done "fuzz_$target"
done

# -- 4. the threaded sweep under ThreadSanitizer ---------------------------------------------------
# The sweep pipeline (engine::sweep_chunks, io's in-order ChunkWriter, worker placement) and
# parallel_for: a GCC build of the two test programs that drive them with -fsanitize=thread (~2.5
# min on 2 cores), their threaded tests run; any report fails (halt_on_error).
tsan=build-tsan
log "ThreadSanitizer build in $tsan"
cmake -S . -B "$tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g0" \
      -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$tsan" -j"$jobs" --target test_engine test_io >/dev/null
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
tsan_run() {  # test program, Catch tag
  "$tsan/tests/$1" "$2" >"$tsan/tsan.log" 2>&1 || { failed+=("tsan $1"); tail -n 40 "$tsan/tsan.log" >&2; }
}
tsan_run engine/test_engine "[sweep]"
tsan_run io/test_io "[output]"
stage_done "threads (tsan)"

echo "== hardening summary" >&2
printf '   %s\n' "${fuzz_lines[@]}" >&2
printf '   %s\n' "${timings[@]}" >&2
printf '   %-28s %4d s\n' "total" $((SECONDS - start)) >&2
if [ ${#failed[@]} -gt 0 ]; then
  log "FAILED: ${failed[*]}"
  exit 1
fi
