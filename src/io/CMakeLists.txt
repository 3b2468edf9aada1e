# The io layer: configuration (libxml2), trace, map and results files. Depends on the core only.
find_package(LibXml2 REQUIRED)

scout_library(scout_io io DEPS scout_core PRIVATE_LINKS LibXml2::LibXml2)
scout_add_tests(scout_io_tests SOURCES ${scout_io_tests} LIBS scout_io)
