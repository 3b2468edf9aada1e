cmake_policy(VERSION 3.20)
# Fails when a source file includes a Scout header its library may not depend on.
#
#   cmake -DLIBRARY=name -DALLOWED="core/geometry;core/world" -DROOTS="core;io;…"
#         -DFILES="a.cpp;b.h" -DSTAMP=file -P check_includes.cmake
#
# A quoted include whose first path component is one of ROOTS is a Scout header; it must start
# with one of the ALLOWED prefixes (the library's own folder and those of the libraries it is
# declared to depend on, in CMake). Other includes (system and third-party headers) are ignored.
set(bad "")
string(REPLACE ";" ", " allowed_text "${ALLOWED}")
foreach(file IN LISTS FILES)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*$" "\\1" header "${line}")
    string(REGEX MATCH "^[^/]+" root "${header}")
    if(NOT root IN_LIST ROOTS OR header STREQUAL root)
      continue()
    endif()
    set(ok FALSE)
    foreach(prefix IN LISTS ALLOWED)
      string(LENGTH "${prefix}/" n)
      string(SUBSTRING "${header}" 0 ${n} head)
      if(head STREQUAL "${prefix}/" OR header STREQUAL prefix)
        set(ok TRUE)
        break()
      endif()
    endforeach()
    if(NOT ok)
      list(APPEND bad "${file}: includes \"${header}\", but ${LIBRARY} may only use ${allowed_text}")
    endif()
  endforeach()
endforeach()
if(bad)
  # Printed as plain lines (message() would wrap them), then the failure.
  foreach(line IN LISTS bad)
    execute_process(COMMAND ${CMAKE_COMMAND} -E echo "${line}")
  endforeach()
  message(FATAL_ERROR "dependency rule broken (declared in CMake with scout_library)")
endif()
file(WRITE "${STAMP}" "ok\n")
