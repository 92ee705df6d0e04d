#!/usr/bin/env bash
# Installs the Debian packages pcl_kinematics needs, then configures and builds a Release
# build in ./build with ccache and both cores. Safe to run again: it only does what is missing.
#
#   ./scripts/setup.sh            install + configure + build
#   SKIP_APT=1 ./scripts/setup.sh  configure + build only
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libpcl-dev libvtk9-dev libflann-dev libceres-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libx11-dev
  libcgal-dev
  python3
)

if [ "${SKIP_APT:-0}" != "1" ]; then
  SUDO=""
  if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    $SUDO apt-get update
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
  else
    echo "setup: all Debian packages are installed"
  fi
fi

BUILD_DIR="${BUILD_DIR:-build}"
# ccache keys on paths: relative to the checkout, so that every clone shares one cache.
export CCACHE_BASEDIR="$PWD"
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
fi
# One build at a time on this machine: the lock serialises concurrent callers.
flock "/tmp/pcl_kinematics_build.lock" cmake --build "$BUILD_DIR" --parallel "${JOBS:-2}"
