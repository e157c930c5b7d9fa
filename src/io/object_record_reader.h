#pragma once
// What makes an object out of a JSON record: {"name": ..., "polygon": [[x, y], ...],
// "cg": [x, y], "rest_on_edge": ..., "fingers": [{"edge": ..., "at": ...} or
// {"point": [x, y]}, with "name" and "normal_deg"]}, each value checked for its type as it
// comes, and the record's shape at the end.

#include <cstddef>
#include <string>
#include <string_view>

#include "json_stream.h"
#include "iglic/core/object.h"
#include "iglic/io/object_reader.h"

namespace iglic::io {

/// Reads objects from JSON events and hands each to an ObjectVisitor.
class ObjectJsonReader final : public JsonRecordReader {
 public:
  ObjectJsonReader(ObjectVisitor& visitor, UnknownKeyWarnings& warnings,
                   FingersInInput fingers = FingersInInput::required)
      : visitor_(visitor), warnings_(warnings), fingers_required_(fingers == FingersInInput::required) {}

  std::string_view record_name() const override { return "planar object"; }
  std::string record_shape() const override;
  void begin_record(const JsonPosition& position) override;
  void scalar(const JsonScalar& scalar, const JsonPath& path,
              const JsonPosition& position) override;
  JsonNext begin_container(JsonContainer container, const JsonPath& path,
                           const JsonPosition& position) override;
  void end_container(JsonContainer container, const JsonPath& path,
                     const JsonPosition& position) override;
  void fault(std::string place, std::string problem) override {
    fail(std::move(place) + ": " + problem, {});
  }
  void end_record(const JsonPath& path, const JsonPosition& position) override;
  bool hand_over() override;
  bool hand_over_unreadable(std::string place, std::string problem) override;

 private:
  // A point as its coordinates come in: [x, y].
  struct PointInput {
    PlanarPoint point{};
    std::size_t coordinates{};
  };

  // The finger being read and which of its keys have come.
  struct FingerInput {
    FingerDescription finger{};
    bool edge{};
    bool at{};
    bool point{};
    std::size_t edge_index{};
    double at_value{};
    PointInput point_input{};
  };

  // The record's first error: its place (position and path) and what is wrong, kept apart
  // so that the object's name, which may come later in the record, can go between them.
  void fail(std::string place, std::string requirement) {
    if (!error_place_.empty()) return;
    error_place_ = std::move(place);
    error_requirement_ = std::move(requirement);
  }
  // Makes the record bad for the value at `path`: `<position>: <path>: <requirement>`.
  void refuse(const JsonPath& path, const JsonPosition& position, std::string_view requirement);
  // The next coordinate of `point`, refused where it is not a number or one too many.
  void coordinate(PointInput& point, const JsonScalar& scalar, const JsonPath& path,
                  const JsonPosition& position);
  void finish_point(const PointInput& point, const JsonPath& path, const JsonPosition& position);
  void finger_scalar(const JsonScalar& scalar, const JsonPath& path,
                     const JsonPosition& position);
  void finish_finger(const JsonPath& path, const JsonPosition& position);
  void warn_about_unknown_key(std::string_view key, std::string_view known,
                              const JsonPosition& position);

  ObjectVisitor& visitor_;
  UnknownKeyWarnings& warnings_;
  ObjectDescription object_{};
  bool polygon_{};
  bool fingers_{};
  bool fingers_required_{true};
  PointInput vertex_{};
  PointInput cg_{};
  FingerInput finger_{};
  JsonPosition record_position_{};
  std::string place_{};
  std::string error_place_{};
  std::string error_requirement_{};
};

}  // namespace iglic::io
