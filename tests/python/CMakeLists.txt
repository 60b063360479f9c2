# The Python module's tests (pytest; docs/python.md), one CTest per file so that ctest -j runs
# them side by side, all with the label `python`. They import the build tree's package
# (build/python/magrains) and compare it with the build's magrains executable.
if(NOT TARGET magrains_python)
  return()  # the sanitizer build (cmake/python.cmake)
endif()
file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${PYTHON_TESTS})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${MAGRAINS_PYTHON} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MAGRAINS_BINARY=$<TARGET_FILE:magrains>;MAGRAINS_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
