add_subdirectory(cli)
if(MEDIALOOP_BUILD_EXPLORER)
  add_subdirectory(explorer)
endif()
