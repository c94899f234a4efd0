#!/usr/bin/env bash
# Installs every Debian package medialoop needs (build, tests, explorer, test data),
# unpacks CGAL's sample meshes, configures and builds. Idempotent: a second run only
# rebuilds what changed.
#   BUILD_DIR=build  CMAKE_ARGS="-DMEDIALOOP_SANITIZE=address"  bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libosd-dev libcgal-dev libeigen3-dev libboost-dev libtbb-dev libgmp-dev libmpfr-dev
  libglfw3-dev libimgui-dev libglm-dev libosmesa6-dev libgl-dev libstb-dev python3-glad python3-matplotlib
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcgal-demo xvfb xdotool x11-apps imagemagick
  parallel  # docs/BATCH.md: batch runs over a folder of meshes
  pybind11-dev python3-pybind11 python3-numpy python3-pytest  # the Python module (python/) and its tests
  clang libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer (libclang_rt.fuzzer) and clang's sanitizers
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# CGAL's mesh collection (libcgal-demo) for tests and benchmarks.
DATA_DIR="$BUILD_DIR/cgal-data"
if [ ! -f "$DATA_DIR/meshes/hand.off" ]; then
  mkdir -p "$DATA_DIR"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$DATA_DIR" --strip-components=1 data/meshes
fi

if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
