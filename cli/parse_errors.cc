#include "parse_errors.h"

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "iglic/io/text_quote.h"
#include "option_checks.h"

namespace iglic::cli {
namespace {

// The subcommand being parsed when the error came, or the top-level app before one.
const CLI::App& innermost_parsed(const CLI::App& app) {
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  return parsed.empty() ? app : innermost_parsed(*parsed.back());
}

// "iglic classify" for a subcommand, "iglic" for the top-level app.
std::string command_name(const CLI::App& app, const CLI::App& top) {
  return &app == &top ? std::string(top.get_name()) : top.get_name() + " " + app.get_name();
}

std::string help_hint(const CLI::App& app, const CLI::App& top) {
  return "see " + command_name(app, top) + " --help";
}

// The option of `app` an error's text is about: CLI11 starts such texts with the
// option's name ("--width: ...").
const CLI::Option* option_named_in(const CLI::App& app, std::string_view text) {
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_name();
    if (!name.empty() && text.substr(0, name.size()) == name &&
        (text.size() == name.size() || text[name.size()] == ':' || text[name.size()] == ' ')) {
      return option;
    }
  }
  return nullptr;
}

// The hidden positional of collect_unexpected_arguments.
constexpr const char* kUnexpectedArguments = "UNEXPECTED";

// An argument that `app` could not place, as the user wrote it.
struct Unplaced {
  std::string argument{};
  bool operand{false};  ///< After "--": never an option, whatever its first character.
};

// The first argument `app` could not place: a subcommand's "--", which ends its options,
// is kept by CLI11 among them, and what follows it is an operand. Before the subcommand
// "--" means nothing (CLI11 would take the subcommand after it only halfway), so there it
// is the argument not understood.
std::optional<Unplaced> first_unplaced(const CLI::App& app) {
  bool after_separator = false;
  for (const std::string& argument : app.remaining()) {
    if (argument == "--" && !after_separator && app.get_parent() != nullptr) {
      after_separator = true;
      continue;
    }
    return Unplaced{argument, after_separator};
  }
  if (const CLI::Option* unexpected = app.get_option_no_throw(kUnexpectedArguments);
      unexpected != nullptr && unexpected->count() > 0) {
    return Unplaced{unexpected->results().front(), true};
  }
  return std::nullopt;
}

std::string subcommand_list(const CLI::App& top) {
  std::vector<std::string> names;
  for (const CLI::App* subcommand : top.get_subcommands({})) {
    names.push_back(subcommand->get_name());
  }
  return choice_text(names);
}

std::string unplaced_argument(const Unplaced& unplaced, const CLI::App& app,
                              const CLI::App& top) {
  const std::string& argument = unplaced.argument;
  const bool option = !unplaced.operand && argument.size() > 1 && argument.front() == '-';
  if (&app == &top && argument == "--") {
    return "unexpected argument \"--\" before the subcommand; see iglic --help";
  }
  if (&app == &top && !option) {
    return "unknown subcommand " + io::quote_for_message(argument) + " (" + subcommand_list(top) +
           "); see iglic --help";
  }
  const std::string where = &app == &top ? "" : app.get_name() + ": ";
  return where + (option ? "unknown option " : "unexpected argument ") +
         io::quote_for_message(argument) + "; " + help_hint(app, top);
}

std::string missing_required(const CLI::App& app, const CLI::App& top) {
  if (&app == &top) {
    return "a subcommand is required: " + subcommand_list(top) + "; see iglic --help";
  }
  std::string missing;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_required() && option->count() == 0) {
      missing = option->get_name(true);
      break;
    }
  }
  return app.get_name() + ": " + (missing.empty() ? "an argument" : missing) + " is missing; " +
         help_hint(app, top);
}

// A message of CLI11's own, lower-cased at its start as ours are.
std::string as_ours(std::string text) {
  if (!text.empty() && text.front() >= 'A' && text.front() <= 'Z') {
    text.front() = static_cast<char>(text.front() - 'A' + 'a');
  }
  return text;
}

