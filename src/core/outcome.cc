#include "iglic/core/outcome.h"

#include <cassert>

namespace iglic {

std::string_view outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::slide: return "slide";
    case Outcome::jam: return "jam";
    case Outcome::break3: return "break3";
    case Outcome::break4: return "break4";
    case Outcome::break34: return "break34";
    case Outcome::break3or4: return "break3or4";
  }
  assert(false && "unknown Outcome");
  return "";
}

}  // namespace iglic
