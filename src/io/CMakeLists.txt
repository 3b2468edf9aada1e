# The io layer: configuration (libxml2), map_server maps (yaml-cpp, stb_image), trace and map
# files. Depends on the core only.
find_package(LibXml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER io_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_io STATIC ${io_sources})
target_link_libraries(scout_io PUBLIC scout_core PRIVATE LibXml2::LibXml2 yaml-cpp PkgConfig::STB
                                                         scout_flags)

scout_add_tests(scout_io_tests SOURCES ${io_tests} LIBS scout_io)
if(TARGET scout_io_tests)
  target_link_libraries(scout_io_tests PRIVATE PkgConfig::STB)
endif()
