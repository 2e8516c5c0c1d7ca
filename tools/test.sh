#!/usr/bin/env bash
# README command 2 (and CI): set up, build (Release), run the whole test suite, including the
# reference regression (`ludingcal check reference/`). Then the hardening stages when present:
# ASan + UBSan build of the suite, bounded fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ -x tools/hardening.sh ] && [ "${LUDINGCAL_SKIP_HARDENING:-0}" != 1 ]; then
  tools/hardening.sh
fi
