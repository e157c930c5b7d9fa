find_package(benchmark REQUIRED)
add_executable(iglic_benchmarks classify_benchmark.cc)
target_link_libraries(iglic_benchmarks PRIVATE iglic_io benchmark::benchmark_main iglic_warnings)

# Objects analysed in the core alone, and streamed through the object reader and writer.
add_executable(iglic_object_benchmarks object_benchmark.cc)
target_link_libraries(iglic_object_benchmarks PRIVATE iglic_io benchmark::benchmark_main
                      iglic_warnings)
