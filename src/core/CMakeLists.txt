# The core: pure computation. It must not include XML, SQLite, GL, ImGui or file I/O; its only
# dependency is the header-only PCG generator.
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)

file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER core_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB_RECURSE core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_core STATIC ${core_sources})
target_include_directories(scout_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(scout_core SYSTEM PRIVATE ${PCG_INCLUDE_DIR})
target_link_libraries(scout_core PRIVATE scout_flags)

scout_add_tests(scout_core_tests SOURCES ${core_tests} LIBS scout_core)
if(TARGET scout_core_tests)
  target_include_directories(scout_core_tests SYSTEM PRIVATE ${PCG_INCLUDE_DIR})
endif()
