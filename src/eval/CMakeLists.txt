# The evaluation layer: batch runs into the SQLite results database, merging. Depends on io and
# core, and on SQLite.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

scout_library(scout_eval eval DEPS scout_io LINKS SQLite::SQLite3 Threads::Threads)
target_compile_definitions(scout_eval PRIVATE SCOUT_VERSION="${PROJECT_VERSION}")
scout_add_tests(scout_eval_tests SOURCES ${scout_eval_tests} LIBS scout_eval)
