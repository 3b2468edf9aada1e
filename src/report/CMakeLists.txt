# The report: reads the results database (through scout_results), writes statistics CSVs, the
# Markdown report and its figures (PLplot, cairo drivers). Depends on results, stats, io and the
# core.
find_path(PLPLOT_INCLUDE_DIR plplot.h PATH_SUFFIXES plplot REQUIRED)
find_library(PLPLOT_LIBRARY plplot REQUIRED)

scout_library(scout_report report DEPS scout_results scout_stats PRIVATE_LINKS ${PLPLOT_LIBRARY})
target_include_directories(scout_report SYSTEM PRIVATE ${PLPLOT_INCLUDE_DIR})
scout_add_tests(scout_report_tests SOURCES ${scout_report_tests} LIBS scout_report)
