#include "rhap/core/error.h"

#include <cmath>
#include <sstream>

namespace rhap {

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void check_positive(double v, const std::string& where, const char* name) {
  check(std::isfinite(v) && v > 0.0, where,
        std::string(name) + " = " + format_number(v) + " must be finite and > 0");
}

void check_non_negative(double v, const std::string& where, const char* name) {
  check(std::isfinite(v) && v >= 0.0, where,
        std::string(name) + " = " + format_number(v) + " must be finite and >= 0");
}

}  // namespace rhap
