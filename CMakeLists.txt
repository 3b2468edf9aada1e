cmake_minimum_required(VERSION 3.20)
project(scout VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCOUT_WERROR "Treat warnings as errors" OFF)
option(SCOUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCOUT_TSAN "Build with ThreadSanitizer (for the batch runner's threads)" OFF)
option(SCOUT_BUILD_TESTS "Build the tests" ON)
option(SCOUT_BUILD_BENCH "Build the benchmarks" ON)
option(SCOUT_BUILD_VIEWER "Build the viewer (GLFW, OpenGL 3.3, Dear ImGui)" ON)
option(SCOUT_BUILD_PYTHON "Build the Python module (pybind11, NumPy)" ON)
option(SCOUT_FUZZ "Build the libFuzzer targets under ASan + UBSan (clang only; fuzz/)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# With the Python module the static libraries are linked into a shared object as well as the
# binary, so they are position-independent; -fno-semantic-interposition (in scout_flags) keeps
# the compiler inlining and calling their functions directly, as it does for the binary alone.
if(SCOUT_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Flags shared by every Scout target. No FMA contraction and no fast-math: a seed must give the
# same bits in Debug and Release (the golden-hash test checks it).
add_library(scout_flags INTERFACE)
target_compile_options(scout_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -ffp-contract=off -fno-semantic-interposition)
if(SCOUT_WERROR)
  target_compile_options(scout_flags INTERFACE -Werror)
endif()
if(SCOUT_SANITIZE)
  target_compile_options(scout_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(scout_flags INTERFACE -fsanitize=address,undefined)
endif()

if(SCOUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SCOUT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  if(SCOUT_SANITIZE OR SCOUT_TSAN)
    message(FATAL_ERROR "SCOUT_FUZZ brings its own sanitizers; leave SCOUT_SANITIZE and SCOUT_TSAN off")
  endif()
  # Every library is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  target_compile_options(scout_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(scout_flags INTERFACE -fsanitize=address,undefined)
endif()

if(SCOUT_TSAN)
  if(SCOUT_SANITIZE)
    message(FATAL_ERROR "SCOUT_TSAN and SCOUT_SANITIZE cannot be combined")
  endif()
  target_compile_options(scout_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(scout_flags INTERFACE -fsanitize=thread)
endif()

if(SCOUT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# scout_add_tests(TARGET SOURCES files... LIBS libs... [ENVIRONMENT VAR=value]) builds one test
# binary from *_test.cpp files beside the code; ENVIRONMENT is set for each of its tests.
function(scout_add_tests name)
  if(NOT SCOUT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "ENVIRONMENT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main scout_flags)
  target_compile_definitions(${name} PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SCOUT_BINARY="$<TARGET_FILE:scout>")
  if(ARG_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                         ENVIRONMENT "${ARG_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  endif()
endfunction()

# The top-level folders of src/ whose headers are Scout's own, for the dependency rule below.
set(SCOUT_INCLUDE_ROOTS core io eval report viewer cli stats results python)

# scout_include_rule(TARGET FOLDER DEPS...): TARGET's sources (in src/FOLDER, tests excluded)
# may include Scout headers only from FOLDER and from the folders its DEPS (Scout targets) may
# use; a wrong include fails the build. Records what dependants of TARGET may then use.
function(scout_include_rule target folder)
  set(allowed ${folder})
  foreach(dep IN LISTS ARGN)
    get_target_property(more ${dep} SCOUT_ALLOWED)
    list(APPEND allowed ${more})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_target_properties(${target} PROPERTIES SCOUT_ALLOWED "${allowed}")
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*.cpp
       ${PROJECT_SOURCE_DIR}/src/${folder}/*.h)
  list(FILTER files EXCLUDE REGEX "_test\\.cpp$")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.includes-ok)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DLIBRARY=${target} "-DALLOWED=${allowed}"
            "-DROOTS=${SCOUT_INCLUDE_ROOTS}" "-DFILES=${files}" -DSTAMP=${stamp}
            -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake
    COMMENT "Checking the includes of ${target}" VERBATIM)
  add_custom_target(${target}_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_includes)
endfunction()

# scout_library(NAME FOLDER [DEPS scout targets…] [LINKS libs…] [PRIVATE_LINKS libs…]): a static
# library of src/FOLDER/*.cpp (tests excluded) that may depend on DEPS only (scout_include_rule).
# Sets NAME_tests in the caller to the folder's *_test.cpp files.
function(scout_library name folder)
  cmake_parse_arguments(ARG "" "" "DEPS;LINKS;PRIVATE_LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*_test.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} ${ARG_LINKS}
                          PRIVATE ${ARG_PRIVATE_LINKS} scout_flags)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS} ${ARG_LINKS})
  endif()
  scout_include_rule(${name} ${folder} ${ARG_DEPS})
  set(${name}_tests ${tests} PARENT_SCOPE)
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/stats)
add_subdirectory(src/io)
add_subdirectory(src/results)
add_subdirectory(src/eval)
add_subdirectory(src/report)
if(SCOUT_BUILD_VIEWER)
  add_subdirectory(src/viewer)
endif()
add_subdirectory(src/cli)
if(SCOUT_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
if(SCOUT_BUILD_TESTS)
  add_subdirectory(tests)
  if(SCOUT_BUILD_VIEWER)
    add_subdirectory(tests/viewer)
  endif()
endif()
if(SCOUT_FUZZ OR SCOUT_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(SCOUT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
