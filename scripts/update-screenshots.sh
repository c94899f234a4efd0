#!/usr/bin/env bash
# Re-renders the explorer's reference screenshots (screenshots/*.png) headless through
# OSMesa, after an intended visual change. Look at every image before committing it.
#   BUILD_DIR=build bash scripts/update-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/build.ninja" ] && [ ! -f "$BUILD_DIR/Makefile" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DMEDIALOOP_BUILD_TESTS=ON
fi
cmake --build "$BUILD_DIR" --target update-screenshots -j 1
