#include "object_io_options.h"

#include "messages.h"
#include "option_checks.h"

namespace iglic::cli {

void add_object_io_options(CLI::App& command, std::optional<std::string>& input_format,
                           std::optional<std::string>& format, std::optional<std::string>& output) {
  command.add_option("--input-format", input_format,
                     "json or jsonl: the input's format, where its extension does not tell")
      ->check(one_of({"json", "jsonl"}))
      ->type_name("FORMAT");
  command.add_option("-f,--format", format,
                     "text, csv, jsonl or json: the output format (default: the input's, json "
                     "or jsonl)")
      ->check(one_of({"text", "csv", "jsonl", "json"}))
      ->type_name("FORMAT");
  command.add_option("-o,--output", output,
                     "Write to FILE, replacing it only when the run completes (default: "
                     "standard output)")
      ->type_name("FILE");
}

std::optional<ObjectRunFormats> object_run_formats(const std::string& input,
                                                   const std::optional<std::string>& input_format,
                                                   const std::optional<std::string>& format) {
  std::string why;
  const std::optional<io::ObjectInputFormat> read =
      io::choose_object_input_format(input, input_format, why);
  if (!read) {
    print_error(why);
    return std::nullopt;
  }
  ObjectRunFormats formats;
  formats.input = *read;
  formats.output = format ? *io::output_format_from_name(*format)
                          : (*read == io::ObjectInputFormat::json ? io::OutputFormat::json
                                                                  : io::OutputFormat::jsonl);
  return formats;
}

}  // namespace iglic::cli
