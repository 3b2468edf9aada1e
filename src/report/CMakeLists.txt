# The evaluation layer: reads the results database (through scout_results), writes statistics
# CSVs, the Markdown report and its figures (PLplot, cairo drivers). Depends on results, io and
# the core.
find_path(PLPLOT_INCLUDE_DIR plplot.h PATH_SUFFIXES plplot REQUIRED)
find_library(PLPLOT_LIBRARY plplot REQUIRED)

file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER report_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_report STATIC ${report_sources})
target_link_libraries(scout_report PUBLIC scout_results PRIVATE ${PLPLOT_LIBRARY}
                      scout_flags)
target_include_directories(scout_report SYSTEM PRIVATE ${PLPLOT_INCLUDE_DIR})

scout_add_tests(scout_report_tests SOURCES ${report_tests} LIBS scout_report)
