# The Python module `scout` (docs/python.md): pybind11 bindings over core, io, results and eval,
# built into build/python/scout*.so. Python 3 of Debian 12 (with python3-numpy): a different
# python3 first on PATH (pyenv, a venv) may lack NumPy, so /usr/bin/python3 is preferred unless
# Python_EXECUTABLE is given.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
# The interpreter the tests run the module in (tests/python).
set(SCOUT_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "Python of the scout module")

# ExplorationEnv is Python, compiled into the module as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/env.py SCOUT_ENV_SOURCE)
set(env_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(env_source.h.in ${env_dir}/python/env_source.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS env.py)

# NO_EXTRAS: no link-time optimisation (the hot code is in the static libraries) and no strip.
pybind11_add_module(scout_python MODULE NO_EXTRAS module.cpp convert.cpp simulation.cpp strategies.cpp
                    results.cpp)
set_target_properties(scout_python PROPERTIES OUTPUT_NAME scout
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(scout_python PRIVATE ${PROJECT_SOURCE_DIR}/src ${env_dir})
target_link_libraries(scout_python PRIVATE scout_eval scout_flags)
target_compile_definitions(scout_python PRIVATE SCOUT_VERSION="${PROJECT_VERSION}")
scout_include_rule(scout_python python scout_eval)
