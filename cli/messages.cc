#include "messages.h"

#include <iostream>

#include "iglic/io/streams.h"

namespace iglic::cli {

void print_error(std::string_view message) { std::cerr << "iglic: " << message << '\n'; }

void print_warning(std::string_view message) {
  std::cerr << "iglic: warning: " << message << '\n';
}

std::optional<ExitStatus> refuse_directory_input(const std::string& path) {
  const std::optional<std::string> error = io::directory_input_error(path);
  if (!error) return std::nullopt;
  print_error(*error);
  return kFileError;
}

std::optional<ExitStatus> report_read_failure(const io::ReadOutcome& outcome) {
  switch (outcome.kind) {
    case io::ReadOutcome::Kind::finished:
    case io::ReadOutcome::Kind::stopped:
      return std::nullopt;
    case io::ReadOutcome::Kind::invalid:
      print_error(outcome.message);
      return kBadInputData;
    case io::ReadOutcome::Kind::unreadable:
      print_error(outcome.message);
      return kFileError;
  }
  return std::nullopt;
}

}  // namespace iglic::cli
