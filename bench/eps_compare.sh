#!/usr/bin/env bash
# Issue 12 section 4, the comparison as a number: per mesh and eps in {1, 0.5, 0.25}, the
# triangles and time of every way medialoop has to make an eps-sample of the limit surface,
# each with its largest measured d(p, Q)/lfs(p), the violations of d(p, Q) < eps lfs(p) and
# the smallest triangle angle:
#   uniform       the smallest uniform tessellation level whose vertices pass `analyze`
#   sample-seed   `sample --criterion seed` (the seed's lfs(c) > 3r/eps, Eq. 3.13)
#   sample-tight  `sample --criterion tight` (the default, docs/EPS_CRITERION.md)
#   remesh        `remesh` (CGAL Mesh_3, facet size 0.8 eps lfs, refined until the eps
#                 certificate holds; the row says after how many rounds)
#   rates-min     `rates --from min` (per-patch Bfr rates, every facet passing the tight criterion)
#
#   Usage: bash bench/eps_compare.sh [MESH ...]
#   (default: assets/hand480.off assets/eight400.off assets/bunny440.off and the torus of the
#   tests, `medialoop generate torus --R 3 --r 1 --nu 24 --nv 12`)
# Environment: BIN (medialoop binary, default build/bin/medialoop), LEVEL (foot-point level l of
# the medial axis every lfs-aware method uses, default 3), ALEVEL (analysis level, default 33:
# odd, so that the check points are not the vertices of a uniform candidate of even level),
# EPS (default "1 0.5 0.25"), TIMEOUT (seconds per command, default 900), KEEP (folder to keep
# every output in, for pictures; default a temporary folder, removed at the end), UNIFORM_START
# (the smallest uniform level tried, default 2), METHODS (default "uniform sample remesh rates":
# the rows to make).
#
# Figures: d(p, Q)/lfs(p) is measured by the same check for every method (EpsAnalysis: the
# vertices of a level-ALEVEL tessellation of the limit surface, lfs from the same medial axis),
# `analyze` for the uniform level and the samplings, the analyses `remesh` and `rates` write.
# Time: the method's own stage with the medial axis from the cache (summary.json: `eps
# sampling`, `remesh.seconds`, `rates.seconds`); for the uniform level the wall time of
# `tessellate`, which needs no medial axis; the medial axis itself is timed once per mesh.
# Minimum angle: remesh's summary, else computed here from the OBJ.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/medialoop}
LEVEL=${LEVEL:-3}
ALEVEL=${ALEVEL:-33}
EPS_LIST=${EPS:-1 0.5 0.25}
TIMEOUT=${TIMEOUT:-900}
METHODS=${METHODS:-uniform sample remesh rates}
want() { [[ " $METHODS " == *" $1 "* ]]; }
[ -x "$BIN" ] || { echo "eps_compare: no medialoop binary at $BIN (set BIN)" >&2; exit 2; }
if [ -n "${KEEP:-}" ]; then WORK=$KEEP; mkdir -p "$WORK"; else WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT; fi
CACHE="$WORK/cache"
MESHES=("$@")
if [ ${#MESHES[@]} -eq 0 ]; then
  "$BIN" -q generate torus --R 3 --r 1 --nu 24 --nv 12 -o "$WORK/torus.off" > /dev/null
  MESHES=(assets/hand480.off assets/eight400.off assets/bunny440.off "$WORK/torus.off")
fi

j() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
# Smallest interior angle (degrees) over the triangles of an OBJ.
minangle() {
  python3 - "$1" <<'EOF'
import math, sys
v, best = [], 180.0
for line in open(sys.argv[1]):
    if line.startswith('v '):
        v.append(tuple(map(float, line.split()[1:4])))
    elif line.startswith('f '):
        f = [v[int(t.split('/')[0]) - 1] for t in line.split()[1:4]]
        for i in range(3):
            a, b, c = f[i], f[(i + 1) % 3], f[(i + 2) % 3]
            u = [b[k] - a[k] for k in range(3)]; w = [c[k] - a[k] for k in range(3)]
            nu, nw = math.sqrt(sum(x * x for x in u)), math.sqrt(sum(x * x for x in w))
            if nu == 0 or nw == 0: best = 0.0; continue
            cosine = max(-1.0, min(1.0, sum(u[k] * w[k] for k in range(3)) / (nu * nw)))
            best = min(best, math.degrees(math.acos(cosine)))
print(f"{best:.1f}")
EOF
}
# Runs a command under the timeout; on failure prints why (timeout, or the command's one line).
run() {
  local log=$1; shift
  timeout "$TIMEOUT" nice -n 19 "$@" > "$log" 2>&1
  local rc=$?
  if [ $rc -eq 124 ]; then echo "timed out after ${TIMEOUT} s"; return 1; fi
  if [ $rc -ne 0 ]; then echo "failed: $(grep -m1 'error' "$log" | sed 's/^medialoop: error: //' | cut -c1-110)"; return 1; fi
  return 0
}
row() { printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n" "$@"; }

echo "medialoop eps comparison: l = $LEVEL, analysis level $ALEVEL, $(date -u +%Y-%m-%d), $(nproc) cores"
for mesh in "${MESHES[@]}"; do
  name=$(basename "${mesh%.*}")
  out="$WORK/$name"; mkdir -p "$out"
  t0=$(date +%s.%N)
  if ! why=$(run "$out/axis.log" "$BIN" -q axis "$mesh" -l "$LEVEL" --cache-dir "$CACHE" -o "$out/axis"); then
    echo "== $name: medial axis $why"; continue
  fi
  t1=$(date +%s.%N)
  faces=$(j "$out/axis/summary.json" "d['control_mesh']['faces']")
  printf "\n== %s (%s control faces): medial axis at l = %s in %.1f s (shared by every method but uniform)\n\n" \
    "$name" "$faces" "$LEVEL" "$(python3 -c "print($t1 - $t0)")"
  row mesh eps method triangles "time (s)" "max d/lfs" violations "min angle"
  row --- --- --- --- --- --- --- ---
  uniform_start=${UNIFORM_START:-2}  # a level known to fail at the largest eps saves its analyses
  for eps in $EPS_LIST; do
    common=(-l "$LEVEL" --cache-dir "$CACHE")
    # --- uniform: levels upward from the one that passed at the larger eps --------------
    found=""
    want uniform || found=skip
    [ "$found" = skip ] || for L in 2 3 4 6 8 12 16 24 32 48 64 96 128; do
      [ "$L" -lt "$uniform_start" ] && continue
      d="$out/uniform-$eps-$L"
      if ! why=$(run "$d.log" "$BIN" -q analyze "$mesh" --eps "$eps" "${common[@]}" --analysis-level "$ALEVEL" \
                 --reference-level 0 --uniform-level "$L" -o "$d"); then
        found="> level $L ($why)"; break
      fi
      if [ "$(j "$d/summary.json" "d['violations']")" = "0" ]; then found=$L; break; fi
      found="> level $L"
    done
    if [ "$found" = skip ]; then :
    elif [[ "$found" =~ ^[0-9]+$ ]]; then
      uniform_start=$found
      d="$out/uniform-$eps-$found"
      s0=$(date +%s.%N)
      run "$d/tess.log" "$BIN" -q tessellate "$mesh" --level "$found" -o "$d/uniform.obj" > /dev/null
      s1=$(date +%s.%N)
      row "$name" "$eps" "uniform (level $found)" "$(j "$d/summary.json" "d['triangles']")" \
        "$(python3 -c "print(f'{$s1 - $s0:.2f}')")" "$(j "$d/summary.json" "round(d['ratio_max'], 3)")" \
        "$(j "$d/summary.json" "d['violations']")" "$(minangle "$d/uniform.obj")"
    else
      row "$name" "$eps" "uniform" "$found" "" "" "" ""
    fi
    # --- sample with either criterion --------------------------------------------------
    for crit in seed tight; do
      want sample || continue
      d="$out/sample-$crit-$eps"
      if ! why=$(run "$d.log" "$BIN" -q sample "$mesh" --eps "$eps" --criterion "$crit" "${common[@]}" -o "$d"); then
        row "$name" "$eps" "sample --criterion $crit" "$why" "" "" "" ""; continue
      fi
      a="$out/analyze-$crit-$eps"
      if why=$(run "$a.log" "$BIN" -q analyze "$mesh" --eps "$eps" --criterion "$crit" "${common[@]}" \
               --analysis-level "$ALEVEL" --reference-level 0 -o "$a"); then
        ratio=$(j "$a/summary.json" "round(d['ratio_max'], 3)"); viol=$(j "$a/summary.json" "d['violations']")
      else ratio="analyze $why"; viol=""; fi
      row "$name" "$eps" "sample --criterion $crit" "$(j "$d/summary.json" "d['sampling']['triangles']")" \
        "$(j "$d/summary.json" "round(d['timings_s'].get('eps sampling', 0), 2)")" "$ratio" "$viol" "$(minangle "$d/eps_mesh.obj")"
    done
    # --- remesh ----------------------------------------------------------------------
    d="$out/remesh-$eps"
    if ! want remesh; then :
    elif why=$(run "$d.log" "$BIN" -q remesh "$mesh" --eps "$eps" "${common[@]}" --analysis-level "$ALEVEL" -o "$d"); then
      rounds=$(j "$d/summary.json" "len(d['certificate']['rounds']) if d.get('certificate') else 0")
      proven=$(j "$d/summary.json" "'certified' if d.get('certificate') and d['certificate']['certified'] else 'NOT certified'")
      row "$name" "$eps" "remesh ($proven, $rounds round$([ "$rounds" = 1 ] || echo s))" "$(j "$d/summary.json" "d['remesh']['triangles']")" \
        "$(j "$d/summary.json" "round(d['remesh']['seconds'], 2)")" "$(j "$d/summary.json" "round(d['analysis']['ratio_max'], 3)")" \
        "$(j "$d/summary.json" "d['analysis']['violations']")" "$(j "$d/summary.json" "round(d['remesh']['min_angle_deg'], 1)")"
    else row "$name" "$eps" "remesh" "$why" "" "" "" ""; fi
    # --- rates --from min --------------------------------------------------------------
    d="$out/rates-$eps"
    if ! want rates; then :
    elif why=$(run "$d.log" "$BIN" -q rates "$mesh" --eps "$eps" --from min "${common[@]}" --analysis-level "$ALEVEL" -o "$d"); then
      row "$name" "$eps" "rates --from min" "$(j "$d/summary.json" "d['mesh']['triangles']")" \
        "$(j "$d/summary.json" "round(d['rates']['seconds'], 2)")" "$(j "$d/summary.json" "round(d['analysis']['ratio_max'], 3)")" \
        "$(j "$d/summary.json" "d['analysis']['violations']")" "$(minangle "$d/rates_mesh.obj")"
    else row "$name" "$eps" "rates --from min" "$why" "" "" "" ""; fi
  done
done
