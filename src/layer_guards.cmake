# Guard headers: the compiler's own refusal of a library a layer must not use.
#
# Debian installs nlohmann-json, CLI11, Cairo, libpng and fontconfig under /usr/include,
# which every compile searches, so leaving a library out of a layer's links does not stop a
# file of that layer from including its headers. iglic_layer_guard(<target> <layer> <library>...)
# makes an interface target that puts, ahead of the system directories, a header of the
# same name for each public header of each library named; each holds only an #error naming
# the layer. A layer's library links its guard privately, and so does its test executable.

set(IGLIC_GUARDED_HEADERS_nlohmann
    nlohmann/json.hpp nlohmann/json_fwd.hpp nlohmann/adl_serializer.hpp
    nlohmann/ordered_map.hpp)
set(IGLIC_GUARDED_HEADERS_cli11
    CLI/CLI.hpp CLI/App.hpp CLI/Option.hpp CLI/Error.hpp CLI/Config.hpp CLI/Formatter.hpp
    CLI/Validators.hpp)
set(IGLIC_GUARDED_HEADERS_cairo
    cairo.h cairo-pdf.h cairo-svg.h cairo-ps.h cairo-ft.h cairo-script.h cairo-xlib.h
    cairo/cairo.h cairo/cairo-pdf.h cairo/cairo-svg.h cairo/cairo-ps.h cairo/cairo-ft.h)
set(IGLIC_GUARDED_HEADERS_libpng
    png.h pngconf.h pnglibconf.h libpng16/png.h libpng/png.h)
set(IGLIC_GUARDED_HEADERS_fontconfig
    fontconfig/fontconfig.h fontconfig/fcfreetype.h ft2build.h freetype2/ft2build.h)

function(iglic_layer_guard target layer)
  set(directory "${PROJECT_BINARY_DIR}/layer_guards/${layer}")
  foreach(library IN LISTS ARGN)
    if(NOT DEFINED IGLIC_GUARDED_HEADERS_${library})
      message(FATAL_ERROR "iglic_layer_guard: no guarded headers for library '${library}'")
    endif()
    foreach(header IN LISTS IGLIC_GUARDED_HEADERS_${library})
      file(CONFIGURE OUTPUT "${directory}/${header}" CONTENT
           "#error \"the ${layer} layer must not use ${library} (<${header}>): see docs/architecture.md\"\n")
    endforeach()
  endforeach()
  add_library(${target} INTERFACE)
  target_include_directories(${target} BEFORE INTERFACE "${directory}")
endfunction()
