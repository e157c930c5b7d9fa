#include "option_checks.h"

#include <charconv>
#include <utility>

#include "iglic/core/number_format.h"
#include "iglic/io/number_text.h"
#include "iglic/io/text_quote.h"

namespace iglic::cli {

std::string list_text(const std::vector<std::string>& items, std::string_view last_joint) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) {
      if (i + 1 == items.size()) {
        text.append(" ").append(last_joint).append(" ");
      } else {
        text.append(", ");
      }
    }
    text += items[i];
  }
  return text;
}

std::string choice_text(const std::vector<std::string>& choices) {
  return list_text(choices, "or");
}

std::string range_text(double smallest, double largest) {
  return rounded_number(smallest, 7) + " to " + rounded_number(largest, 7);
}

CLI::Validator one_of(std::vector<std::string> choices) {
  return CLI::Validator(
      [choices = std::move(choices)](std::string& text) -> std::string {
        for (const std::string& choice : choices) {
          if (text == choice) return {};
        }
        return io::quote_for_message(text) + " is not one of " + choice_text(choices);
      },
      "");
}

CLI::Validator number_from(double smallest, double largest) {
  return CLI::Validator(
      [smallest, largest](std::string& text) -> std::string {
        const io::ParsedNumber parsed = io::parse_number(text);
        if (parsed.error != io::NumberTextError::none) {
          return io::describe_number_error(text, parsed.error, false);
        }
        if (!(parsed.value >= smallest && parsed.value <= largest)) {
          return text + " must be from " +
                 range_text(smallest, largest);
        }
        // CLI11 converts what we leave here: the number as iglic read it.
        text.clear();
        append_number(text, parsed.value);
        return {};
      },
      "");
}

CLI::Validator any_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const io::ParsedNumber parsed = io::parse_number(text);
        if (parsed.error != io::NumberTextError::none) {
          return io::describe_number_error(text, parsed.error, false);
        }
        text.clear();
        append_number(text, parsed.value);
        return {};
      },
      "");
}

CLI::Validator whole_number_from(std::size_t smallest, std::size_t largest) {
  return CLI::Validator(
      [smallest, largest](std::string& text) -> std::string {
        std::size_t value = 0;
        const char* end = text.data() + text.size();
        const auto [rest, error] = std::from_chars(text.data(), end, value);
        const std::string range = std::to_string(smallest) + " to " + std::to_string(largest);
        if (text.empty() || error != std::errc() || rest != end) {
          return io::quote_for_message(text) + " is not a whole number (" + range + ")";
        }
        if (value < smallest || value > largest) return text + " must be from " + range;
        return {};
      },
      "");
}

}  // namespace iglic::cli
