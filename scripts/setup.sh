#!/usr/bin/env bash
# Installs the Debian packages mlei needs (when missing) and builds it.
#   scripts/setup.sh            release build in build/release
#   scripts/setup.sh sanitize   also an AddressSanitizer + UBSan build in build/sanitize
# Environment: MLEI_JOBS (parallel build jobs, default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake g++ ninja-build pkg-config
  libeigen3-dev libnlopt-cxx-dev libcerf-dev libtbb-dev libcli11-dev nlohmann-json3-dev libboost-dev
  libmujoco-dev libqhull-dev libosmesa6-dev libgif-dev zlib1g-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  python3 python3-matplotlib python3-numpy python3-dev pybind11-dev python3-pandas python3-pytest
  python3-venv python3-pip python3-setuptools python3-wheel
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="${MLEI_JOBS:-$(nproc)}"
build() {  # build DIR TYPE [extra cmake args]
  local dir=$1 type=$2; shift 2
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}
build build/release Release
if [ "${1:-}" = "sanitize" ]; then
  build build/sanitize RelWithDebInfo -DMLEI_SANITIZE=ON -DMLEI_BUILD_BENCHMARKS=OFF
fi
