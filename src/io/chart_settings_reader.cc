#include "chart_settings_reader.h"

#include <cmath>

#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

// What a setting must be, for a value of the wrong kind (`found`).
std::string must_be(const JsonPath& path, std::string_view found) {
  const std::string_view key = path.step(0).key;
  const std::string requirement = key == "title"   ? "a string"
                                  : key == "units" ? "\"rad\" or \"deg\""
                                                   : "an array of numbers";
  return path.text() + " must be " + requirement + ", not " + std::string(found);
}

}  // namespace

std::optional<std::string> ChartSettingsReader::scalar(const JsonScalar& scalar,
                                                       const JsonPath& path) {
  // Below a key only the numbers of "ratios" are read.
  if (path.depth() > 1) {
    if (scalar.kind != JsonScalar::Kind::number || !std::isfinite(scalar.number)) {
      return path.text() + " must be a finite number";
    }
    settings_.ratios->push_back(scalar.number);
    return std::nullopt;
  }
  const std::string_view key = path.last().key;
  if (key == "ratios") return must_be(path, "a single value");
  if (scalar.kind != JsonScalar::Kind::string) {
    if (key == "title" && scalar.kind == JsonScalar::Kind::null) return std::nullopt;
    return must_be(path, "a number or literal");
  }
  if (key == "title") {
    settings_.title = scalar.text;
    return std::nullopt;
  }
  if (scalar.text == "rad" || scalar.text == "deg") {
    settings_.degrees = scalar.text == "deg";
    return std::nullopt;
  }
  return must_be(path, quote_for_message(scalar.text));
}

std::optional<std::string> ChartSettingsReader::begin_container(JsonContainer container,
                                                                const JsonPath& path) {
  if (path.depth() > 1) return path.head(1).text() + " must be an array of numbers";
  if (path.last().key == "ratios" && container == JsonContainer::array) {
    settings_.ratios.emplace();
    return std::nullopt;
  }
  return must_be(path, container == JsonContainer::object ? "an object" : "an array");
}

}  // namespace iglic::io
