# medialoop-explorer: GLFW window (OpenGL 3.3 core + Dear ImGui) and --headless OSMesa
# rendering through the same renderer and shaders.
#
# GL loading: glad (python3-glad, glad 2) is generated into the build tree at build time,
# nothing generated is committed. The binary links GLFW and libOSMesa only, never libGL:
# glad resolves every GL entry point through the current context's proc-address function
# (glfwGetProcAddress or OSMesaGetProcAddress). Dear ImGui's OpenGL3 backend in Debian's
# libimgui.a carries its own gl3w-style loader (imgl3w, dlopen("libGL.so.1")); under OSMesa
# those pointers are GLVND dispatch stubs with no current context, so the backend is compiled
# here from the Debian-shipped source against glad (IMGUI_IMPL_OPENGL_LOADER_CUSTOM, see
# ImGuiOpenGL3Backend.cpp) and the archive's copy is never linked.

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glm QUIET)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# --- glad, generated at build time --------------------------------------------------------
set(GLAD_OUT ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/include/glad/gl.h ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/KHR/khrplatform.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions "" --out-path ${GLAD_OUT}
          --reproducible --quiet c
  COMMENT "Generating the glad OpenGL 3.3 core loader"
  VERBATIM)
add_library(medialoop_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(medialoop_glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(medialoop_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- the explorer -------------------------------------------------------------------------
# Everything except main() lives in a library so the screenshot tests could reuse pieces.
add_library(medialoop_explorer_lib STATIC
  Camera.cpp
  DataDirs.cpp
  Colormap.cpp
  ColourBar.cpp
  LegendOverlay.cpp
  EvTable.cpp
  InputQueue.cpp
  ShaderProgram.cpp
  GpuMesh.cpp
  ComparisonSpec.cpp
  ReplayControls.cpp
  LfsDifference.cpp
  CurvatureMap.cpp
  # The layers: Layer.h is the interface, Registry.cpp the table, one file per layer.
  layers/Registry.cpp
  layers/Scene.cpp
  layers/ControlLayer.cpp
  layers/ExtraordinaryLayer.cpp
  layers/SurfaceLayer.cpp
  layers/TessWireLayer.cpp
  layers/GregoryLayer.cpp
  layers/MedialAxisLayer.cpp
  layers/BallsLayer.cpp
  layers/MedialMeshLayer.cpp
  layers/EpsLayer.cpp
  layers/OverlayLayer.cpp
  layers/SliceLayer.cpp
  layers/SpheresLayer.cpp
  layers/GrowthLayer.cpp
  layers/EpsReplayLayer.cpp
  Renderer.cpp
  Panel.cpp
  PanelText.cpp
  ImGuiGlue.cpp
  Screenshot.cpp
  Model.cpp
  RunParameters.cpp
  OutputNames.cpp
  FrameTimes.cpp
  WorkerPriority.cpp
  PickAnchor.cpp
  SliceView.cpp
  HeadlessContext.cpp
  WindowContext.cpp
  Explorer.cpp
  OffscreenTarget.cpp
  BatchJobs.cpp
  HeadlessRender.cpp
)
target_include_directories(medialoop_explorer_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Dear ImGui's OpenGL3 backend from the Debian package's source, compiled against glad
# (see ImGuiOpenGL3Backend.cpp for why the archive's prebuilt copy cannot be used).
find_file(IMGUI_OPENGL3_SOURCE imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/share/imgui/backends NO_DEFAULT_PATH REQUIRED)
find_path(IMGUI_BACKENDS_DIR imgui_impl_opengl3.h PATH_SUFFIXES imgui/backends REQUIRED)
target_sources(medialoop_explorer_lib PRIVATE ImGuiOpenGL3Backend.cpp)
set_source_files_properties(ImGuiOpenGL3Backend.cpp PROPERTIES
  COMPILE_DEFINITIONS "MEDIALOOP_IMGUI_OPENGL3_SOURCE=\"${IMGUI_OPENGL3_SOURCE}\""
  COMPILE_OPTIONS "-w")
target_include_directories(medialoop_explorer_lib SYSTEM PUBLIC ${IMGUI_BACKENDS_DIR})
target_include_directories(medialoop_explorer_lib SYSTEM PUBLIC ${GLM_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(medialoop_explorer_lib PUBLIC
  medialoop_core medialoop_app_common medialoop_glad PkgConfig::IMGUI PkgConfig::GLFW3 PkgConfig::OSMESA
  ${STB_LIBRARY} nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_options(medialoop_explorer_lib PRIVATE ${MEDIALOOP_WARNINGS})
# Shaders are read at run time: from <exe dir>/../share/medialoop/shaders when installed, else
# from the source tree (edit, press Reload in the panel); --shader-dir overrides it (DataDirs.h).
target_compile_definitions(medialoop_explorer_lib PUBLIC
  MEDIALOOP_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  MEDIALOOP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  GLM_FORCE_RADIANS)

add_executable(medialoop-explorer main.cpp)
target_link_libraries(medialoop-explorer PRIVATE medialoop_explorer_lib)
target_compile_options(medialoop-explorer PRIVATE ${MEDIALOOP_WARNINGS})
set_target_properties(medialoop-explorer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# cmake --install <build> [--prefix P]: P/bin/medialoop-explorer, P/share/medialoop/shaders
# and .../assets, where DataDirs.h looks first. (The medialoop CLI installs from app/.)
include(GNUInstallDirs)
install(TARGETS medialoop-explorer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/medialoop/shaders)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/medialoop/assets
  FILES_MATCHING PATTERN "*.off" PATTERN "*.obj" PATTERN "*.ply" PATTERN "*.stl" PATTERN "*.md")
