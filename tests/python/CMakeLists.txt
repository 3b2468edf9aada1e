# The Python module's tests (pytest, docs/python.md), one ctest per file, against the module in
# build/python and the scout binary. In the sanitizer build (SCOUT_SANITIZE) the interpreter,
# which is not instrumented, loads the sanitized module: the ASan runtime must then come first,
# and libstdc++ with it, or ASan's hook on C++ throws finds no real __cxa_throw (Python itself
# does not link libstdc++) and the first exception aborts. CPython keeps interpreter state alive
# at exit, so LeakSanitizer stays off here; the C++ tests check leaks.
set(python_sanitizer_env)
if(SCOUT_SANITIZE)
  foreach(lib libasan.so libstdc++.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${lib}
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      message(FATAL_ERROR "the Python tests under sanitizers need ${lib}: ${CMAKE_CXX_COMPILER} "
                          "does not know where it is")
    endif()
    list(APPEND preload ${path})
  endforeach()
  list(JOIN preload " " preload)
  set(python_sanitizer_env "LD_PRELOAD=${preload}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "SCOUT_BINARY=$<TARGET_FILE:scout>"
               "SCOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1"
               ${python_sanitizer_env})
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS python_tests)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Python.${name}
           COMMAND ${SCOUT_PYTHON} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
endforeach()
