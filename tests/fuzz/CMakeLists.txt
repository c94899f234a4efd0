# libFuzzer targets (MEDIALOOP_FUZZ=ON, clang; configured from the top-level CMakeLists.txt,
# which then builds only core/ and this folder). Run them with scripts/fuzz.sh; seed corpora
# are in tests/data/fuzz/<target>/.
#   fuzz_off fuzz_obj fuzz_ply fuzz_stl   loadControlMesh on a file of that format
#   fuzz_cache                            loadCachedSpheres on a cache entry
#   fuzz_refine                           loadCachedRefinement on a refinement cache entry
#   fuzz_camera                           explorer::Camera::load (JSON)
#   fuzz_batch                            explorer::parseBatchJobs (the --batch job list, JSON)
#   fuzz_candidate                        evaluate's candidate mesh: read, scale check, distances
#   fuzz_ma                               readMedialMeshMa (a medial mesh in Q-MAT's .ma layout)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

function(medialoop_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${MEDIALOOP_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

foreach(format off obj ply stl)
  medialoop_fuzz_target(fuzz_${format} LIBS medialoop_mesh)
endforeach()
medialoop_fuzz_target(fuzz_cache LIBS medialoop_medial)
medialoop_fuzz_target(fuzz_ma LIBS medialoop_io)
medialoop_fuzz_target(fuzz_refine LIBS medialoop_medial)
# Camera.cpp from the explorer, compiled here as it is (it needs no GL).
medialoop_fuzz_target(fuzz_camera
  SOURCES ${PROJECT_SOURCE_DIR}/app/explorer/Camera.cpp ${PROJECT_SOURCE_DIR}/app/common/UntrustedJson.cpp
  LIBS medialoop_mesh nlohmann_json::nlohmann_json)
target_include_directories(fuzz_camera PRIVATE ${PROJECT_SOURCE_DIR}/app/explorer ${PROJECT_SOURCE_DIR}/app/common)
target_include_directories(fuzz_camera SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
target_compile_definitions(fuzz_camera PRIVATE GLM_FORCE_RADIANS)

# BatchJobs reads "ev_table" with EvTable's spec parser, which names sphere statuses (medial).
medialoop_fuzz_target(fuzz_batch
  SOURCES ${PROJECT_SOURCE_DIR}/app/explorer/BatchJobs.cpp ${PROJECT_SOURCE_DIR}/app/explorer/EvTable.cpp
          ${PROJECT_SOURCE_DIR}/app/common/UntrustedJson.cpp
  LIBS medialoop_medial nlohmann_json::nlohmann_json)
target_include_directories(fuzz_batch PRIVATE ${PROJECT_SOURCE_DIR}/app/explorer ${PROJECT_SOURCE_DIR}/app/common)
medialoop_fuzz_target(fuzz_candidate LIBS medialoop_sampling)
