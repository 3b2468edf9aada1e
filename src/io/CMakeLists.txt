# The io layer: configuration (libxml2), map_server maps (yaml-cpp, stb_image), trace, map and
# results files. Depends on the core only.
find_package(LibXml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

scout_library(scout_io io DEPS scout_core PRIVATE_LINKS LibXml2::LibXml2 yaml-cpp PkgConfig::STB)
scout_add_tests(scout_io_tests SOURCES ${scout_io_tests} LIBS scout_io)
if(TARGET scout_io_tests)
  target_link_libraries(scout_io_tests PRIVATE PkgConfig::STB)
endif()
