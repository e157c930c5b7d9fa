# libFuzzer targets for everything that reads user text: the angle and number syntax and
# the CSV, JSON Lines and JSON readers (with the result writers behind them), and the
# object reader with the core's placing and analysis and the analysis writers behind it.
# Configure a separate build with clang:
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -DIGLIC_FUZZ=ON -DIGLIC_BUILD_TESTS=OFF
# and run them with scripts/fuzz.sh. Seed inputs are in corpus/<target>/.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IGLIC_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# The libraries are instrumented for coverage and checked by AddressSanitizer and
# UndefinedBehaviorSanitizer, so a bug anywhere in reading or writing stops the fuzzer.
set(iglic_sanitizers address,undefined)
foreach(library iglic_core iglic_io)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
if(NOT IGLIC_SANITIZE)
  foreach(library iglic_core iglic_io)
    target_compile_options(${library} PRIVATE -fsanitize=${iglic_sanitizers}
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
    # Whatever links the instrumented libraries (iglic, the tests) needs the runtimes too.
    target_link_options(${library} INTERFACE -fsanitize=${iglic_sanitizers})
  endforeach()
endif()

function(iglic_add_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${iglic_sanitizers}
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${iglic_sanitizers})
  target_link_libraries(${name} PRIVATE iglic_io nlohmann_json::nlohmann_json iglic_warnings)
endfunction()

iglic_add_fuzz_target(fuzz_number_text fuzz_number_text.cc)
iglic_add_fuzz_target(fuzz_csv_reader fuzz_csv_reader.cc)
iglic_add_fuzz_target(fuzz_jsonl_reader fuzz_jsonl_reader.cc)
iglic_add_fuzz_target(fuzz_json_reader fuzz_json_reader.cc)
iglic_add_fuzz_target(fuzz_object_reader fuzz_object_reader.cc)
