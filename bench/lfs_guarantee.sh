#!/usr/bin/env bash
# Issue 21's figures: is the eps-guarantee true against an lfs medialoop did not compute?
# Per mesh, with the lfs accuracy options at their defaults ("on": --near-focal-accuracy
# 1e-3, --lfs-error-target 0.02) and off (both 0, the uniform soups and the tau test alone):
#   axis     wall time of `axis --no-cache -j 1` (the medial axis alone)
#   sample   per eps: `analyze` (the tight sampling, checked on a level-ALEVEL tessellation
#            against the computed lfs, and against the independent lfs: Loop refinement with
#            exact limit masks to >= 200k points, their largest empty tangent balls)
#   remesh, rates at REMESH_EPS: their meshes' vertices checked against the same independent
#            lfs by `evaluate --reference-points`
# Columns: violations against the computed lfs outside delta (remesh, rates: the vertices'
# largest d(p, Q)/lfs instead, from `evaluate`), violations against the independent lfs, the
# largest d(p, Q)/lfs_ref, computed lfs / lfs_ref (max), eta, triangles, wall seconds.
#   Usage: bash bench/lfs_guarantee.sh [MESH ...]   (default: every assets/*.off)
# Environment: BIN (default build/bin/medialoop), EPS (default "1 0.5 0.25"), REMESH_EPS
# (default 0.5), ALEVEL (default 4), MODES (default "on off"), KEEP (folder for the outputs).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/medialoop}
EPS=${EPS:-"1 0.5 0.25"}
REMESH_EPS=${REMESH_EPS:-0.5}
ALEVEL=${ALEVEL:-4}
MODES=${MODES:-"on off"}
OUT=${KEEP:-$(mktemp -d)}
mkdir -p "$OUT"
if [ $# -eq 0 ]; then set -- assets/*.off; fi

flags() { [ "$1" = on ] && echo "" || echo "--near-focal-accuracy 0 --lfs-error-target 0"; }

field() {  # field FILE PYTHON-EXPRESSION-ON-d
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}

printf '%-12s %-4s %-8s %-6s %9s %9s %9s %9s %7s %9s %8s\n' mesh mode command eps viol_lfs viol_ref d/lfs_ref lfs/ref eta triangles seconds
for mesh in "$@"; do
  name=$(basename "$mesh" .off)
  for mode in $MODES; do
    f=$(flags "$mode")
    d="$OUT/$name-$mode"
    mkdir -p "$d"
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    "$BIN" axis "$mesh" --no-cache -j 1 $f -o "$d/axis" > "$d/axis.log" 2>&1
    t=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$start" "$(date +%s.%N)")
    eta=$(field "$d/axis/summary.json" "'-' if not d.get('lfs_error') else f\"{d['lfs_error']['eta']:.3f}\"")
    printf '%-12s %-4s %-8s %-6s %9s %9s %9s %9s %7s %9s %8s\n' "$name" "$mode" axis - - - - - "$eta" - "$t"
    for eps in $EPS; do
      a="$d/sample-$eps"
      start=$(date +%s.%N)
      # shellcheck disable=SC2086
      "$BIN" analyze "$mesh" --eps "$eps" --analysis-level "$ALEVEL" --reference-level 0 --cache-dir "$d/cache" $f \
        -o "$a" > "$a.log" 2>&1
      t=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")
      field "$a/summary.json" "' '.join(str(x) for x in ['%-12s' % '$name', '%-4s' % '$mode', '%-8s' % 'sample', '%-6s' % '$eps',
        '%9d' % d['violations'], '%9s' % d['independent_lfs'].get('violations', 'skip'),
        '%9.4f' % d['independent_lfs'].get('ratio_max', float('nan')),
        '%9.4f' % d['independent_lfs'].get('lfs_over_lfs_ref_max', float('nan')),
        '%7s' % ('-' if not d.get('lfs_error') else '%.3f' % d['lfs_error']['eta']), '%9d' % d['triangles'], '%8s' % '$t'])"
    done
    for cmd in remesh rates; do
      r="$d/$cmd"
      start=$(date +%s.%N)
      # shellcheck disable=SC2086
      "$BIN" "$cmd" "$mesh" --eps "$REMESH_EPS" --cache-dir "$d/cache" $f -o "$r" > "$r.log" 2>&1
      t=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")
      obj=$(ls "$r"/*.obj | head -1)
      # shellcheck disable=SC2086
      "$BIN" evaluate "$mesh" --candidate "$obj" --eps "$REMESH_EPS" --reference-points 200000 --cache-dir "$d/cache" $f \
        -o "$r-eval" > "$r-eval.log" 2>&1
      field "$r-eval/summary.json" "' '.join(str(x) for x in ['%-12s' % '$name', '%-4s' % '$mode', '%-8s' % '$cmd', '%-6s' % '$REMESH_EPS',
        '%9.4f' % d['vertex_eps'], '%9s' % d['independent_lfs'].get('violations', 'skip'),
        '%9.4f' % d['independent_lfs'].get('ratio_max', float('nan')),
        '%9.4f' % d['independent_lfs'].get('lfs_over_lfs_ref_max', float('nan')),
        '%7s' % ('-' if not d.get('lfs_error') else '%.3f' % d['lfs_error']['eta']), '%9d' % d['candidate_triangles'], '%8s' % '$t'])"
    done
  done
done
echo "outputs in $OUT"
