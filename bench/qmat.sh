#!/usr/bin/env bash
# Issue 25's side by side with Q-MAT (Li et al. 2015, "Computing medial axis transform by
# quadratic error minimization"): builds Q-MAT from its public source outside the project and
# runs `medialoop study mat --qmat` on the bundled meshes, the genus-2 shape and a generated
# torus: at each sphere count, the project's simplification and Q-MAT's, both of the project's
# full medial mesh and measured the same way (envelope's Hausdorff error to the limit surface in
# D, chi, crossing triangle pairs, seconds).
#   bash bench/qmat.sh QMAT_SOURCE_DIR [MESH ...]
# QMAT_SOURCE_DIR: a checkout of Q-MAT's CMake fork (github.com/Net-Maker/QMAT, MIT; it brings
# its own CGAL headers); it is built in $QMAT_BUILD (default /tmp/qmat-build) and never copied
# into this repository. QMAT=/path/to/QMAT skips the build. SPHERES (default 50,100,200,500,1000).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/medialoop}
if [ -z "${QMAT:-}" ]; then
  SRC=${1:?usage: bash bench/qmat.sh QMAT_SOURCE_DIR [MESH ...]  (or QMAT=binary bash bench/qmat.sh - [MESH ...])}
  BUILD=${QMAT_BUILD:-/tmp/qmat-build}
  cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" -j"$(nproc)" >/dev/null
  QMAT=$BUILD/QMAT
fi
shift || true
MESHES=("$@")
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
if [ ${#MESHES[@]} -eq 0 ]; then
  "$BIN" -q generate torus --nu 24 --nv 12 -o "$TMP/torus.off" >/dev/null
  MESHES=(assets/bunny440.off assets/eight400.off assets/hand480.off assets/knot640.off assets/elephant560.off "$TMP/torus.off")
fi
SPHERES=${SPHERES:-50,100,200,500,1000}
printf "%-14s %6s | %9s %9s %5s %6s %7s | %9s %9s %5s %6s %7s\n" mesh N "ours H/D" "V" chi cross "s" "Q-MAT H/D" "V" chi cross "s"
for mesh in "${MESHES[@]}"; do
  out="$TMP/$(basename "$mesh" .off)"
  "$BIN" -q study mat "$mesh" -l 4 --spheres "$SPHERES" --qmat "$QMAT" --no-plots -o "$out" >/dev/null
  python3 - "$out/summary.json" "$(basename "$mesh" .off)" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
ours = {r["target"]: r for r in d["rows"]}
theirs = {r["target"]: r for r in d["qmat"]["rows"]}
def cells(r):
    if r is None: return "%9s %9s %5s %6s %7s" % ("-", "", "", "", "")
    if "error" in r: return "%-41s" % ("failed: " + r["error"])[:41]
    t = r["topology"]
    return "%9.4f %9d %5d %6d %7.2f" % (r["envelope"]["hausdorff_D"], t["vertices"], t["euler_characteristic"],
                                        r["self_intersections"], r["seconds"])
for n in sorted(ours):
    print("%-14s %6s | %s | %s" % (sys.argv[2], "full" if n == 0 else n, cells(ours[n]), cells(theirs.get(n)) if n else ""))
PY
done
