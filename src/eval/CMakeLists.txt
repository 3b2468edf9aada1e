# The evaluation layer: batch runs into the results database (through scout_results). Depends
# on results, io and core.
find_package(Threads REQUIRED)

file(GLOB eval_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER eval_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB eval_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_eval STATIC ${eval_sources})
target_link_libraries(scout_eval PUBLIC scout_results Threads::Threads PRIVATE scout_flags)
target_compile_definitions(scout_eval PRIVATE SCOUT_VERSION="${PROJECT_VERSION}")

scout_add_tests(scout_eval_tests SOURCES ${eval_tests} LIBS scout_eval)
