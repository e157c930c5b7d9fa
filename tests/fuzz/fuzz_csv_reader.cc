// Fuzz target: the CSV reader (a header row, then one grasp per row), through io::read_grasps
// and all four result writers. See reader_fuzzing.h for the properties checked.

#include "reader_fuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return iglic::fuzzing::fuzz_reader(iglic::io::InputFormat::csv, data, size);
}
