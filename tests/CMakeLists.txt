find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area. Data paths are compiled in: CGAL's sample meshes as unpacked by
# scripts/setup.sh into the build tree, the committed control meshes and bad-input files,
# and the CLI binary for the end-to-end error-reporting tests.
function(medialoop_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE medialoop_core GTest::gtest_main ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${MEDIALOOP_WARNINGS})
  # "support/X.h": the shared test support module (tests/support).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MEDIALOOP_CGAL_DATA_DIR="${CMAKE_BINARY_DIR}/cgal-data/meshes"
    MEDIALOOP_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
    MEDIALOOP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

medialoop_add_test(test_loop_surface)
medialoop_add_test(test_exact_evaluator)
medialoop_add_test(test_extraordinary)
medialoop_add_test(test_gregory_footprint)
medialoop_add_test(test_tessellation LIBS CGAL::CGAL)
medialoop_add_test(test_tessellation_locator LIBS CGAL::CGAL)
medialoop_add_test(test_validation LIBS CGAL::CGAL nlohmann_json::nlohmann_json)
target_compile_definitions(test_validation PRIVATE MEDIALOOP_CLI="$<TARGET_FILE:medialoop>")
add_dependencies(test_validation medialoop)
medialoop_add_test(test_generators LIBS CGAL::CGAL)
medialoop_add_test(test_output_folder)
medialoop_add_test(test_plane_section)
medialoop_add_test(test_surface_curvature)
medialoop_add_test(test_vertex_normals)
medialoop_add_test(test_sphere_growth_trace LIBS CGAL::CGAL)
medialoop_add_test(test_eps_recursion_trace LIBS CGAL::CGAL)
add_subdirectory(axis)
add_subdirectory(explorer)
add_subdirectory(layers)
# The Python module's pytest suite (python/, issue 24).
add_subdirectory(python)
