find_package(GTest REQUIRED)
include(GoogleTest)

# End-to-end tests start the real binary; this small library does it.
add_library(iglic_test_support STATIC support/run_binary.cc)
target_include_directories(iglic_test_support PUBLIC .)
target_compile_definitions(iglic_test_support PUBLIC
  IGLIC_BINARY="$<TARGET_FILE:iglic>"
  IGLIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGLIC_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
target_link_libraries(iglic_test_support PRIVATE iglic_warnings)
add_dependencies(iglic_test_support iglic)

# One GoogleTest executable per layer, linking that layer and what it is allowed to see,
# under the layer's guard: the core's tests see the core and Eigen only. Each file is its
# module's specification.
function(iglic_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "" "SOURCES;LINKS")
  add_executable(${name} ${test_SOURCES})
  target_link_libraries(${name} PRIVATE ${test_LINKS} GTest::gtest_main iglic_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

iglic_add_test(core_tests
  SOURCES core/angles_test.cc
          core/arc_margin_test.cc
          core/boundary_path_test.cc
          core/boundary_tolerance_test.cc
          core/chart_geometry_test.cc
          core/chart_margins_test.cc
          core/contact_warnings_test.cc
          core/finger_feasibility_test.cc
          core/grasp_plan_test.cc
          core/liftability_test.cc
          core/mirror_symmetry_test.cc
          core/number_format_test.cc
          core/object_analysis_test.cc
          core/object_test.cc
          core/polygon_test.cc
          core/position_errors_test.cc
          core/two_finger_grasp_test.cc
          core/wrench_test.cc
  LINKS iglic_core iglic_core_guard)
# The core's tests share hand-made objects and random polygons (core/object_fixtures.h).
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iglic_add_test(figure_tests
  SOURCES figure/chart_figure_test.cc
          figure/liftability_map_figure_test.cc
          figure/object_diagram_mirror_test.cc
          figure/object_diagram_test.cc
  LINKS iglic_figure iglic_figure_guard)
# The diagram's tests draw the core's objects (core/object_fixtures.h) and their own.
target_include_directories(figure_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iglic_add_test(io_tests
  SOURCES io/atomic_file_test.cc
          io/csv_table_test.cc
          io/explain_test.cc
          io/number_text_test.cc
          io/grasp_reader_test.cc
          io/object_reader_test.cc
          io/ordered_blocks_test.cc
          io/grasp_record_reader_test.cc
          io/plain_json_lines_test.cc
          io/json_stream_test.cc
          io/record_fields_test.cc
          io/result_writer_test.cc
          io/streams_test.cc
          io/text_quote_test.cc
  # nlohmann-json reads the writers' output back, independently of iglic's own readers.
  LINKS iglic_io iglic_io_guard iglic_test_support nlohmann_json::nlohmann_json)
# The io layer's own parts (the CSV table, the JSON stream) are tested at their private
# interfaces too.
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
iglic_add_test(render_tests
  SOURCES render/canvas_test.cc
          render/chart_layout_test.cc
          render/chart_renderer_test.cc
          render/font_faces_test.cc
          render/liftability_map_renderer_test.cc
          render/object_diagram_renderer_test.cc
          render/style_test.cc
          render/surface_test.cc
  LINKS iglic_render iglic_render_guard iglic_test_support PkgConfig::iglic_cairo)
# The render layer's parts below its public API (style, canvas, surface painters) are
# specified by their private headers.
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
iglic_add_test(cli_tests
  SOURCES cli/analyze_command_test.cc
          cli/plan_command_test.cc
          cli/analyze_threads_test.cc
          cli/classify_threads_test.cc
          cli/bad_input_corpus_test.cc
          cli/classify_command_test.cc
          cli/messages_test.cc
          cli/object_corpus_test.cc
          cli/output_safety_test.cc
          cli/progress_test.cc
          cli/progress_text_test.cc
          cli/robust_command_test.cc
          ${PROJECT_SOURCE_DIR}/cli/progress_text.cc
  # nlohmann-json reads analyze's output back, independently of iglic's own readers.
  LINKS iglic_io iglic_test_support nlohmann_json::nlohmann_json)
# The progress line's text is a pure function of the command line's, tested at its header.
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/cli)
iglic_add_test(plot_tests
  SOURCES cli/plot_command_test.cc
  LINKS iglic_test_support)
iglic_add_test(draw_tests
  SOURCES cli/draw_command_test.cc
  LINKS iglic_test_support)

# The layers hold: each probe is a file of one layer that includes what the layer must not
# use, and must fail to compile, for the guard's reason or because the header is not on the
# layer's include path; each layer's control probe, which includes only what it may, must
# compile. See layering/CMakeLists.txt.
add_subdirectory(layering)

# Includes name headers by their include root, never by a path relative to the file, which
# would walk around the layers.
add_test(NAME includes_use_include_roots
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layer_includes.cmake)

# Every example of README.md, docs/*.md (globbed when the test runs) and the help runs as
# written in a copy of the source tree, with the exit status it states (see
# scripts/check-examples.sh for which lines are examples and the "# exits N" convention).
# With the Python module built, its examples run with the interpreter it was built for and
# the build tree's package (python/CMakeLists.txt sets the two properties).
set(iglic_python_examples $<TARGET_EXISTS:iglic_python>)
add_test(NAME documented_examples_run
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-examples.sh $<TARGET_FILE:iglic>
          $<${iglic_python_examples}:$<TARGET_PROPERTY:iglic_python,IGLIC_INTERPRETER>>
          $<${iglic_python_examples}:$<TARGET_PROPERTY:iglic_python,IGLIC_PACKAGE_PARENT>>)
set_tests_properties(documented_examples_run PROPERTIES TIMEOUT 300)

# The man page is the binary's help, whole and readable, and made again gives the same bytes;
# it is skipped (77) when help2man was missing at configure time. The bash completion offers
# exactly the subcommands, options and formats the help lists, and files by extension.
add_test(NAME man_page_shows_the_help
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_integration/man_page_test.sh
          $<TARGET_FILE:iglic> "${IGLIC_MAN_PAGE}" "${IGLIC_MAN_PAGE_EPOCH}")
set_tests_properties(man_page_shows_the_help PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME bash_completion_follows_the_help
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_integration/completion_test.sh
          $<TARGET_FILE:iglic> ${PROJECT_SOURCE_DIR}/completions/iglic.bash)
# The zsh completion hands over to the bash one; skipped (77) without zsh.
add_test(NAME zsh_completion_runs_the_bash_one
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_integration/zsh_completion_test.sh
          ${PROJECT_SOURCE_DIR}/completions)
set_tests_properties(zsh_completion_runs_the_bash_one PROPERTIES SKIP_RETURN_CODE 77)
# The man page (gzipped) and both completions install where man and the shells look, by
# the prefix given at install time.
if(IGLIC_INSTALL)
  add_test(NAME shell_integration_installs_where_shells_look
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_integration/install_test.sh
            ${PROJECT_BINARY_DIR} "${IGLIC_MAN_PAGE}")
endif()

# scripts/random-grasps.sh, the input of the timing scripts and of the examples' pipelines,
# writes only grasps that classify accepts, at both ends of awk's rand().
add_test(NAME random_grasps_are_valid
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generators/random_grasps_test.sh $<TARGET_FILE:iglic>)

# A batch is a stream filter that GNU parallel shards unchanged: the sharded runs give the
# serial run's bytes, CSV (headers handled) and JSON Lines, and bad rows' exit statuses
# are as README.md's "Many cores, many machines" says. Skipped where parallel is missing.
add_test(NAME sharded_runs_match_serial
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale_out/gnu_parallel_test.sh $<TARGET_FILE:iglic>)
set_tests_properties(sharded_runs_match_serial PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Output bytes are deliberate: every recorded run must hash as tests/golden/outputs.sha256.
# Not in the sanitizer build: scripts/test.sh checks that its binary gives the Release
# binary's bytes on the same runs (scripts/check-build-determinism.sh).
if(NOT IGLIC_SANITIZE)
  add_test(NAME golden_outputs
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-golden.sh $<TARGET_FILE:iglic>)
  set_tests_properties(golden_outputs PROPERTIES TIMEOUT 600)
endif()

# iglic as a library: installed into a fresh prefix, the tree checked, and a small project
# built against it three ways (find_package, pkg-config, add_subdirectory) and run. Not in
# the sanitizer build, whose libraries only a sanitized program could link.
if(NOT IGLIC_SANITIZE)
  add_test(NAME library_consumers_build
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(library_consumers_build PROPERTIES TIMEOUT 600)
endif()
