find_package(benchmark REQUIRED)
add_executable(iglic_benchmarks classify_benchmark.cc)
target_link_libraries(iglic_benchmarks PRIVATE iglic_io benchmark::benchmark_main iglic_warnings)

# Objects analysed in the core alone, and streamed through the object reader and writer.
add_executable(iglic_object_benchmarks object_benchmark.cc)
target_link_libraries(iglic_object_benchmarks PRIVATE iglic_io benchmark::benchmark_main
                      iglic_warnings)

# The floor under classify's batch path (bench/classify_limit.cc), for
# scripts/time-classify.sh to show how close iglic comes to it.
add_executable(iglic_classify_limit classify_limit.cc)
target_link_libraries(iglic_classify_limit PRIVATE iglic_core iglic_warnings)

# Margins and plans (bench/planning_benchmark.cc).
add_executable(iglic_planning_benchmarks planning_benchmark.cc)
target_link_libraries(iglic_planning_benchmarks PRIVATE iglic_core benchmark::benchmark_main
                      iglic_warnings)
