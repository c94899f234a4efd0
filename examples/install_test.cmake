# ctest's install_consumer test (examples/CMakeLists.txt): installs the build tree BUILD_DIR's
# C++ package and Python module into a fresh PREFIX, builds examples/cpp against it with
# find_package(medialoop) and no access to the source tree, runs it on MESH, and imports the
# Python module from PREFIX (when PYTHON is set).
foreach(v BUILD_DIR PREFIX WORK SOURCE GENERATOR MESH)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_test.cmake: -D${v}=... missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX} ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

foreach(component Development Python)
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component ${component})
endforeach()
foreach(f include/medialoop/pipeline/Pipeline.h lib/cmake/medialoop/medialoopConfig.cmake
          lib/cmake/medialoop/medialoopConfigVersion.cmake lib/libmedialoop_base.a)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()

# Only the prefix: CMAKE_PREFIX_PATH, and the source copied away from the checkout.
file(COPY ${SOURCE}/ DESTINATION ${WORK}/src)
run(${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${PREFIX})
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/medial_axis_example ${MESH})
message(STATUS "consumer output:\n${out}")
string(REGEX MATCHALL "lfs\\([^)]*\\) = [0-9.e+-]+" lines "${out}")
list(LENGTH lines n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "expected 5 lfs lines from the consumer, got ${n}:\n${out}")
endif()

if(PYTHON)
  set(ENV{PYTHONPATH} ${PREFIX}/${PYTHON_DIR})
  file(WRITE ${WORK}/import_check.py "import sys\nimport medialoop\nprint(medialoop.__file__)\nprint(medialoop.load_mesh(sys.argv[1]))\n")
  run(${PYTHON} ${WORK}/import_check.py ${MESH})
  string(FIND "${out}" "${PREFIX}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "medialoop was not imported from the prefix: ${out}")
  endif()
  message(STATUS "python from the prefix:\n${out}")
endif()
