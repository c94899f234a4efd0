# Pieces both programs share (option validators over core's parameter ranges).
add_library(medialoop_app_common STATIC common/ParameterValidators.cpp common/UntrustedJson.cpp)
target_include_directories(medialoop_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(medialoop_app_common PUBLIC medialoop_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(medialoop_app_common PRIVATE ${MEDIALOOP_WARNINGS})

add_subdirectory(cli)
include(GNUInstallDirs)
install(TARGETS medialoop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(MEDIALOOP_BUILD_EXPLORER)
  add_subdirectory(explorer)
endif()
