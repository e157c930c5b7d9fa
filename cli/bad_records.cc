#include "bad_records.h"

#include "messages.h"

namespace iglic::cli {

bool BadRecordPolicy::report(std::string_view message) {
  seen_ = true;
  sink_.flush();
  print_error(message);
  return keep_going_;
}

void BadRecordPolicy::warn(std::string_view message) {
  sink_.flush();
  print_warning(message);
}

}  // namespace iglic::cli
