# The evaluation layer: batch runs into the results database (through scout_results), merging.
# Depends on results, io and core.
find_package(Threads REQUIRED)

scout_library(scout_eval eval DEPS scout_results LINKS Threads::Threads)
target_compile_definitions(scout_eval PRIVATE SCOUT_VERSION="${PROJECT_VERSION}")
scout_add_tests(scout_eval_tests SOURCES ${scout_eval_tests} LIBS scout_eval)
