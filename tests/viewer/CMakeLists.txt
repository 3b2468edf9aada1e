# End-to-end viewer tests: the scout binary drawing under a private Xvfb server.
scout_add_tests(scout_viewer_e2e_tests SOURCES viewer_e2e_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/support.cpp LIBS scout_viewer_model PkgConfig::STB)
if(TARGET scout_viewer_e2e_tests)
  target_include_directories(scout_viewer_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(scout_viewer_e2e_tests scout)
endif()
