# The viewer (docs/overview.md#the-step-loop). Two layers: scout_viewer_model is plain code that needs no
# window (viewport maths, overlays, key map, speed control, colour maps, the scene drawn on an
# abstract Canvas, PNG encoding) and is unit-tested; scout_viewer adds GLFW, OpenGL 3.3 core
# and Dear ImGui. Depends on core and io; neither knows it exists.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
find_package(OpenGL REQUIRED)

add_library(scout_viewer_model STATIC annotations.cpp canvas.cpp controls.cpp overlays.cpp
                                      recording.cpp replay.cpp
                                      scene.cpp session.cpp
                                      screenshot.cpp view_math.cpp)
target_link_libraries(scout_viewer_model PUBLIC scout_io PRIVATE PkgConfig::STB scout_flags)
scout_include_rule(scout_viewer_model viewer scout_io)

add_library(scout_viewer STATIC viewer.cpp)
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)
target_include_directories(scout_viewer SYSTEM PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(scout_viewer PUBLIC scout_viewer_model
                      PRIVATE PkgConfig::IMGUI PkgConfig::GLFW3 OpenGL::GL ${CMAKE_DL_LIBS}
                              scout_flags)
scout_include_rule(scout_viewer viewer scout_viewer_model)

file(GLOB viewer_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
scout_add_tests(scout_viewer_tests SOURCES ${viewer_tests} LIBS scout_viewer_model)
if(TARGET scout_viewer_tests)
  target_link_libraries(scout_viewer_tests PRIVATE PkgConfig::STB)
endif()
