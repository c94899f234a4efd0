# The Python module `medialoop` (pybind11): bindings over core's public API only, built into
# ${CMAKE_BINARY_DIR}/python (PYTHONPATH=build/python python3 -c "import medialoop") and
# installed under the prefix's site-packages (MEDIALOOP_PYTHON_INSTALL_DIR).

# The interpreter: the first python3 on PATH that has NumPy (a pyenv or venv python3 ahead of
# Debian's may lack it), else the first python3 at all. -DPython_EXECUTABLE=... overrides.
if(NOT DEFINED Python_EXECUTABLE)
  find_program(MEDIALOOP_PYTHON3_ON_PATH NAMES python3)
  foreach(candidate ${MEDIALOOP_PYTHON3_ON_PATH} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python_EXECUTABLE ${candidate} CACHE FILEPATH "Python interpreter of the medialoop module")
        break()
      endif()
    endif()
  endforeach()
endif()
set(PYBIND11_FINDPYTHON ON)
if(MEDIALOOP_SANITIZE STREQUAL "")
  find_package(pybind11 CONFIG QUIET)
endif()
# Off in sanitizer builds: an instrumented module does not load into an uninstrumented python3.
option(MEDIALOOP_PYTHON "Build the Python module medialoop (pybind11)" ${pybind11_FOUND})
if(NOT MEDIALOOP_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "MEDIALOOP_PYTHON=ON needs pybind11 (Debian: pybind11-dev python3-pybind11, scripts/setup.sh)")
endif()

# NO_EXTRAS: no LTO or stripping, so the module is built like the CLI from the same objects.
pybind11_add_module(medialoop_python MODULE NO_EXTRAS
  src/module.cpp src/mesh_bindings.cpp src/surface_bindings.cpp src/axis_bindings.cpp src/medial_mesh_bindings.cpp src/sampling_bindings.cpp
  src/run.cpp)
set_target_properties(medialoop_python PROPERTIES
  OUTPUT_NAME medialoop
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(medialoop_python PRIVATE medialoop_core)
target_compile_options(medialoop_python PRIVATE ${MEDIALOOP_WARNINGS})
target_compile_definitions(medialoop_python PRIVATE MEDIALOOP_VERSION="${PROJECT_VERSION}")

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE MEDIALOOP_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
include(GNUInstallDirs)
set(MEDIALOOP_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${MEDIALOOP_PYTHON_VERSION}/site-packages
    CACHE STRING "Where the Python module goes, relative to the prefix")
install(TARGETS medialoop_python LIBRARY DESTINATION ${MEDIALOOP_PYTHON_INSTALL_DIR} COMPONENT Python)
