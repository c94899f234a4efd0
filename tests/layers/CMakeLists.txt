# The layer order of core/ (core/README.md), checked over every include.
add_test(NAME Layers.CoreIncludesOnlyDownwards
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${CMAKE_SOURCE_DIR}/core)
# The check itself must catch an upward include: a copy of core with one planted.
add_test(NAME Layers.CheckCatchesUpwardInclude
  COMMAND bash -c "d=$(mktemp -d) && cp -r '${CMAKE_SOURCE_DIR}/core/include' '${CMAKE_SOURCE_DIR}/core/src' \"$d\" && echo '#include \"medialoop/medial/MedialAxis.h\"' >> \"$d/src/base/TriMesh.cpp\" && ! bash '${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh' \"$d\"; s=$?; rm -rf \"$d\"; exit $s")
