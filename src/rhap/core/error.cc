#include "rhap/core/error.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace rhap {

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

namespace {

template <class T>
std::string shortest(T v) {
  char buf[64];  // to_chars writes inf, -inf and nan as such
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string format_exact(double v) { return shortest(v); }
std::string format_exact(float v) { return shortest(v); }

void check_positive(double v, const std::string& where, const char* name) {
  check(std::isfinite(v) && v > 0.0, where,
        std::string(name) + " = " + format_number(v) + " must be finite and > 0");
}

void check_non_negative(double v, const std::string& where, const char* name) {
  check(std::isfinite(v) && v >= 0.0, where,
        std::string(name) + " = " + format_number(v) + " must be finite and >= 0");
}

}  // namespace rhap
