# The io layer: configuration (libxml2), map_server maps (yaml-cpp, stb_image), trace, map and
# results files. Depends on the core only.
find_package(LibXml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

scout_library(scout_io io DEPS scout_core PRIVATE_LINKS LibXml2::LibXml2 yaml-cpp PkgConfig::STB)
# ParseFinite.IgnoresTheLocale needs a decimal-comma locale. Debian installs none by default, so
# de_DE.UTF-8 is compiled from the locales package's sources into the build tree (no root, nothing
# changed on the machine) and the io tests find it through LOCPATH; without localedef or the
# sources the test skips itself.
find_program(SCOUT_LOCALEDEF localedef)
set(io_test_locale "")
if(SCOUT_BUILD_TESTS AND SCOUT_LOCALEDEF AND EXISTS /usr/share/i18n/locales/de_DE)
  set(io_locale_dir ${CMAKE_CURRENT_BINARY_DIR}/locale)
  add_custom_command(
    OUTPUT ${io_locale_dir}/de_DE.UTF-8/LC_NUMERIC
    COMMAND ${CMAKE_COMMAND} -E make_directory ${io_locale_dir}/de_DE.UTF-8
    # A locale that does not compile leaves the test to skip itself; it does not fail the build.
    COMMAND sh -c "'${SCOUT_LOCALEDEF}' -i de_DE -f UTF-8 '${io_locale_dir}/de_DE.UTF-8' || echo 'scout: the de_DE.UTF-8 locale did not compile: ParseFinite.IgnoresTheLocale will skip' >&2"
    COMMAND ${CMAKE_COMMAND} -E touch ${io_locale_dir}/de_DE.UTF-8/LC_NUMERIC
    COMMENT "Compiling the de_DE.UTF-8 locale for the io tests")
  add_custom_target(scout_io_test_locale DEPENDS ${io_locale_dir}/de_DE.UTF-8/LC_NUMERIC)
  set(io_test_locale ENVIRONMENT LOCPATH=${io_locale_dir})
endif()
scout_add_tests(scout_io_tests SOURCES ${scout_io_tests} LIBS scout_io ${io_test_locale})
if(TARGET scout_io_tests)
  target_link_libraries(scout_io_tests PRIVATE PkgConfig::STB)
  if(TARGET scout_io_test_locale)
    add_dependencies(scout_io_tests scout_io_test_locale)
  endif()
endif()
