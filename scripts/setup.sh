#!/usr/bin/env bash
# Sets up hairgan on Debian 12: installs every system package the build needs (apt-get), then
# configures and builds into build/. Nothing else is downloaded, at build or at run time.
#   bash scripts/setup.sh            install packages (when missing) and build
#   HAIRGAN_BUILD_DIR=dir ...        build somewhere else (default: build)
#   HAIRGAN_SKIP_APT=1 ...           do not touch system packages
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libpng-dev zlib1g-dev
  libtorch-dev libgloo-dev
  libopencv-dev
  libdlib-dev libdlib-data
  libopenvdb-dev libboost-iostreams-dev libtbb-dev
  python3-skimage python3-numpy
)

if [ "${HAIRGAN_SKIP_APT:-0}" != 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    sudo_cmd=()
    [ "$(id -u)" = 0 ] || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi

build_dir="${HAIRGAN_BUILD_DIR:-build}"
jobs="$(nproc)"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"
echo "setup: built $build_dir/hairgan"
