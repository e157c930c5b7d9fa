# Fails if a source file includes a header by a relative path ("../io/...") or an absolute
# one: such a path walks around the layers' include roots, which the compiler checks.
# Run by CTest: cmake -DSOURCE_DIR=... -P check_layer_includes.cmake
file(GLOB_RECURSE files "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cc"
     "${SOURCE_DIR}/cli/*.h" "${SOURCE_DIR}/cli/*.cc" "${SOURCE_DIR}/tests/*.h"
     "${SOURCE_DIR}/tests/*.cc" "${SOURCE_DIR}/bench/*.cc")
set(bad "")
foreach(file IN LISTS files)
  file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    if(line MATCHES "[<\"](/|[^>\"]*\\.\\./)")
      list(APPEND bad "${file}: ${line}")
    endif()
  endforeach()
endforeach()
if(bad)
  string(REPLACE ";" "\n" bad "${bad}")
  message(FATAL_ERROR "includes that walk around the include roots:\n${bad}")
endif()
list(LENGTH files count)
message(STATUS "includes: ${count} files name their headers by include root")
