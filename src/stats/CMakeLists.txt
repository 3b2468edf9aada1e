# Statistics: summaries, confidence intervals, significance tests, rankings and application
# scores (docs/statistics.md). Needs nothing of the simulation; used by the report and `rank`.
scout_library(scout_stats stats DEPS scout_check)
scout_add_tests(scout_stats_tests SOURCES ${scout_stats_tests} LIBS scout_stats)
