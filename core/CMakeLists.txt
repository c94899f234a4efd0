# core/ in layers, each a static library that links only the layers below it
# (core/README.md):  base -> mesh -> surface -> medial -> sampling -> {pipeline, io}.
# tests/layers checks that no file includes a layer above its own.
include(GNUInstallDirs)
function(medialoop_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(medialoop_${name} STATIC ${ARG_SOURCES})
  # Public headers as "medialoop/<layer>/X.h"; internal headers as "<layer>/X.h".
  target_include_directories(medialoop_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # Installed and exported as medialoop::<layer>; position-independent so that shared objects
  # (the Python module, a consumer's plugin) can link the static libraries.
  set_target_properties(medialoop_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  add_library(medialoop::${name} ALIAS medialoop_${name})
  target_link_libraries(medialoop_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(medialoop_${name} PRIVATE ${MEDIALOOP_WARNINGS})
endfunction()

medialoop_layer(base
  SOURCES src/base/TriMesh.cpp src/base/VertexNormals.cpp src/base/Progress.cpp src/base/Colormap.cpp src/base/AtomicFile.cpp src/base/OutputFolder.cpp
          src/base/Parameters.cpp src/base/PlaneSection.cpp
  PUBLIC Eigen3::Eigen TBB::tbb Threads::Threads Boost::boost)
# CGAL checks the FPU rounding mode at start-up, which valgrind does not emulate.
target_compile_definitions(medialoop_base PUBLIC CGAL_DISABLE_ROUNDING_MATH_CHECK)

medialoop_layer(mesh
  SOURCES src/mesh/MeshIO.cpp src/mesh/MeshHeaderCheck.cpp src/mesh/MeshValidation.cpp src/mesh/ShapeGenerators.cpp
          src/mesh/LoopTopology.cpp src/mesh/LoopRefinement.cpp src/mesh/Decimation.cpp
          src/mesh/ExtraordinaryVertices.cpp src/mesh/LoopLimitPoints.cpp
  PUBLIC medialoop_base PRIVATE OpenSubdiv::osdCPU CGAL::CGAL)
# Eigen's fixed-size quadrics trip GCC 12's -Wmaybe-uninitialized inside CGAL's
# Garland-Heckbert policies (a false positive in library templates instantiated here).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang has no such warning (and warns of the option)
  set_source_files_properties(src/mesh/Decimation.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

medialoop_layer(surface
  SOURCES src/surface/LimitSurface.cpp src/surface/BfrEvaluator.cpp src/surface/ExactLoopEvaluator.cpp src/surface/Tessellation.cpp
          src/surface/PatchSampleGrid.cpp src/surface/PatchClosestPoint.cpp src/surface/PatchBvh.cpp
          src/surface/TessellationLocator.cpp src/surface/GregoryFootprint.cpp src/surface/SelfIntersection.cpp
          src/surface/SingularGrading.cpp src/surface/RateTessellation.cpp src/surface/SurfaceCurvature.cpp
  PUBLIC medialoop_mesh PRIVATE OpenSubdiv::osdCPU CGAL::CGAL)

medialoop_layer(medial
  SOURCES src/medial/MedialSpheres.cpp src/medial/MedialAxis.cpp src/medial/LfsOracle.cpp
          src/medial/MedialAxisCache.cpp src/medial/CacheFile.cpp src/medial/LfsRefinementCache.cpp src/medial/EvStudy.cpp src/medial/SphereStatistics.cpp
          src/medial/PointBaselines.cpp src/medial/PowerShape.cpp src/medial/SoupDistance.cpp
          src/medial/SliceDiscs.cpp src/medial/RadiusSensitivity.cpp src/medial/ConvergenceStudy.cpp
          src/medial/TorusStudy.cpp src/medial/ShrinkingCircle2d.cpp src/medial/SphereEmptiness.cpp
          src/medial/BallSelection.cpp src/medial/ReferenceMedialAxis.cpp src/medial/NearFootBound.cpp src/medial/LfsRefinement.cpp
          src/medial/MedialMesh.cpp src/medial/MedialMeshCheck.cpp src/medial/MedialEnvelope.cpp src/medial/MedialMeshSimplification.cpp src/medial/MedialMeshPruning.cpp
  PUBLIC medialoop_surface PRIVATE CGAL::CGAL)

medialoop_layer(sampling
  SOURCES src/sampling/EnclosingSphere.cpp src/sampling/CoveringRadius.cpp src/sampling/EpsSampling.cpp src/sampling/EpsTriangulation.cpp
          src/sampling/EpsAnalysis.cpp src/sampling/TriangleBudget.cpp
          src/sampling/EpsSizeEstimate.cpp src/sampling/TessellationRates.cpp src/sampling/LfsRemesh.cpp
          src/sampling/ReconstructionError.cpp src/sampling/EpsCertificate.cpp src/sampling/ReferenceCheck.cpp
  PUBLIC medialoop_medial PRIVATE CGAL::CGAL)

medialoop_layer(pipeline
  SOURCES src/pipeline/Pipeline.cpp src/pipeline/PipelineWorker.cpp
  PUBLIC medialoop_sampling)

medialoop_layer(io
  SOURCES src/io/ResultIO.cpp src/io/MedialMeshIO.cpp
  PUBLIC medialoop_sampling)

# What the apps and tests link: every layer.
add_library(medialoop_core INTERFACE)
target_link_libraries(medialoop_core INTERFACE medialoop_pipeline medialoop_io)
set_target_properties(medialoop_core PROPERTIES EXPORT_NAME core)
add_library(medialoop::core ALIAS medialoop_core)

# The installed C++ package (issue 24): headers, static libraries and
# lib/cmake/medialoop/medialoopConfig.cmake, so that a consumer's find_package(medialoop) +
# target_link_libraries(app PRIVATE medialoop::core) builds against the prefix alone.
include(CMakePackageConfigHelpers)
set(MEDIALOOP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/medialoop)
install(TARGETS medialoop_base medialoop_mesh medialoop_surface medialoop_medial medialoop_sampling
                medialoop_pipeline medialoop_io medialoop_core
        EXPORT medialoopTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/medialoop DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development)
install(EXPORT medialoopTargets NAMESPACE medialoop:: DESTINATION ${MEDIALOOP_CMAKE_DIR} COMPONENT Development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/medialoopConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/medialoopConfig.cmake INSTALL_DESTINATION ${MEDIALOOP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/medialoopConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/medialoopConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/medialoopConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindMedialoopOpenSubdiv.cmake
        DESTINATION ${MEDIALOOP_CMAKE_DIR} COMPONENT Development)
