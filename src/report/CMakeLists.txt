# The report: reads the results database (SQLite), writes statistics CSVs, the Markdown report
# and its figures (PLplot, cairo drivers). Depends on io, stats and the core.
find_package(SQLite3 REQUIRED)
find_path(PLPLOT_INCLUDE_DIR plplot.h PATH_SUFFIXES plplot REQUIRED)
find_library(PLPLOT_LIBRARY plplot REQUIRED)

scout_library(scout_report report DEPS scout_io scout_stats
              PRIVATE_LINKS SQLite::SQLite3 ${PLPLOT_LIBRARY})
target_include_directories(scout_report SYSTEM PRIVATE ${PLPLOT_INCLUDE_DIR})
