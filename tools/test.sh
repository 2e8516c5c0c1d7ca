#!/usr/bin/env bash
# README command 2 (and CI): set up, build (Release), run the whole test suite, including the
# reference regression (`ludingcal check reference/`), the fuzz-regression replays and the
# stress suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The hardening stage (clang ASan + UBSan build of the suite, bounded libFuzzer runs) is opt-in
# until it has been verified on a fresh CI machine: LUDINGCAL_HARDENING=1 tools/test.sh
if [ -x tools/hardening.sh ] && [ "${LUDINGCAL_HARDENING:-0}" = 1 ]; then
  tools/hardening.sh
fi
