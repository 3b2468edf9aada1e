# The results layer: the run record's SQLite database (schema, versions and migrations, the one
# reader of `runs`, merging) and its JSON line. Used by eval and report. Depends on io and core,
# and on SQLite.
find_package(SQLite3 REQUIRED)

scout_library(scout_results results DEPS scout_io PRIVATE_LINKS SQLite::SQLite3)
scout_add_tests(scout_results_tests SOURCES ${scout_results_tests} LIBS scout_results
                SQLite::SQLite3)
