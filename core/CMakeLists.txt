add_library(medialoop_core STATIC
  src/TriMesh.cpp
  src/Progress.cpp
  src/MeshIO.cpp
  src/MeshValidation.cpp
  src/ShapeGenerators.cpp
  src/LoopRefinement.cpp
  src/Decimation.cpp
  src/LoopTopology.cpp
  src/LimitSurface.cpp
  src/Tessellation.cpp
  src/PatchSampleGrid.cpp
  src/PatchClosestPoint.cpp
  src/PatchBvh.cpp
  src/MedialSpheres.cpp
  src/MedialAxis.cpp
  src/MedialAxisCache.cpp
  src/EnclosingSphere.cpp
  src/EpsSampling.cpp
  src/EpsTriangulation.cpp
  src/Pipeline.cpp
  src/ResultIO.cpp
  src/EpsAnalysis.cpp
)
target_include_directories(medialoop_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(medialoop_core
  PUBLIC Eigen3::Eigen TBB::tbb Threads::Threads Boost::boost
  PRIVATE OpenSubdiv::osdCPU CGAL::CGAL)
target_compile_options(medialoop_core PRIVATE ${MEDIALOOP_WARNINGS})
# CGAL checks the FPU rounding mode at start-up, which valgrind does not emulate.
target_compile_definitions(medialoop_core PUBLIC CGAL_DISABLE_ROUNDING_MATH_CHECK)
# Eigen's fixed-size quadrics trip GCC 12's -Wmaybe-uninitialized inside CGAL's
# Garland-Heckbert policies (a false positive in library templates instantiated here).
set_source_files_properties(src/Decimation.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
