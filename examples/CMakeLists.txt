# Tests of what a user outside the build sees (issue 24): the installed C++ package with its
# example consumer (examples/cpp), the Python module from the prefix, and the Python example.
set(MEDIALOOP_INSTALL_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/install-test)
set(python_args "")
if(MEDIALOOP_PYTHON)
  set(python_args -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${MEDIALOOP_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${MEDIALOOP_INSTALL_TEST_DIR}/prefix
                 -DWORK=${MEDIALOOP_INSTALL_TEST_DIR}/consumer -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/cpp
                 -DGENERATOR=${CMAKE_GENERATOR} -DMESH=${PROJECT_SOURCE_DIR}/assets/hand480.off ${python_args}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install)

if(MEDIALOOP_PYTHON)
  # The notebook-style example draws its PNG into the build tree.
  add_test(NAME python_example
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/medial_axis.py
                   ${PROJECT_SOURCE_DIR}/assets/hand480.off ${CMAKE_CURRENT_BINARY_DIR}/medial_axis.png)
  set_tests_properties(python_example PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1" LABELS python)
endif()
