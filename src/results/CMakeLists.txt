# The results layer: the run record's SQLite database (schema, versions and migrations, the one
# reader of `runs`, merging) and its JSON line. Used by eval and report. Depends on io and core,
# and on SQLite.
find_package(SQLite3 REQUIRED)

file(GLOB results_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER results_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB results_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_results STATIC ${results_sources})
target_link_libraries(scout_results PUBLIC scout_io PRIVATE SQLite::SQLite3 scout_flags)

scout_add_tests(scout_results_tests SOURCES ${results_tests} LIBS scout_results SQLite::SQLite3)
