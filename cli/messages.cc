#include "messages.h"

#include <iostream>

namespace iglic::cli {

void print_error(std::string_view message) { std::cerr << "iglic: " << message << '\n'; }

void print_warning(std::string_view message) {
  std::cerr << "iglic: warning: " << message << '\n';
}

}  // namespace iglic::cli
