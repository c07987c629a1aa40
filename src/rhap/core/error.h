#pragma once
// rhap::Error: bad input at a boundary (file, config, API argument). The message says what was
// wrong, where, and what is allowed. Internal invariants use assert() instead.
#include <stdexcept>
#include <string>

namespace rhap {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Throws rhap::Error(where + ": " + what) unless `ok`.
inline void check(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw Error(where + ": " + what);
}

// Shortest round-trip text of a number, for messages.
std::string format_number(double v);
// The shortest text that reads back as exactly v ("0.85", "1.5707963267948966", "inf").
std::string format_exact(double v);
std::string format_exact(float v);
// Parameter checks shared by the params structs' validate(): "<where>: <name> = <v> must be …".
void check_positive(double v, const std::string& where, const char* name);      // finite, > 0
void check_non_negative(double v, const std::string& where, const char* name);  // finite, >= 0

}  // namespace rhap
