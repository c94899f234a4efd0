#!/usr/bin/env bash
# core/ is layered base -> mesh -> surface -> medial -> sampling -> {pipeline, io}: a file
# may include its own layer and the layers below it, never one above or beside it.
# Usage: check_layers.sh CORE_DIR   (exit 1 and one line per violation if any)
set -euo pipefail
core=${1:?core folder}
rank() {
  case $1 in
    base) echo 0 ;; mesh) echo 1 ;; surface) echo 2 ;; medial) echo 3 ;; sampling) echo 4 ;;
    pipeline|io) echo 5 ;; *) echo -1 ;;
  esac
}
bad=0; files=0
for dir in "$core"/include/medialoop/* "$core"/src/*; do
  [ -d "$dir" ] || continue
  layer=$(basename "$dir"); own=$(rank "$layer")
  if [ "$own" -lt 0 ]; then echo "unknown layer folder: $dir"; bad=1; continue; fi
  while IFS= read -r -d '' f; do
    files=$((files + 1))
    # "medialoop/LAYER/X.h" (public) and "LAYER/X.h" (internal) includes
    while IFS= read -r inc; do
      dep=${inc#medialoop/}; dep=${dep%%/*}
      r=$(rank "$dep"); [ "$r" -lt 0 ] && continue
      if [ "$dep" != "$layer" ] && [ "$r" -ge "$own" ]; then
        echo "layer violation: $f ($layer) includes \"$inc\" ($dep)"; bad=1
      fi
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
    # headers at the top of medialoop/ belong in a layer
  done < <(find "$dir" -type f \( -name '*.h' -o -name '*.cpp' \) -print0)
done
for f in "$core"/include/medialoop/*.h "$core"/src/*.cpp; do
  [ -e "$f" ] && { echo "outside any layer: $f"; bad=1; }
done
[ "$files" -gt 0 ] || { echo "no core sources found under $core"; exit 1; }
[ "$bad" -eq 0 ] && echo "layers ok: $files files"
exit $bad
