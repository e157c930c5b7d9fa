cmake_minimum_required(VERSION 3.25)
project(iglic VERSION 0.1.0 DESCRIPTION "The Initial Grasp Liftability Chart" LANGUAGES CXX)

# Added to another project (add_subdirectory, FetchContent), iglic builds its core and no
# more, leaves the parent's build type alone and finds only what the parts asked for need:
# the core needs Eigen; io adds nlohmann-json; render adds Cairo, libpng, fontconfig and
# FreeType; the command adds CLI11; the tests add GoogleTest.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IGLIC_BUILD_CLI "Build the iglic command (and with it the io and render layers)"
       ${PROJECT_IS_TOP_LEVEL})
if(PROJECT_IS_TOP_LEVEL OR IGLIC_BUILD_CLI)
  set(iglic_default_layers ON)
else()
  set(iglic_default_layers OFF)
endif()
option(IGLIC_BUILD_IO "Build the io layer: reading grasps and objects, writing results"
       ${iglic_default_layers})
option(IGLIC_BUILD_RENDER "Build the figure and render layers: the chart and diagrams"
       ${iglic_default_layers})
option(IGLIC_BUILD_TESTS "Build the GoogleTest suite (needs the command)" ${PROJECT_IS_TOP_LEVEL})
option(IGLIC_INSTALL "Generate the install rules and the CMake and pkg-config packages"
       ${PROJECT_IS_TOP_LEVEL})
