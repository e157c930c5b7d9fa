// Fuzz target: the JSON Lines reader (one grasp object per line), through io::read_grasps
// and all four result writers. See reader_fuzzing.h for the properties checked.

#include "reader_fuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return iglic::fuzzing::fuzz_reader(iglic::io::InputFormat::jsonl, data, size);
}
