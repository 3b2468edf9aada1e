# The core: pure computation, one library per folder, each allowed only the dependencies listed
# here (scout_include_rule fails the build on any other include). It includes no XML, SQLite,
# GL, ImGui, Python or file I/O; its only outside dependency is the header-only PCG generator.
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)

# The always-on assertion macro (core/check.h), shared by every library.
add_library(scout_check INTERFACE)
target_include_directories(scout_check INTERFACE ${PROJECT_SOURCE_DIR}/src)
scout_include_rule(scout_check core/check.h)

scout_library(scout_core_geometry core/geometry DEPS scout_check)
scout_library(scout_core_random core/random DEPS scout_core_geometry)
target_include_directories(scout_core_random SYSTEM PRIVATE ${PCG_INCLUDE_DIR})
scout_library(scout_core_world core/world DEPS scout_core_geometry)
scout_library(scout_core_robot core/robot DEPS scout_core_world scout_core_random)
scout_library(scout_core_sensor core/sensor DEPS scout_core_world scout_core_random)
scout_library(scout_core_draw core/draw DEPS scout_core_geometry)
scout_library(scout_core_grid core/grid DEPS scout_core_geometry)
scout_library(scout_core_truth core/truth DEPS scout_core_world)
scout_library(scout_core_occupancy core/occupancy DEPS scout_core_truth)
scout_library(scout_core_behaviour core/behaviour
              DEPS scout_core_grid scout_core_robot scout_core_sensor scout_core_occupancy)
scout_library(scout_core_strategy core/strategy DEPS scout_core_behaviour scout_core_draw)
scout_library(scout_core_sim core/sim DEPS scout_core_strategy scout_core_truth)

# Everything of the core, for the layers above it.
add_library(scout_core INTERFACE)
target_link_libraries(scout_core INTERFACE scout_core_sim scout_core_truth)
scout_include_rule(scout_core core scout_core_sim scout_core_truth)

set(core_tests ${scout_core_geometry_tests} ${scout_core_random_tests} ${scout_core_world_tests}
               ${scout_core_robot_tests} ${scout_core_sensor_tests}
               ${scout_core_draw_tests} ${scout_core_grid_tests}
               ${scout_core_occupancy_tests} ${scout_core_behaviour_tests} ${scout_core_strategy_tests} ${scout_core_sim_tests}
               ${scout_core_truth_tests})
scout_add_tests(scout_core_tests SOURCES ${core_tests} LIBS scout_core)
if(TARGET scout_core_tests)
  target_include_directories(scout_core_tests SYSTEM PRIVATE ${PCG_INCLUDE_DIR})
endif()
