#include "object_record_reader.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

constexpr std::string_view kObjectKeys = "name, polygon, cg, rest_on_edge, fingers";
constexpr std::string_view kFingerKeys = "edge, at, point, name, normal_deg";

bool is_finger_key(std::string_view key) {
  return key == "edge" || key == "at" || key == "point" || key == "name" || key == "normal_deg";
}

// An index as JSON writes it: a whole number from 0, exactly representable.
std::optional<std::size_t> as_index(const JsonScalar& scalar) {
  constexpr double kLargestExact = 9007199254740992.0;  // 2^53
  if (scalar.kind != JsonScalar::Kind::number || scalar.number < 0 ||
      scalar.number >= kLargestExact || std::floor(scalar.number) != scalar.number) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(scalar.number);
}

}  // namespace

std::string ObjectJsonReader::record_shape() const {
  return R"({"polygon": [[x, y], ...], "fingers": [...]})";
}

void ObjectJsonReader::begin_record(const JsonPosition& position) {
  object_.name.clear();
  object_.polygon.vertices.clear();
  object_.centre_of_gravity.reset();
  object_.rest_on_edge.reset();
  object_.fingers.clear();
  polygon_ = false;
  fingers_ = false;
  cg_ = {};
  error_place_.clear();
  error_requirement_.clear();
  record_position_ = position;
}

void ObjectJsonReader::refuse(const JsonPath& path, const JsonPosition& position,
                              std::string_view requirement) {
  fail(position.text() + ": " + path.text(), std::string(requirement));
}

void ObjectJsonReader::coordinate(PointInput& point, const JsonScalar& scalar,
                                  const JsonPath& path, const JsonPosition& position) {
  if (point.coordinates >= 2) return refuse(path.head(path.depth() - 1), position, "must be [x, y]");
  if (scalar.kind != JsonScalar::Kind::number) return refuse(path, position, "must be a finite number");
  (point.coordinates == 0 ? point.point.x : point.point.y) = scalar.number;
  ++point.coordinates;
}

void ObjectJsonReader::finish_point(const PointInput& point, const JsonPath& path,
                                    const JsonPosition& position) {
  if (point.coordinates != 2) refuse(path, position, "must be [x, y]");
}

void ObjectJsonReader::scalar(const JsonScalar& scalar, const JsonPath& path,
                              const JsonPosition& position) {
  const std::string_view key = path.step(0).key;
  if (path.depth() == 1) {
    if (key == "name") {
      if (scalar.kind != JsonScalar::Kind::string) return refuse(path, position, "must be a string");
      object_.name = scalar.text;
    } else if (key == "rest_on_edge") {
      const auto edge = as_index(scalar);
      if (!edge) return refuse(path, position, "must be an edge index, an integer from 0");
      object_.rest_on_edge = *edge;
    } else if (key == "polygon") {
      refuse(path, position, "must be an array of vertices [x, y]");
    } else if (key == "cg") {
      refuse(path, position, "must be [x, y]");
    } else if (key == "fingers") {
      refuse(path, position, "must be an array of fingers");
    } else {
      warn_about_unknown_key(key, kObjectKeys, position);
    }
    return;
  }
  if (key == "polygon") {
    if (path.depth() == 2) return refuse(path, position, "must be a vertex [x, y]");
    return coordinate(vertex_, scalar, path, position);
  }
  if (key == "cg") return coordinate(cg_, scalar, path, position);
  if (key == "fingers") {
    if (path.depth() == 2) return refuse(path, position, "must be a finger object");
    if (path.depth() == 3) return finger_scalar(scalar, path, position);
    return coordinate(finger_.point_input, scalar, path, position);
  }
}

