add_executable(medialoop
  main.cpp
  CliCommon.cpp
  CommandValidate.cpp
  CommandGenerate.cpp
  CommandMeshOps.cpp
  CommandTessellate.cpp
  CommandBench.cpp
  PipelineOptions.cpp
  SizeGuard.cpp
  CommandAxis.cpp
  CommandMedialMesh.cpp
  MedialMeshReport.cpp
  CommandStudyMat.cpp
  ExternalProgram.cpp
  CommandSample.cpp
  CommandStudy.cpp
  CommandRates.cpp
  CommandRemesh.cpp
  CommandEvaluate.cpp
  CommandStudyCompare.cpp
  CommandStudyConvergence.cpp
  CommandStudyTolerance.cpp
  CommandStudyTorus.cpp
  StudyLists.cpp
  PlotScript.cpp
  ReferenceOption.cpp
)
target_link_libraries(medialoop PRIVATE medialoop_core medialoop_app_common CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(medialoop PRIVATE ${MEDIALOOP_WARNINGS})
target_compile_definitions(medialoop PRIVATE MEDIALOOP_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_study.py"
  MEDIALOOP_DISTANCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_distances.py"
  MEDIALOOP_COMPARE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_compare.py"
  MEDIALOOP_CONVERGENCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_convergence.py"
  MEDIALOOP_TOLERANCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_tolerance.py"
  MEDIALOOP_TORUS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_torus.py"
  MEDIALOOP_MAT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_mat.py")
set_target_properties(medialoop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
