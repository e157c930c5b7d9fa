#include <unistd.h>

#include <array>
#include <string>
#include <string_view>

#include "iglic/io/object_reader.h"

namespace iglic::io {
namespace {

// The keys that only objects have, and those that only grasps (or a grasps document) have.
bool is_object_key(std::string_view key) {
  return key == "objects" || key == "polygon" || key == "fingers" || key == "cg" ||
         key == "rest_on_edge";
}
bool is_grasp_key(std::string_view key) {
  return key == "grasps" || key == "psi1" || key == "psi2" || key == "ratio" ||
         key == "tg_ratio" || key == "title" || key == "ratios" || key == "units";
}

// A scanner over the first bytes of an input, enough to read the first object's keys.
class KeyScanner {
 public:
  explicit KeyScanner(std::string_view text) : text_(text) {}

  // What the first object's keys say, in order, until one tells.
  std::optional<bool> objects() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") at_ = 3;
    if (!take('{')) return std::nullopt;
    while (true) {
      std::string key;
      if (!string(key) || !take(':')) return std::nullopt;
      if (is_object_key(key)) return true;
      if (is_grasp_key(key)) return false;
      if (!skip_value() || !take(',')) return std::nullopt;
    }
  }

 private:
  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' ||
                                  text_[at_] == '\n' || text_[at_] == '\r')) {
      ++at_;
    }
  }
  bool take(char c) {
    skip_space();
    if (at_ >= text_.size() || text_[at_] != c) return false;
    ++at_;
    return true;
  }
  bool string(std::string& out) {
    if (!take('"')) return false;
    while (at_ < text_.size() && text_[at_] != '"') {
      if (text_[at_] == '\\') ++at_;
      if (at_ < text_.size()) out += text_[at_++];
    }
    return at_++ < text_.size();
  }
  // Passes over one value, brackets and strings counted.
  bool skip_value() {
    skip_space();
    std::size_t depth = 0;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '"') {
        std::string ignored;
        if (!string(ignored)) return false;
      } else if (c == '[' || c == '{') {
        ++depth;
        ++at_;
      } else if (c == ']' || c == '}') {
        if (depth == 0) return true;
        --depth;
        ++at_;
      } else if (c == ',' && depth == 0) {
        return true;
      } else {
        ++at_;
      }
    }
    return false;
  }

  std::string_view text_;
  std::size_t at_{0};
};

}  // namespace

bool input_holds_objects(int fd) {
  // pread leaves the offset where it is, so the reader still starts at the beginning; a
  // pipe cannot be read that way and is taken for grasps.
  constexpr std::size_t kLook = 1 << 16;
  std::string text(kLook, '\0');
  const ssize_t count = ::pread(fd, text.data(), kLook, 0);
  if (count <= 0) return false;
  text.resize(static_cast<std::size_t>(count));
  return KeyScanner(text).objects().value_or(false);
}

}  // namespace iglic::io
