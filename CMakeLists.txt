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

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Flags shared by every Scout target. No FMA contraction and no fast-math: a seed must give the
# same bits in Debug and Release (the golden-hash test checks it).
add_library(scout_flags INTERFACE)
target_compile_options(scout_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -ffp-contract=off)
if(SCOUT_WERROR)
  target_compile_options(scout_flags INTERFACE -Werror)
endif()
if(SCOUT_SANITIZE)
  target_compile_options(scout_flags INTERFACE -fsanitize=address,undefined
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

# scout_add_tests(TARGET LIB files...) builds one test binary from *_test.cpp files beside the code.
function(scout_add_tests name)
  if(NOT SCOUT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main scout_flags)
  target_compile_definitions(${name} PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SCOUT_BINARY="$<TARGET_FILE:scout>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/eval)
add_subdirectory(src/cli)
if(SCOUT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SCOUT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
