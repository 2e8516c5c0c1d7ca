#!/usr/bin/env bash
# README command 2 (and CI): set up, build (Release), run the whole test suite, including the
# reference regression (`ludingcal check reference/`), the fuzz-regression replays and the
# stress suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The hardening stage (clang ASan + UBSan build of the whole suite, reproducible bounded libFuzzer
# runs; ~6-10 min on 2 cores). LUDINGCAL_HARDENING=0 skips it for a quick local run.
if [ "${LUDINGCAL_HARDENING:-1}" = 1 ]; then
  tools/hardening.sh
fi
