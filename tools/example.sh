#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on bundled examples:
# a hysteresis loop (curve + plot) and, once built, a collision and a restitution sweep.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
mkdir -p out
build/ludingcal curve cases/curve-section5.json --plot out/hysteresis.png -o out/curve.json
echo "wrote out/curve.json and out/hysteresis.png (force-overlap loop, branches coloured)" >&2
if build/ludingcal collide --help >/dev/null 2>&1; then
  build/ludingcal collide cases/collide-adhesive.json --plot out/collision.png -o out/collide.json
  build/ludingcal sweep cases/sweep-sticking.json --plot out/sweep.png -o out/sweep.json
  echo "wrote out/collide.json, out/collision.png, out/sweep.json, out/sweep.png" >&2
fi
if build/ludingcal fit --help >/dev/null 2>&1 && [ -f cases/fit-noisy.json ]; then
  build/ludingcal fit cases/fit-noisy.json --plot out/fit.png -o out/fit.json
  echo "wrote out/fit.json and out/fit.png" >&2
fi
