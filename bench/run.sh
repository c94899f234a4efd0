#!/usr/bin/env bash
# Prints the benchmark figures of issues 2-4: evaluation rate and tessellation times, medial
# axis wall time / foot points per second / peak memory at l = 4, 8, 12 with 1 and 2
# threads, and eps-sampling time, samples and triangles with the uniform level that would
# satisfy the same eps-condition.   Usage: bash bench/run.sh [MESH ...]
# LARGE=1 (or only LARGE=only) adds the issue-11 figures: CGAL's armadillo and bunny00 at l = 1
# and the generated icosphere level 3 at l = 4, with 1 and 2 threads (wall and user CPU time,
# peak memory, time per stage), the 1-vs-2-thread byte comparison of their outputs and the
# emptiness check against a level-8 tessellation (axis --check-emptiness). The
# meshes come from scripts/setup.sh (<build>/cgal-data/meshes).
# STUDY=1 (or STUDY=only) adds issue 27's study figure: `study compare --levels 2,4` on the
# first mesh, cold (no cache) and warm (spheres and lfs refinement cached), wall and user time.
# CURVE=1 (or CURVE=only) adds the cost per foot point from l = 4 to l = 32 (see curve below),
# each level also with the built-in Voronoi-pole baseline (axis --method poles) on the same points.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/medialoop}
MESHES=("$@"); [ ${#MESHES[@]} -eq 0 ] && MESHES=(assets/hand480.off assets/eight400.off)
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
j() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

large() {
  local data=${CGAL_DATA:-$(dirname "$BIN")/../cgal-data/meshes}
  "$BIN" -q generate icosphere --level 3 -o "$TMP/ico3.off" >/dev/null
  for spec in "$data/armadillo.off 1" "$data/bunny00.off 1" "$TMP/ico3.off 4"; do
    read -r mesh level <<< "$spec"
    [ -f "$mesh" ] || { echo "skip $mesh (run scripts/setup.sh)"; continue; }
    for threads in 1 2; do
      out="$TMP/large-$threads"; rm -rf "$out"
      /usr/bin/time -f "%e %U %M" -o "$TMP/time" "$BIN" -q -j "$threads" axis "$mesh" -l "$level" --no-cache -o "$out"
      read -r wall user kb < "$TMP/time"
      n=$(j "$out/summary.json" "d['foot_points']")
      stages=$(j "$out/summary.json" "', '.join(f'{k} {v:.1f} s' for k, v in d['timings_s'].items() if v >= 0.05)")
      calls=$(j "$out/summary.json" "round(d['medial_axis']['inner']['closest_point_calls_per_sphere'],1)")
      printf "%s l=%d threads=%d: %6.2f s wall, %6.2f s user, peak %5.0f MiB, %d foot points, %.1f us user per foot point, %s closest-point calls per inner sphere (%s)\n" \
        "$(basename "$mesh")" "$level" "$threads" "$wall" "$user" "$(python3 -c "print($kb/1024)")" "$n" \
        "$(python3 -c "print(1e6*$user/$n)")" "$calls" "$stages"
    done
    same=yes
    for f in spheres_inner.csv spheres_outer.csv ma_inner.ma ma_outer.ma; do cmp -s "$TMP/large-1/$f" "$TMP/large-2/$f" || same=no; done
    echo "$(basename "$mesh"): outputs byte-identical with 1 and 2 threads: $same"
    # The definition check: no sample of a level-8 tessellation inside any sphere (axis --check-emptiness).
    "$BIN" -q -j 2 axis "$mesh" -l "$level" --no-cache --check-emptiness 8 -o "$TMP/empty"
    j "$TMP/empty/summary.json" "'{}: emptiness check at level {dense_level}: {dense_points} samples, worst penetration {worst_penetration_D:.3g} D, {spheres_penetrating} of {spheres_checked} spheres beyond {tolerance_D:.3g} D'.format('$(basename "$mesh")', **d['emptiness_check'])"
  done
}
# CURVE=1 (or only CURVE=only): the cost per foot point from l = 4 to l = 32 on the first mesh,
# 1 thread, user CPU time (steady under load), with the sphere stage on its own.
curve() {
  local mesh=${MESHES[0]}
  echo "== cost per foot point, $mesh, 1 thread"
  for level in 4 8 16 32; do
    out="$TMP/curve-$level"; rm -rf "$out"
    /usr/bin/time -f "%e %U %M" -o "$TMP/time" "$BIN" -q -j 1 axis "$mesh" -l "$level" --no-cache -o "$out"
    read -r wall user kb < "$TMP/time"
    n=$(j "$out/summary.json" "d['foot_points']")
    spheres=$(j "$out/summary.json" "d['timings_s']['medial spheres']")
    printf "l=%-2d %7d foot points: %6.2f s wall, %6.2f s user, %5.1f us user per foot point, spheres %5.1f us per foot point, peak %5.0f MiB\n" \
      "$level" "$n" "$wall" "$user" "$(python3 -c "print(1e6*$user/$n)")" "$(python3 -c "print(1e6*$spheres/$n)")" "$(python3 -c "print($kb/1024)")"
    # The power-crust-free comparison on the same foot points: the built-in Voronoi poles
    # (CGAL Delaunay; power crust's first stage) through the same command and writers.
    /usr/bin/time -f "%e %U %M" -o "$TMP/time" "$BIN" -q -j 1 axis "$mesh" -l "$level" --no-cache --method poles -o "$out-poles"
    read -r pwall puser pkb < "$TMP/time"
    printf "      Voronoi poles, same points: %6.2f s wall, %6.2f s user, peak %5.0f MiB; smooth / poles user time %.2f\n" \
      "$pwall" "$puser" "$(python3 -c "print($pkb/1024)")" "$(python3 -c "print($user/max($puser,1e-3))")"
  done
}
study() {
  local mesh=${MESHES[0]}
  for run in cold warm; do
    local cache=(--cache-dir "$TMP/study-cache"); [ "$run" = cold ] && cache=(--no-cache)
    [ "$run" = warm ] && "$BIN" -q study compare "$mesh" --levels 2,4 --cache-dir "$TMP/study-cache" -o "$TMP/study-fill"
    /usr/bin/time -f "%e %U %M" -o "$TMP/time" "$BIN" -q study compare "$mesh" --levels 2,4 "${cache[@]}" -o "$TMP/study-$run"
    read -r wall user kb < "$TMP/time"
    printf "study compare %s --levels 2,4 (%s): %6.2f s wall, %6.2f s user, peak %5.0f MiB\n" \
      "$(basename "$mesh")" "$run" "$wall" "$user" "$(python3 -c "print($kb/1024)")"
  done
}
[ -n "${LARGE:-}" ] && large
[ -n "${CURVE:-}" ] && curve
[ -n "${STUDY:-}" ] && study
[ "${LARGE:-}" = only ] || [ "${CURVE:-}" = only ] || [ "${STUDY:-}" = only ] && exit 0

for mesh in "${MESHES[@]}"; do
  echo "== $mesh"
  [ -n "${SKIP_AXIS:-}" ] || "$BIN" -q bench "$mesh"
  [ -n "${SKIP_AXIS:-}" ] || for level in 4 8 12; do
    for threads in 1 2; do
      out="$TMP/axis-$level-$threads"
      /usr/bin/time -f "%e %M" -o "$TMP/time" "$BIN" -q -j "$threads" axis "$mesh" -l "$level" --no-cache -o "$out"
      read -r wall kb < "$TMP/time"
      n=$(j "$out/summary.json" "d['foot_points']")
      calls=$(j "$out/summary.json" "round(d['medial_axis']['inner']['closest_point_calls_per_sphere'],1)")
      steps=$(j "$out/summary.json" "round(d['medial_axis']['inner']['radius_steps_per_sphere'],2)")
      printf "axis l=%-2d threads=%d: %6.2f s wall, %7d foot points, %8.0f foot points/s, peak %5.0f MiB, %s closest-point calls and %s radius steps per inner sphere\n" \
        "$level" "$threads" "$wall" "$n" "$(python3 -c "print($n/$wall)")" "$(python3 -c "print($kb/1024)")" "$calls" "$steps"
    done
  done
  for eps in 1 0.5 0.2; do
    out="$TMP/sample-$eps"
    /usr/bin/time -f "%e" -o "$TMP/time" "$BIN" -q sample "$mesh" --eps "$eps" --cache-dir "$TMP/cache" -o "$out"
    s=$(j "$out/summary.json" "d['sampling']['samples']"); t=$(j "$out/summary.json" "d['sampling']['triangles']")
    st=$(j "$out/summary.json" "round(d['timings_s'].get('eps sampling',0),2)")
    # Smallest uniform level whose vertices satisfy the same eps-condition, checked at level 33:
    # an odd level, so that the check points do not coincide with the candidates' vertices.
    for L in 2 4 6 8 12 16 24 32 48 64; do
      "$BIN" -q analyze "$mesh" --eps "$eps" --analysis-level 33 --reference-level 0 --uniform-level "$L" \
        --cache-dir "$TMP/cache" -o "$TMP/an" || break
      v=$(j "$TMP/an/summary.json" "d['violations']")
      if [ "$v" = "0" ]; then ut=$(j "$TMP/an/summary.json" "d['triangles']"); break; fi
      ut="> level $L"
    done
    printf "sample eps=%-4s: %6.2f s sampling, %7d samples, %8d triangles; uniform level %s with %s triangles satisfies it\n" \
      "$eps" "$st" "$s" "$t" "$L" "$ut"
  done
done
