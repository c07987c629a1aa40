#include "parse_vector.h"

#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::cli {

VecX parse_vector(const std::string& text, const std::string& what) {
  std::string t = text;
  for (char& c : t) {
    if (c == ',' || c == '[' || c == ']') c = ' ';
  }
  std::istringstream is(t);
  std::vector<double> values;
  std::string token;
  while (is >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    check(end && *end == '\0' && std::isfinite(v), what,
          "'" + token + "' is not a finite number (in \"" + text + "\")");
    values.push_back(v);
  }
  check(!values.empty(), what, "no numbers given");
  return Eigen::Map<VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace rhap::cli