// CLI11's help without a trace of a hidden positional: CLI11 writes it in the usage line
// as "[...]", and ends the groups of options with a blank line for its group "".
class VisiblePositionalsFormatter : public CLI::Formatter {
 public:
  // CLI::Formatter::make_help, with the groups' last blank line taken off.
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override {
    std::string groups = make_groups(app, mode);
    if (groups.size() >= 2 && groups.compare(groups.size() - 2, 2, "\n\n") == 0) {
      groups.pop_back();
    }
    return make_description(app) + make_usage(app, name) + make_positionals(app) + groups +
           make_subcommands(app, mode) + "\n" + make_footer(app);
  }

  std::string make_usage(const CLI::App* app, std::string name) const override {
    std::string usage = "Usage: " + name;
    if (!app->get_options([](const CLI::Option* option) { return option->nonpositional(); })
             .empty()) {
      usage += " [OPTIONS]";
    }
    for (const CLI::Option* positional : app->get_options([](const CLI::Option* option) {
           return option->get_positional() && !option->get_group().empty();
         })) {
      usage += " " + make_option_usage(positional);
    }
    return usage + "\n";
  }
};

}  // namespace

void collect_unexpected_arguments(CLI::App& command) {
  // At least one item, so that CLI11 counts it as a positional still to fill: it then keeps
  // "--" and what follows in this command. Without a group it is left out of --help.
  command.add_option(kUnexpectedArguments)
      ->expected(1, CLI::detail::expected_max_vector_size)
      ->allow_extra_args(true)
      ->group("");
  command.formatter(std::make_shared<VisiblePositionalsFormatter>());
}

void refuse_unexpected_arguments(const CLI::App& app) {
  for (const CLI::App* subcommand : app.get_subcommands()) {
    const CLI::Option* unexpected = subcommand->get_option_no_throw(kUnexpectedArguments);
    if (unexpected != nullptr && unexpected->count() > 0) {
      throw CLI::ExtrasError(subcommand->get_name(), unexpected->results());
    }
  }
}

std::string describe_parse_error(const CLI::App* app, const CLI::Error& error) {
  const CLI::App& top = *app;
  const CLI::App& parsed = innermost_parsed(top);
  const std::string text = error.what();
  std::string message;
  if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr) {
    // CLI11 checks what is required before what is left over: it says a subcommand is
    // required where the argument it stopped at was an unknown subcommand or option, and a
    // positional is missing where an unknown option came first ("iglic plot --bogus").
    // What was not understood is named first, in the order it was written.
    if (const std::optional<Unplaced> unplaced = first_unplaced(top)) {
      message = unplaced_argument(*unplaced, top, top);
    } else if (const std::optional<Unplaced> in_subcommand = first_unplaced(parsed)) {
      message = unplaced_argument(*in_subcommand, parsed, top);
    } else {
      message = missing_required(parsed, top);
    }
  } else if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    const std::optional<Unplaced> in_subcommand = first_unplaced(parsed);
    const CLI::App& holder = in_subcommand ? parsed : top;
    message = unplaced_argument(in_subcommand ? *in_subcommand
                                              : first_unplaced(top).value_or(Unplaced{}),
                                holder, top);
  } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
    const CLI::Option* option = option_named_in(parsed, text);
    if (option == nullptr) {
      message = as_ours(text);
    } else if (option->count() > 1) {
      message = option->get_name() + " is given more than once; " + help_hint(parsed, top);
    } else {
      message = option->get_name() + " needs a value (" + option->get_type_name() + "); " +
                help_hint(parsed, top);
    }
  } else if (dynamic_cast<const CLI::ConversionError*>(&error) != nullptr) {
    // Options with values are checked before conversion (option_checks.h): what is left
    // is a value given to a flag, "--degrees=maybe".
    const CLI::Option* flag = nullptr;
    for (const CLI::Option* option : parsed.get_options()) {
      if (option->get_items_expected_max() == 0 && text.find(option->get_name() + " =") != std::string::npos) {
        flag = option;
      }
    }
    message = flag != nullptr
                  ? flag->get_name() + " is a flag: it takes no value; " + help_hint(parsed, top)
                  : as_ours(text);
  } else {
    // Validation errors read "--width: " and our validator's words (option_checks.h).
    message = as_ours(text);
  }
  return "iglic: " + io::escape_for_message(message) + "\n";
}

}  // namespace iglic::cli
