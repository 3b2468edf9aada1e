# The Python module's tests (pytest, docs/python.md), one ctest per file, against the module in
# build/python and the scout binary. Under ASan (SCOUT_SANITIZE) the module needs the sanitizer
# runtime loaded before the interpreter starts: LD_PRELOAD of the compiler's libasan, and no leak
# check (the interpreter keeps its own allocations at exit).
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "SCOUT_BINARY=$<TARGET_FILE:scout>"
               "SCOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
if(SCOUT_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND python_env "LD_PRELOAD=${libasan}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS python_tests)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Python.${name}
           COMMAND ${SCOUT_PYTHON} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
endforeach()
