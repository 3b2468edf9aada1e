# End-to-end tests: the scout binary and the io + core layers together.
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)  # report_test.cpp builds results databases
file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
scout_add_tests(scout_integration_tests SOURCES ${integration_tests} support.cpp oracle.cpp
                LIBS scout_io scout_eval nlohmann_json::nlohmann_json SQLite::SQLite3)
add_dependencies(scout_integration_tests scout)
add_subdirectory(slurm)
