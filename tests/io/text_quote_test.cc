#include "iglic/io/text_quote.h"

#include <gtest/gtest.h>

#include <vector>

namespace iglic::io {
namespace {

// A byte's escape digits are two lowercase hexadecimal digits, leading zero kept.
TEST(AppendHexDigits, WritesTwoLowercaseDigits) {
  std::string out = "\\x";
  append_hex_digits(out, 0x0A);
  append_hex_digits(out, 0xFF);
  append_hex_digits(out, 0x00);
  EXPECT_EQ(out, "\\x0aff00");
}

// Control characters, and non-ASCII bytes of text that is not UTF-8, print as \xNN, so a
// quoted text stays one readable line.
TEST(QuoteForMessage, EscapesControlCharactersAndInvalidUtf8) {
  EXPECT_EQ(quote_for_message("a\nb\x7F"), "\"a\\x0ab\\x7f\"");
  EXPECT_EQ(quote_for_message("\xC3\xA9t\xC3\xA9"), "\"\xC3\xA9t\xC3\xA9\"");
  EXPECT_EQ(quote_for_message("\xFF\xC3\xA9"), "\"\\xff\\xc3\\xa9\"");
  EXPECT_EQ(quote_for_message("say \"hi\""), "\"say \\\"hi\\\"\"");
}

// A long text is cut to the limit on a whole character, and says so with "...".
TEST(QuoteForMessage, CutsLongTextOnAWholeCharacter) {
  EXPECT_EQ(quote_for_message("abcdef", 4), "\"abcd\"...");
  EXPECT_EQ(quote_for_message("ab\xC3\xA9z", 3), "\"ab\"...");
}

// A whole message prints on one line: control characters and the non-ASCII bytes of text
// that is not UTF-8 are escaped as quote_for_message escapes them, and nothing else is, so
// a value quoted inside it is left as quoted.
TEST(EscapeForMessage, EscapesOnlyWhatWouldBreakTheLine) {
  EXPECT_EQ(escape_for_message("cannot read a\nb.csv\r\t"), "cannot read a\\x0ab.csv\\x0d\\x09");
  EXPECT_EQ(escape_for_message("o.json:1 (three\nfingers): " + quote_for_message("a\nb")),
            "o.json:1 (three\\x0afingers): \"a\\x0ab\"");
  EXPECT_EQ(escape_for_message("90\xC2\xB0 \x7F"), "90\xC2\xB0 \\x7f");
  EXPECT_EQ(escape_for_message("x\xFF \xC2\xB0"), "x\\xff \\xc2\\xb0");
  EXPECT_EQ(escape_for_message("plain \"text\" \\ kept"), "plain \"text\" \\ kept");
}

// Names listed in a message are separated by a comma and a space, with nothing around.
TEST(JoinForMessage, SeparatesNamesByCommas) {
  const std::vector<std::string_view> names = {"psi1", "psi2", "ratio"};
  EXPECT_EQ(join_for_message(names), "psi1, psi2, ratio");
  EXPECT_EQ(join_for_message(std::span<const std::string_view>()), "");
}

}  // namespace
}  // namespace iglic::io
