#!/usr/bin/env bash
# Installs what ludingcal needs on Debian 12 (as root, or through sudo) and builds it in build/.
# Idempotent: packages already present are not installed again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libnlopt-cxx-dev libgsl-dev libcli11-dev
          nlohmann-json3-dev catch2 gnuplot-nox libbenchmark-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib  # python/: import ludingcal
          liggghts yade)  # the real DEM clients of tests/dem (docs/dialects.md "Verification")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_type="${LUDINGCAL_BUILD_TYPE:-Release}"
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j"$(nproc)"
