#pragma once
// Text as the data formats write it: a CSV cell (RFC 4180) and a JSON string. Inline,
// because every row of every writer passes here.

#include <algorithm>
#include <string>
#include <string_view>

#include "iglic/io/text_quote.h"

namespace iglic::io {

// RFC 4180: a cell with a comma, quote or line break goes in quotes, quotes doubled.
inline void append_csv_text(std::string& out, std::string_view text) {
  // Not find_first_of, which calls memchr once per character: the outcome of every row
  // passes here.
  const auto needs_quotes = [](char c) { return c == ',' || c == '"' || c == '\r' || c == '\n'; };
  if (std::none_of(text.begin(), text.end(), needs_quotes)) {
    out.append(text);
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

// A JSON string. The readers only pass on valid UTF-8, so only quotes, backslashes and
// control characters need escapes; the runs between them are appended whole.
inline void append_json_string(std::string& out, std::string_view text) {
  const auto plain = [](char c) {
    return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
  };
  out += '"';
  auto run = text.begin();
  while (true) {
    const auto special = std::find_if_not(run, text.end(), plain);
    out.append(run, special);
    if (special == text.end()) break;
    const char c = *special;
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        out += "\\u00";
        append_hex_digits(out, static_cast<unsigned char>(c));
    }
    run = special + 1;
  }
  out += '"';
}

}  // namespace iglic::io
