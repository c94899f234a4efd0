#!/usr/bin/env bash
# The main job on the bundled default mesh (assets/hand480.off): set up, validate, compute
# the medial axis and lfs, eps-sample and triangulate, and render pictures headless.
# Results go to results/ (override with OUT=...). Works with or without a display.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
BIN="$BUILD_DIR/bin"
MESH=${MESH:-assets/hand480.off}
OUT=${OUT:-results}
LEVEL=${LEVEL:-8}
EPS=${EPS:-0.5}
mkdir -p "$OUT"

"$BIN/medialoop" validate "$MESH" | tee "$OUT/validate.txt"
"$BIN/medialoop" tessellate "$MESH" --level "$LEVEL" -o "$OUT/limit_surface.obj"
"$BIN/medialoop" axis "$MESH" --level "$LEVEL" --out "$OUT/axis" --spheres 20
"$BIN/medialoop" sample "$MESH" --level "$LEVEL" --eps "$EPS" --out "$OUT/sample"

# Pictures through OSMesa: no display needed.
render() {
  "$BIN/medialoop-explorer" --headless --mesh "$MESH" --level "$LEVEL" --eps "$EPS" --size 1280x800 \
    --layers "$1" --screenshot "$OUT/$2.png" ${3:-}
}
render surface,patches,control,extraordinary surface
render ma-inner,surface inner_ma "--opacity surface=0.25"
render ma-outer,surface outer_ma "--opacity surface=0.4"
render lfs lfs
render eps eps_depth
render surface,lfs ui "--ui"
# The spike inspector: EV panel with both evaluators' radii, MA by sphere status, Bfr's
# Gregory caps; and lfs(exact) - lfs(Bfr) on the surface.
render ev-panel,ma-inner-status,surface,gregory ev_panel "--ui --compare --opacity surface=0.3"
render lfs-diff,extraordinary lfs_diff
render ma-inner,surface slice "--slice --clip 0,90,0.28 --pick-vertex 126 --opacity surface=0.35"
echo "main job done: results in $OUT/ (axis/, sample/, *.png)"
