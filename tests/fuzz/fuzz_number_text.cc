// Fuzz target: the number and angle syntax of io/number_text.h.
//
// Properties checked beyond "no crash, no sanitizer report": a parsed value is finite,
// every refusal can be described in one line, and every finite double printed by
// append_number reads back as the same double (the round trip the writers promise).

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "iglic/core/number_format.h"
#include "iglic/io/number_text.h"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

void check(std::string_view text, bool angle) {
  using iglic::io::NumberTextError;
  const iglic::io::ParsedNumber parsed =
      angle ? iglic::io::parse_angle(text) : iglic::io::parse_number(text);
  if (parsed.error != NumberTextError::none) {
    const std::string message = iglic::io::describe_number_error(text, parsed.error, angle);
    require(!message.empty() && message.find('\n') == std::string::npos);
    return;
  }
  require(std::isfinite(parsed.value));
  std::string printed;
  iglic::append_number(printed, parsed.value);
  const iglic::io::ParsedNumber again = iglic::io::parse_number(printed);
  require(again.error == NumberTextError::none);
  require(std::memcmp(&again.value, &parsed.value, sizeof(double)) == 0);
  std::string rounded;
  iglic::append_rounded_number(rounded, parsed.value, 7);
  require(!rounded.empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, true);
  check(text, false);
  // Any eight bytes as a double: every finite one must survive the round trip.
  if (size >= sizeof(double)) {
    double value = 0.0;
    std::memcpy(&value, data, sizeof(double));
    if (std::isfinite(value)) {
      std::string printed;
      iglic::append_number(printed, value);
      const iglic::io::ParsedNumber again = iglic::io::parse_number(printed);
      require(again.error == iglic::io::NumberTextError::none);
      require(std::memcmp(&again.value, &value, sizeof(double)) == 0);
    }
  }
  return 0;
}
