# The Python module's pytest suite (issue 24), one ctest test per file so that ctest -j runs
# them side by side. Each compares with the CLI of this build tree (MEDIALOOP_CLI).
if(NOT MEDIALOOP_PYTHON)
  return()
endif()
foreach(area mesh surface axis medial_mesh sampling budget)
  add_test(NAME python_${area}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_${area}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${area}.py)
  set_tests_properties(python_${area} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MEDIALOOP_CLI=$<TARGET_FILE:medialoop>;MEDIALOOP_ASSETS=${PROJECT_SOURCE_DIR}/assets;PYTHONDONTWRITEBYTECODE=1"
    LABELS python)
endforeach()
