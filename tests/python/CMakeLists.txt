# The Python module's tests (pytest, docs/python.md), one ctest per file, against the module in
# build/python and the scout binary. They run in the Release build only: in the sanitizer build
# (SCOUT_SANITIZE) a C++ exception thrown inside the sanitized module (every bad-input test)
# aborts the unsanitized interpreter, even with libasan preloaded, so there the module is built
# but its tests are not registered (not yet understood; see docs/python.md).
if(SCOUT_SANITIZE)
  return()
endif()
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "SCOUT_BINARY=$<TARGET_FILE:scout>"
               "SCOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS python_tests)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Python.${name}
           COMMAND ${SCOUT_PYTHON} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
endforeach()
