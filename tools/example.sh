#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on bundled examples: a hysteresis loop
# (curve + plot), a collision, a restitution sweep and a fit.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
mkdir -p out
build/ludingcal curve cases/curve-section5.json --plot out/hysteresis.png -o out/curve.json
build/ludingcal collide cases/collide-adhesive.json --plot out/collision.png -o out/collide.json
build/ludingcal sweep cases/sweep-sticking.json --plot out/sweep.png -o out/sweep.json
build/ludingcal fit cases/fit-example.json --plot out/fit.png -o out/fit.json
# The fitted parameters as LIGGGHTS input lines, and a LIGGGHTS replay at its time step
# against the exact continuum answer (docs/dialects.md).
build/ludingcal export out/fit.json --to liggghts-luding -o out/fit.liggghts  # a continuum fit: at t_c/50 unless --dt
build/ludingcal collide cases/collide-dem-liggghts.json -o out/collide-dem.json
echo "wrote out/{curve,collide,sweep,fit,collide-dem}.json, out/fit.liggghts and out/{hysteresis,collision,sweep,fit}.png" >&2
