find_package(GTest REQUIRED)
include(GoogleTest)

# End-to-end tests start the real binary; this small library does it.
add_library(iglic_test_support STATIC support/run_binary.cc)
target_include_directories(iglic_test_support PUBLIC .)
target_compile_definitions(iglic_test_support PUBLIC
  IGLIC_BINARY="$<TARGET_FILE:iglic>"
  IGLIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGLIC_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(iglic_test_support iglic)

# One GoogleTest executable per module; each file is that module's specification.
function(iglic_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE iglic_io iglic_test_support GTest::gtest_main
                        nlohmann_json::nlohmann_json
                        iglic_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

iglic_add_test(core_tests
  core/angles_test.cc
  core/boundary_tolerance_test.cc
  core/liftability_test.cc
  core/wrench_test.cc
)
iglic_add_test(io_tests
  io/atomic_file_test.cc
  io/explain_test.cc
  io/number_text_test.cc
  io/grasp_reader_test.cc
  io/result_writer_test.cc
  io/streams_test.cc
)
iglic_add_test(cli_tests
  cli/bad_input_corpus_test.cc
  cli/classify_command_test.cc
  cli/output_safety_test.cc
)

# The chart: its data, its drawing, and the plot and chart commands.
iglic_add_test(chart_tests core/chart_test.cc)
iglic_add_test(render_tests render/chart_renderer_test.cc)
target_link_libraries(render_tests PRIVATE iglic_render PkgConfig::Cairo)
iglic_add_test(plot_tests cli/plot_command_test.cc)

# The core must not see JSON, Cairo or CLI11: a stray include is a failing test.
add_test(NAME core_includes_only_eigen
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/src/core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_includes.cmake)

# Output bytes are deliberate: every recorded run must hash as tests/golden/outputs.sha256.
add_test(NAME golden_outputs
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-golden.sh $<TARGET_FILE:iglic>)
set_tests_properties(golden_outputs PROPERTIES TIMEOUT 600)
