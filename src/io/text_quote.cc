#include "iglic/io/text_quote.h"

#include <array>

namespace iglic::io {

bool is_valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    char32_t code = 0;
    if ((byte & 0xE0) == 0xC0) {
      length = 2;
      code = byte & 0x1F;
    } else if ((byte & 0xF0) == 0xE0) {
      length = 3;
      code = byte & 0x0F;
    } else if ((byte & 0xF8) == 0xF0) {
      length = 4;
      code = byte & 0x07;
    } else {
      return false;
    }
    if (i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto continuation = static_cast<unsigned char>(text[i + k]);
      if ((continuation & 0xC0) != 0x80) return false;
      code = (code << 6) | (continuation & 0x3F);
    }
    constexpr std::array<char32_t, 5> kSmallest = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += length;
  }
  return true;
}

std::string quote_for_message(std::string_view text, std::size_t longest) {
  const bool cut = text.size() > longest;
  if (cut) text = text.substr(0, longest);
  // A cut may split a multi-byte character; judge validity on whole characters only.
  std::string_view judged = text;
  while (cut && !judged.empty() && (static_cast<unsigned char>(judged.back()) & 0xC0) == 0x80) {
    judged.remove_suffix(1);
  }
  if (cut && !judged.empty() && static_cast<unsigned char>(judged.back()) >= 0xC0) {
    judged.remove_suffix(1);
  }
  const bool keep_non_ascii = is_valid_utf8(judged);
  if (cut && keep_non_ascii) text = judged;
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F || (byte >= 0x80 && !keep_non_ascii)) {
      quoted += "\\x";
      append_hex_digits(quoted, byte);
    } else if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else {
      quoted += c;
    }
  }
  quoted += cut ? "\"..." : "\"";
  return quoted;
}

std::string escape_for_message(std::string_view text) {
  const bool keep_non_ascii = is_valid_utf8(text);
  const auto plain = [keep_non_ascii](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte >= 0x20 && byte != 0x7F && (byte < 0x80 || keep_non_ascii);
  };
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    if (plain(c)) {
      escaped += c;
    } else {
      escaped += "\\x";
      append_hex_digits(escaped, static_cast<unsigned char>(c));
    }
  }
  return escaped;
}

std::string join_for_message(std::span<const std::string_view> names) {
  std::string joined;
  for (const std::string_view name : names) {
    if (!joined.empty()) joined.append(", ");
    joined.append(name);
  }
  return joined;
}

void append_hex_digits(std::string& out, unsigned char byte) {
  constexpr std::string_view kHex = "0123456789abcdef";
  out += kHex[byte >> 4];
  out += kHex[byte & 0xF];
}

}  // namespace iglic::io
