#pragma once
// Text inside messages: user text quoted, so that an error about binary garbage or invalid
// UTF-8 still prints as one readable line, and lists of names.

#include <span>
#include <string>
#include <string_view>

namespace iglic::io {

/// True if `text` is well-formed UTF-8 (no overlong forms, surrogates or values past
/// U+10FFFF).
bool is_valid_utf8(std::string_view text);

/// `text` in double quotes, cut to `longest` bytes with "...", control characters and (in
/// text that is not valid UTF-8) every non-ASCII byte written as \xNN.
std::string quote_for_message(std::string_view text, std::size_t longest = 40);

/// A whole message as it can be printed on one line: control characters (a newline in a
/// file or object name, say) and, in text that is not valid UTF-8, every non-ASCII byte
/// written as \xNN, as quote_for_message writes them; all else, backslashes and quotes
/// included, as it is, so that text quote_for_message made is kept unchanged.
std::string escape_for_message(std::string_view text);

/// Names listed in a message, separated by commas: `psi1, psi2, ratio`.
std::string join_for_message(std::span<const std::string_view> names);

/// Appends the two lowercase hexadecimal digits of `byte` ("1f" for 0x1F), the tail of the
/// escapes \xNN in messages and \u00NN in JSON strings.
void append_hex_digits(std::string& out, unsigned char byte);

}  // namespace iglic::io