option(IGLIC_BUILD_BENCHMARKS "Build the Google Benchmark target" OFF)
option(IGLIC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(IGLIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IGLIC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(IGLIC_BUILD_CLI AND NOT (IGLIC_BUILD_IO AND IGLIC_BUILD_RENDER))
  message(FATAL_ERROR "IGLIC_BUILD_CLI needs IGLIC_BUILD_IO and IGLIC_BUILD_RENDER")
endif()
if(IGLIC_BUILD_TESTS AND NOT IGLIC_BUILD_CLI)
  message(FATAL_ERROR "IGLIC_BUILD_TESTS needs IGLIC_BUILD_CLI: the tests run the command")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(IGLIC_BUILD_IO)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()
if(IGLIC_BUILD_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(iglic_cairo REQUIRED IMPORTED_TARGET cairo)
  pkg_check_modules(iglic_png REQUIRED IMPORTED_TARGET libpng)
  pkg_check_modules(iglic_fontconfig REQUIRED IMPORTED_TARGET fontconfig)
  pkg_check_modules(iglic_freetype REQUIRED IMPORTED_TARGET freetype2)
endif()
if(IGLIC_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()

include(GNUInstallDirs)

# Warnings for our own targets only.
add_library(iglic_warnings INTERFACE)
target_compile_options(iglic_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  $<$<BOOL:${IGLIC_WARNINGS_AS_ERRORS}>:-Werror>)

if(IGLIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, each a library with its own include root (src/<layer>/include, headers included
# as "iglic/<layer>/..."), its sources private, and links in one direction only:
#   core (Eigen) <- figure <- render (Cairo, libpng, fontconfig, FreeType)
#   core <- io (nlohmann-json)          cli (CLI11) -> all
# A layer cannot reach the headers of a layer it does not link, and the libraries it must
# not use are shadowed by guard headers that stop the compile (src/layer_guards.cmake).
include(src/layer_guards.cmake)
iglic_layer_guard(iglic_core_guard core nlohmann cli11 cairo libpng fontconfig)
iglic_layer_guard(iglic_figure_guard figure nlohmann cli11 cairo libpng fontconfig)
iglic_layer_guard(iglic_io_guard io cli11 cairo libpng fontconfig)
iglic_layer_guard(iglic_render_guard render nlohmann cli11)

# iglic_add_layer(<layer> <source>...) makes the static library iglic_<layer>, known to
# users as iglic::<layer> both in this build and installed. Its public headers are
# src/<layer>/include/iglic/<layer>/*.h; its guard and warnings are for this build only.
# Position-independent code, so that the Python module and shared consumers can link it.
function(iglic_add_layer layer)
  add_library(iglic_${layer} STATIC ${ARGN})
  add_library(iglic::${layer} ALIAS iglic_${layer})
  set_target_properties(iglic_${layer} PROPERTIES EXPORT_NAME ${layer}
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_features(iglic_${layer} PUBLIC cxx_std_20)
  target_include_directories(iglic_${layer} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/${layer}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(iglic_${layer} PRIVATE
    $<BUILD_INTERFACE:iglic_${layer}_guard> $<BUILD_INTERFACE:iglic_warnings>)
endfunction()

# The core: the mechanics and the chart's geometry. Eigen only.
iglic_add_layer(core
  src/core/angles.cc
  src/core/arc_margin.cc
  src/core/boundary_path.cc
  src/core/chart_geometry.cc
  src/core/chart_margins.cc
  src/core/contact_warnings.cc
  src/core/finger_feasibility.cc
  src/core/grasp_plan.cc
  src/core/liftability.cc
  src/core/number_format.cc
  src/core/object_analysis.cc
  src/core/object.cc
  src/core/outcome.cc
  src/core/polygon.cc
  src/core/position_errors.cc
  src/core/simple_polygon.cc
  src/core/two_finger_grasp.cc
  src/core/wrench.cc
)
target_link_libraries(iglic_core PUBLIC Eigen3::Eigen)
# Dragonbox, from fmt used header-only, finds the shortest digits of a number faster than
# std::to_chars, with the same bytes (src/core/number_format.cc). Optional: without fmt
# the core uses std::to_chars, and nothing of fmt is needed by users of the library.
find_package(fmt 9 QUIET CONFIG)
if(fmt_FOUND)
  target_link_libraries(iglic_core PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only>)
  set_source_files_properties(src/core/number_format.cc PROPERTIES
                              COMPILE_DEFINITIONS IGLIC_DRAGONBOX=1)
endif()

# Reading grasps and writing results: CSV, JSON Lines, JSON, text.
if(IGLIC_BUILD_IO)
  iglic_add_layer(io
    src/io/atomic_file.cc
    src/io/chart_settings_reader.cc
    src/io/csv_table.cc
    src/io/analysis_fields.cc
    src/io/analysis_writer.cc
    src/io/plan_writer.cc
    src/io/explain.cc
    src/io/explain_object.cc
    src/io/grasp_reader.cc
    src/io/grasp_record_reader.cc
    src/io/input_lines.cc
    src/io/json_document.cc
    src/io/json_lines.cc
    src/io/json_stream.cc
    src/io/json_stream_handler.cc
    src/io/line_blocks.cc
    src/io/number_text.cc
    src/io/object_record_reader.cc
    src/io/object_sniffing.cc
    src/io/record_fields.cc
    src/io/result_writer.cc
    src/io/robustness_writer.cc
    src/io/streams.cc
    src/io/text_quote.cc
  )
  target_include_directories(iglic_io PRIVATE src/io)
  # The ordered block pipeline (iglic/io/ordered_blocks.h) runs worker threads.
  find_package(Threads REQUIRED)
  # nlohmann-json is header-only and private: nothing of it is linked, so users of the
  # installed library need not have it.
  target_link_libraries(iglic_io PUBLIC iglic_core Threads::Threads
                        PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
endif()

# The pictures: what each shows as plain data (figure), and drawing it with Cairo (render).
if(IGLIC_BUILD_RENDER)
  # What each picture shows, as plain data: the chart's curves, labels, markers and notes.
  iglic_add_layer(figure
    src/figure/chart_figure.cc
    src/figure/liftability_map_figure.cc
    src/figure/object_diagram.cc
    src/figure/object_diagram_geometry.cc
    src/figure/object_diagram_layout.cc
  )
  target_include_directories(iglic_figure PRIVATE src/figure)
  target_link_libraries(iglic_figure PUBLIC iglic_core)

  # Drawing figures with Cairo: PNG, SVG, PDF, off-screen.
  iglic_add_layer(render
    src/render/canvas.cc
    src/render/chart_inset_painter.cc
    src/render/chart_painter.cc
    src/render/chart_renderer.cc
    src/render/crowd_raster.cc
    src/render/font_faces.cc
    src/render/liftability_map_painter.cc
    src/render/liftability_map_renderer.cc
    src/render/diagram_symbols.cc
    src/render/object_diagram_drawing.cc
    src/render/object_diagram_labels.cc
    src/render/object_diagram_painter.cc
    src/render/object_diagram_renderer.cc
    src/render/style.cc
    src/render/surface.cc
  )
  target_include_directories(iglic_render PRIVATE src/render)
  target_link_libraries(iglic_render PUBLIC iglic_figure
                        PRIVATE PkgConfig::iglic_cairo PkgConfig::iglic_png
                                PkgConfig::iglic_fontconfig PkgConfig::iglic_freetype)
  # The chart's font files, as fontconfig finds them here, for the renderer to load
  # straight through FreeType without starting fontconfig (src/render/font_faces.cc); a
  # file not found leaves the renderer to fontconfig.
  find_program(IGLIC_FC_MATCH fc-match)
  foreach(style IN ITEMS regular bold)
    set(pattern "DejaVu Sans")
    if(style STREQUAL "bold")
      set(pattern "DejaVu Sans:bold")
    endif()
    set(file "")
    if(IGLIC_FC_MATCH)
      execute_process(COMMAND ${IGLIC_FC_MATCH} -f "%{file}" "${pattern}"
                      OUTPUT_VARIABLE file ERROR_QUIET RESULT_VARIABLE failed)
      if(failed OR NOT file MATCHES "DejaVuSans(-Bold)?\\.ttf$")
        set(file "")
      endif()
    endif()
    string(TOUPPER "${style}" upper)
    set(IGLIC_${upper}_FONT_FILE "${file}" CACHE FILEPATH "The chart's ${style} font file")
  endforeach()
  set_source_files_properties(src/render/font_faces.cc PROPERTIES COMPILE_DEFINITIONS
    "IGLIC_FONT_FILE=\"${IGLIC_REGULAR_FONT_FILE}\";IGLIC_BOLD_FONT_FILE=\"${IGLIC_BOLD_FONT_FILE}\"")
endif()

# The command line.
if(IGLIC_BUILD_CLI)
  add_executable(iglic
    cli/main.cc
    cli/angle_arguments.cc
    cli/chart_command.cc
    cli/chart_options.cc
    cli/analyze_command.cc
    cli/object_io_options.cc
    cli/plan_command.cc
    cli/classify_command.cc
    cli/draw_command.cc
    cli/image_output.cc
    cli/bad_records.cc
    cli/block_output.cc
    cli/messages.cc
    cli/option_checks.cc
    cli/output_target.cc
    cli/parse_errors.cc
    cli/plot_command.cc
    cli/progress.cc
    cli/progress_text.cc
    cli/robust_command.cc
  )
  target_include_directories(iglic PRIVATE cli)
  target_compile_definitions(iglic PRIVATE IGLIC_VERSION="${PROJECT_VERSION}")
  target_link_libraries(iglic PRIVATE iglic_io iglic_render CLI11::CLI11 iglic_warnings)
  # The man page, made from the help, and the bash and zsh completions.
  include(cmake/shell_integration.cmake)
endif()

if(IGLIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(IGLIC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(IGLIC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The Python module (python/, docs/python.md): the option IGLIC_PYTHON, on by default when
# pybind11 is found and iglic is the top-level project and off with the sanitizers, is
# defined there, with how the interpreter is chosen and where the package is installed.
add_subdirectory(python)

if(IGLIC_INSTALL)
  include(cmake/install.cmake)
  # The Debian packages are iglic's own: a parent project keeps its CPack to itself.
  if(PROJECT_IS_TOP_LEVEL)
    include(cmake/package.cmake)
  endif()
endif()
