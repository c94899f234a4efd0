# OpenSubdiv's CPU library as the imported target OpenSubdiv::osdCPU.
# Debian's OpenSubdivConfig.cmake names a static library the package does not ship, so the
# shared library is located directly. Used by the build (CMakeLists.txt) and by the installed
# package (medialoopConfig.cmake), whose static libraries link it.
#   find_package(MedialoopOpenSubdiv [REQUIRED])  ->  MedialoopOpenSubdiv_FOUND, OpenSubdiv::osdCPU
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/bfr/surface.h)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MedialoopOpenSubdiv
  REQUIRED_VARS OPENSUBDIV_CPU_LIBRARY OPENSUBDIV_INCLUDE_DIR)
if(MedialoopOpenSubdiv_FOUND AND NOT TARGET OpenSubdiv::osdCPU)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION ${OPENSUBDIV_CPU_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OPENSUBDIV_INCLUDE_DIR})
endif()
