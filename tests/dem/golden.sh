#!/bin/sh
# Export golden files (tests/dem/golden/CODE.txt) of cases/collide-dem-liggghts.json, exact text.
# Usage: golden.sh LUDINGCAL SOURCE_DIR [--regenerate]
# Regenerate (after a deliberate change of an export): tests/dem/golden.sh build/ludingcal . --regenerate
set -u
bin=$1; src=$2; regen=${3:-}
status=0
for code in mercurydpm liggghts-luding liggghts-hysteresis liggghts-hysteresis-3.0.4 aspherix yade woo; do
  out=$("$bin" export "$src/cases/collide-dem-liggghts.json" --to "$code") || { echo "export --to $code failed"; status=1; continue; }
  if [ "$regen" = "--regenerate" ]; then printf '%s\n' "$out" > "$src/tests/dem/golden/$code.txt"; continue; fi
  printf '%s\n' "$out" | diff -u "$src/tests/dem/golden/$code.txt" - || { echo "export --to $code differs from golden"; status=1; }
done
# LAMMPS beyond the elastic limit: exit 2, a reason, no output on stdout.
out=$("$bin" export "$src/cases/collide-dem-liggghts.json" --to lammps 2>/dev/null); rc=$?
[ "$rc" -eq 2 ] && [ -z "$out" ] || { echo "lammps export: expected exit 2 and no output, got $rc"; status=1; }
exit $status
