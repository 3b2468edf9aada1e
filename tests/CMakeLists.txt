# End-to-end tests: the scout binary and the io + core layers together.
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)  # report_test.cpp builds results databases
file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
scout_add_tests(scout_integration_tests SOURCES ${integration_tests} support.cpp oracle.cpp
                LIBS scout_io scout_eval scout_stats nlohmann_json::nlohmann_json SQLite::SQLite3)
add_dependencies(scout_integration_tests scout)
add_subdirectory(slurm)
if(SCOUT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The dependency rule itself (cmake/check_includes.cmake): a header of the grid that includes the
# simulation is refused, naming the include; one within the grid's dependencies passes.
foreach(case wrong right)
  add_test(NAME DependencyRule.${case}
           COMMAND ${CMAKE_COMMAND} -DLIBRARY=scout_core_grid
                   "-DALLOWED=core/grid;core/geometry;core/check.h"
                   "-DROOTS=${SCOUT_INCLUDE_ROOTS}"
                   -DFILES=${PROJECT_SOURCE_DIR}/tests/data/includes/${case}.h
                   -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/dependency-rule-${case}.stamp
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
endforeach()
set_tests_properties(DependencyRule.wrong PROPERTIES
  PASS_REGULAR_EXPRESSION "wrong.h: includes \"core/sim/scenario.h\", but scout_core_grid may only use core/grid, core/geometry, core/check.h\n")
set_tests_properties(DependencyRule.right PROPERTIES FAIL_REGULAR_EXPRESSION "dependency rule")
