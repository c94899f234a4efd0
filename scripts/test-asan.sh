#!/usr/bin/env bash
# ASan + UBSan build (build-asan, no explorer) running the fast test subset: validation and
# bad input (library and CLI), mesh formats, tessellation, Loop limit surface, generators,
# refinement, decimation, exact evaluator, extraordinary vertices, layers, pipeline. The
# slow medial-axis, lfs and eps suites stay in the normal run (ASan is ~3x slower).
# Any sanitizer report fails its test: ASan aborts, UBSan halts, leaks are reported.
#   bash scripts/test-asan.sh            (after scripts/setup.sh has installed the packages)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${ASAN_BUILD_DIR:-build-asan}
TEST_TARGETS=(test_validation test_tessellation test_loop_surface test_generators test_exact_evaluator
              test_extraordinary test_pipeline)
# Pipeline: only the tests without wall-clock bounds (cancel within 5 s, worker idle within
# 30 s), which ASan's slowdown (~10x on the sphere stage) breaks without a real fault.
FAST='^((AllBadFiles/BadInput|Validation|ValidationMessages|MeshFormats|Assets|Tessellation|LoopLimitSurface|Generators|LoopRefine|Decimation|ExactEvaluator|Extraordinary|Layers)\.|Pipeline\.(StagesReportProgressInOrder|BadMeshIsAnErrorMessage)$)'

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

# CGAL's sample meshes, as scripts/setup.sh unpacks them for the normal build.
if [ ! -f "$BUILD_DIR/cgal-data/meshes/hand.off" ]; then
  mkdir -p "$BUILD_DIR/cgal-data"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$BUILD_DIR/cgal-data" --strip-components=1 data/meshes
fi
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMEDIALOOP_SANITIZE=address -DMEDIALOOP_BUILD_EXPLORER=OFF >/dev/null
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)" --target "${TEST_TARGETS[@]}"

log=$(mktemp)
trap 'rm -f "$log"' EXIT
rc=0
ctest --test-dir "$BUILD_DIR" -R "$FAST" --output-on-failure --timeout 600 -j "$(nproc)" 2>&1 | tee "$log" || rc=$?
# A report inside a child process (the CLI under test) that the test itself tolerated is
# still a failure.
if grep -qE '^(==[0-9]+==ERROR: (AddressSanitizer|LeakSanitizer)|SUMMARY: UndefinedBehaviorSanitizer|.*runtime error: )' "$log"; then
  echo "test-asan: sanitizer report in the output above" >&2
  rc=1
fi
n=$(sed -n 's/.*tests passed, [0-9]* tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -1)
[ "${n:-0}" -gt 0 ] || { echo "test-asan: no test matched $FAST" >&2; rc=1; }
exit $rc
