# Medial axis, lfs and eps-sampling tests (issues 3 and 4).
medialoop_add_test(test_closest_point LIBS CGAL::CGAL)
medialoop_add_test(test_medial_spheres LIBS CGAL::CGAL)
medialoop_add_test(test_lfs_convergence LIBS CGAL::CGAL)
medialoop_add_test(test_axis_cli)
target_compile_definitions(test_axis_cli PRIVATE MEDIALOOP_CLI="$<TARGET_FILE:medialoop>")
add_dependencies(test_axis_cli medialoop)
