#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang, ASan + UBSan) in build-fuzz and runs each
# for SECONDS (default 60) on a temporary copy of its seed corpus (tests/data/fuzz/<target>;
# the repository is never written). One line per target; exit 1 on any finding (crash,
# sanitizer report, exception other than InputError, timeout > 10 s per input, OOM), with the
# input and the log saved under $FUZZ_FINDINGS_DIR (default /tmp/fuzz-findings/<target>/).
#   bash scripts/fuzz.sh [SECONDS]          FUZZ_TARGETS="off cache" bash scripts/fuzz.sh 600
# FUZZ_SEED=N FUZZ_RUNS=M makes a run a fixed campaign: M inputs per target from seed N, the
# same inputs on every machine (CI replays one, so that a clean run here is a clean run there;
# new findings come from the open-ended runs with random seeds).
# Needs clang and libclang-rt-14-dev (scripts/setup.sh installs both).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
FINDINGS=${FUZZ_FINDINGS_DIR:-/tmp/fuzz-findings}
TARGETS=(${FUZZ_TARGETS:-off obj ply stl cache refine camera batch candidate ma})

command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (run scripts/setup.sh)" >&2; exit 2; }
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEDIALOOP_FUZZ=ON >/dev/null
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)" --target "${TARGETS[@]/#/fuzz_}" | grep -vE '^\[[0-9]+/[0-9]+\] ' || true
[ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzz: build failed" >&2; exit 2; }

# Corpus copies and the targets' scratch files (each input is written to a file) in memory
# when /dev/shm is there.
SCRATCH=/tmp; [ -d /dev/shm ] && [ -w /dev/shm ] && SCRATCH=/dev/shm
WORK=$(mktemp -d "$SCRATCH/medialoop-fuzz-run.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
export TMPDIR="$WORK"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/fuzz/ubsan.supp}
failed=0
for t in "${TARGETS[@]}"; do
  bin="$BUILD_DIR/fuzz/fuzz_$t"
  corpus="$WORK/$t/corpus" art="$WORK/$t/artifacts"
  mkdir -p "$corpus" "$art"
  cp tests/data/fuzz/"$t"/* "$corpus"/
  seeds=$(ls "$corpus" | wc -l)
  start=$(date +%s)
  rc=0
  # -timeout: one input running > 10 s is a hang; the outer timeout is a backstop.
  limit=(-max_total_time="$SECONDS_PER_TARGET")
  [ -n "${FUZZ_RUNS:-}" ] && limit=(-runs="$FUZZ_RUNS")
  timeout --signal=KILL $((SECONDS_PER_TARGET + 300)) "$bin" "${limit[@]}" -seed="${FUZZ_SEED:-0}" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$art/" "$corpus" \
    >"$WORK/$t/log" 2>&1 || rc=$?
  took=$(( $(date +%s) - start ))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$WORK/$t/log" | tail -1)
  if [ "$rc" -eq 0 ] && [ -z "$(ls -A "$art")" ]; then
    printf 'fuzz_%-7s ok       %8s runs in %4d s, corpus %d -> %d inputs\n' "$t" "${runs:-?}" "$took" "$seeds" "$(ls "$corpus" | wc -l)"
  else
    failed=1
    mkdir -p "$FINDINGS/$t"
    cp "$art"/* "$FINDINGS/$t"/ 2>/dev/null || true
    cp "$WORK/$t/log" "$FINDINGS/$t/fuzz_$t.log"
    what=$(grep -m1 -E '^SUMMARY:|fuzz finding:|ERROR: libFuzzer:|==ERROR:' "$WORK/$t/log" || echo "exit code $rc")
    printf 'fuzz_%-7s FINDING  after %d s: %s (inputs and log in %s/%s)\n' "$t" "$took" "$what" "$FINDINGS" "$t"
  fi
done
exit $failed