void ObjectJsonReader::finger_scalar(const JsonScalar& scalar, const JsonPath& path,
                                     const JsonPosition& position) {
  const std::string_view key = path.step(2).key;
  if (key == "edge") {
    const auto edge = as_index(scalar);
    if (!edge) return refuse(path, position, "must be an edge index, an integer from 0");
    finger_.edge = true;
    finger_.edge_index = *edge;
  } else if (key == "at") {
    if (scalar.kind != JsonScalar::Kind::number) {
      return refuse(path, position, "must be a finite number");
    }
    finger_.at = true;
    finger_.at_value = scalar.number;
  } else if (key == "name") {
    if (scalar.kind != JsonScalar::Kind::string) return refuse(path, position, "must be a string");
    finger_.finger.name = scalar.text;
  } else if (key == "normal_deg") {
    if (scalar.kind != JsonScalar::Kind::number) {
      return refuse(path, position, "must be a finite number (degrees)");
    }
    // The input gives degrees; the core takes radians.
    finger_.finger.normal_angle = scalar.number * std::numbers::pi / 180.0;
  } else if (key == "point") {
    refuse(path, position, "must be [x, y]");
  } else {
    warn_about_unknown_key(key, kFingerKeys, position);
  }
}

JsonNext ObjectJsonReader::begin_container(JsonContainer container, const JsonPath& path,
                                           const JsonPosition& position) {
  const bool array = container == JsonContainer::array;
  const std::string_view key = path.step(0).key;
  const auto refuse_and_skip = [&](std::string_view requirement) {
    refuse(path, position, requirement);
    return JsonNext::skip;
  };
  if (path.depth() == 1) {
    if (key == "polygon") {
      if (!array) return refuse_and_skip("must be an array of vertices [x, y]");
      polygon_ = true;
      return JsonNext::read;
    }
    if (key == "cg") {
      if (!array) return refuse_and_skip("must be [x, y]");
      cg_ = {};
      return JsonNext::read;
    }
    if (key == "fingers") {
      if (!array) return refuse_and_skip("must be an array of fingers");
      fingers_ = true;
      return JsonNext::read;
    }
    if (key == "name") return refuse_and_skip("must be a string");
    if (key == "rest_on_edge") return refuse_and_skip("must be an edge index, an integer from 0");
    warn_about_unknown_key(key, kObjectKeys, position);
    return JsonNext::skip;
  }
  if (key == "polygon") {
    if (path.depth() > 2 || !array) return refuse_and_skip("must be a vertex [x, y]");
    vertex_ = {};
    return JsonNext::read;
  }
  if (key == "cg") return refuse_and_skip("must be a finite number");
  // Inside fingers.
  if (path.depth() == 2) {
    if (array) return refuse_and_skip("must be a finger object");
    finger_ = {};
    return JsonNext::read;
  }
  if (path.depth() == 3) {
    const std::string_view finger_key = path.step(2).key;
    if (finger_key == "point") {
      if (!array) return refuse_and_skip("must be [x, y]");
      finger_.point = true;
      finger_.point_input = {};
      return JsonNext::read;
    }
    if (is_finger_key(finger_key)) {
      return refuse_and_skip(finger_key == "name" ? "must be a string" : "must be a number");
    }
    warn_about_unknown_key(finger_key, kFingerKeys, position);
    return JsonNext::skip;
  }
  return refuse_and_skip("must be a finite number");
}

void ObjectJsonReader::end_container(JsonContainer, const JsonPath& path,
                                     const JsonPosition& position) {
  const std::string_view key = path.step(0).key;
  if (key == "polygon" && path.depth() == 2) {
    finish_point(vertex_, path, position);
    object_.polygon.vertices.push_back(vertex_.point);
  } else if (key == "cg" && path.depth() == 1) {
    finish_point(cg_, path, position);
    object_.centre_of_gravity = cg_.point;
  } else if (key == "fingers" && path.depth() == 2) {
    finish_finger(path, position);
  } else if (key == "fingers" && path.depth() == 3) {
    finish_point(finger_.point_input, path, position);
  }
}

void ObjectJsonReader::finish_finger(const JsonPath& path, const JsonPosition& position) {
  if (finger_.point && (finger_.edge || finger_.at)) {
    return refuse(path, position, "give either \"edge\" and \"at\" or \"point\", not both");
  }
  if (finger_.point) {
    finger_.finger.where = finger_.point_input.point;
  } else if (finger_.edge && finger_.at) {
    finger_.finger.where = EdgePosition{finger_.edge_index, finger_.at_value};
  } else if (finger_.edge || finger_.at) {
    return refuse(path, position, finger_.edge ? "missing at" : "missing edge");
  } else {
    return refuse(path, position, "missing \"edge\" and \"at\", or \"point\"");
  }
  object_.fingers.push_back(std::move(finger_.finger));
}

