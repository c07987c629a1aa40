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

}  // namespace rhap
