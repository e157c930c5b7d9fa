#pragma once
// The chart settings a JSON document may carry beside its grasps: "title" (a string or
// null), "ratios" (the curve family, an array of finite numbers) and "units" ("rad" or
// "deg").

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "json_stream.h"
#include "iglic/io/grasp_reader.h"

namespace iglic::io {

class ChartSettingsReader final : public JsonSettingsReader {
 public:
  std::span<const std::string_view> keys() const override { return kKeys; }
  std::optional<std::string> scalar(const JsonScalar& scalar, const JsonPath& path) override;
  std::optional<std::string> begin_container(JsonContainer container,
                                             const JsonPath& path) override;

  /// What the document set, once it has been read.
  ChartSettings& settings() { return settings_; }

 private:
  static constexpr std::array<std::string_view, 3> kKeys = {"title", "ratios", "units"};

  ChartSettings settings_{};
};

}  // namespace iglic::io
