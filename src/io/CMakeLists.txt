# The io layer: configuration (libxml2), trace and map files. Depends on the core only.
find_package(LibXml2 REQUIRED)

file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER io_sources EXCLUDE REGEX "_test\\.cpp$")
file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_library(scout_io STATIC ${io_sources})
target_link_libraries(scout_io PUBLIC scout_core PRIVATE LibXml2::LibXml2 scout_flags)

scout_add_tests(scout_io_tests SOURCES ${io_tests} LIBS scout_io)