void ObjectJsonReader::end_record(const JsonPath& path, const JsonPosition&) {
  // Built in place: its memory is reused from record to record.
  place_.clear();
  record_position_.append_text(place_);
  path.append_text(place_.append(": "));
  if (!polygon_) fail(place_, "missing polygon");
  if (!fingers_ && fingers_required_) fail(place_, "missing fingers");
}

bool ObjectJsonReader::hand_over() {
  if (!error_place_.empty()) {
    // `<position>: <path> (<name>): <what is wrong>`, as the core's refusals are worded
    // (describe_object_error); a fault of the stream's carries its own place whole.
    RecordError error;
    error.message = error_place_;
    if (!error_requirement_.empty()) {
      if (!object_.name.empty()) error.message.append(" (").append(object_.name).append(")");
      error.message.append(": ").append(error_requirement_);
    }
    if (!object_.name.empty()) error.name = object_.name;
    return visitor_.on_record_error(error);
  }
  return visitor_.on_object(object_, place_);
}

bool ObjectJsonReader::hand_over_unreadable(std::string place, std::string problem) {
  RecordError error;
  error.message = std::move(place) + ": " + problem;
  return visitor_.on_record_error(error);
}

void ObjectJsonReader::warn_about_unknown_key(std::string_view key, std::string_view known,
                                              const JsonPosition& position) {
  warnings_.warn(key, position.text(),
                 "ignoring unknown key " + quote_for_message(key) + " (known: " +
                     std::string(known) + ")");
}

ReadOutcome read_objects(LineReader& reader, ObjectInputFormat format,
                         std::string_view source_name, ObjectVisitor& visitor,
                         FingersInInput fingers) {
  UnknownKeyWarnings warnings(
      [&visitor](std::string_view message) { visitor.on_warning(message); });
  ObjectJsonReader objects(visitor, warnings, fingers);
  if (format == ObjectInputFormat::jsonl) return read_json_lines(reader, source_name, objects);
  return read_json_records_or_record(reader, source_name, "objects", objects, warnings);
}

struct ObjectLineBlockReader::Parts {
  Parts(std::string_view source_name, ObjectVisitor& visitor)
      : warnings(UnknownKeyWarnings::undecided(
            [&visitor](UnknownKeyWarning warning) { visitor.on_undecided_warning(warning); })),
        objects(visitor, warnings), lines(source_name, objects) {}
  UnknownKeyWarnings warnings;
  ObjectJsonReader objects;
  JsonLineBlockReader lines;
};

ObjectLineBlockReader::ObjectLineBlockReader(std::string_view source_name,
                                             ObjectVisitor& visitor)
    : parts_(std::make_unique<Parts>(source_name, visitor)) {}

ObjectLineBlockReader::~ObjectLineBlockReader() = default;

bool ObjectLineBlockReader::read(const LineBlock& block) {
  parts_->warnings.forget();
  return parts_->lines.read(block);
}

std::optional<ObjectInputFormat> choose_object_input_format(
    std::string_view path, const std::optional<std::string>& named, std::string& why) {
  const std::optional<InputFormat> format =
      named ? input_format_from_name(*named) : input_format_from_path(path);
  if (format == InputFormat::json) return ObjectInputFormat::json;
  if (format == InputFormat::jsonl) return ObjectInputFormat::jsonl;
  if (named) {
    why = "unknown input format " + quote_for_message(*named) + " for objects (jsonl or json)";
  } else if (path == "-") {
    why = "cannot tell the format of standard input: give --input-format jsonl or json";
  } else {
    why = "cannot tell the format of " + std::string(path) +
          " from its extension (.jsonl, .ndjson, .json): give --input-format";
  }
  return std::nullopt;
}

std::string_view object_input_format_name(ObjectInputFormat format) {
  return format == ObjectInputFormat::json ? "json" : "jsonl";
}

std::string describe_object_error(std::string_view place, const ObjectDescription& object,
                                  const ObjectError& error) {
  std::string message(place);
  if (!object.name.empty()) message.append(" (").append(object.name).append(")");
  return message.append(": ").append(describe(error));
}

}  // namespace iglic::io
