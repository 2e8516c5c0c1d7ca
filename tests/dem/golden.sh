#!/bin/sh
# Export golden files, exact text: tests/dem/golden/CODE.txt of cases/collide-dem-liggghts.json (two
# spheres) and tests/dem/golden/wall-CODE.txt of cases/collide-damped-wall.json (sphere on a wall).
# Usage: golden.sh LUDINGCAL SOURCE_DIR [--regenerate]
# Regenerate (after a deliberate change of an export): tests/dem/golden.sh build/ludingcal . --regenerate
set -u
bin=$1; src=$2; regen=${3:-}
status=0
for pair in ":collide-dem-liggghts" "wall-:collide-damped-wall"; do
  prefix=${pair%%:*}; case_file="$src/cases/${pair#*:}.json"
  for code in mercurydpm liggghts-luding liggghts-hysteresis liggghts-hysteresis-3.0.4 aspherix yade woo; do
    golden="$src/tests/dem/golden/$prefix$code.txt"
    out=$("$bin" export "$case_file" --to "$code") || { echo "export $case_file --to $code failed"; status=1; continue; }
    if [ "$regen" = "--regenerate" ]; then printf '%s\n' "$out" > "$golden"; continue; fi
    printf '%s\n' "$out" | diff -u "$golden" - || { echo "export $case_file --to $code differs from golden"; status=1; }
  done
done
# LAMMPS beyond the elastic limit: exit 2, a reason, no output on stdout.
out=$("$bin" export "$src/cases/collide-dem-liggghts.json" --to lammps 2>/dev/null); rc=$?
[ "$rc" -eq 2 ] && [ -z "$out" ] || { echo "lammps export: expected exit 2 and no output, got $rc"; status=1; }
exit $status
