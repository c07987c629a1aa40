#include "shard_option.h"

#include <cctype>

#include "rhap/core/error.h"

namespace rhap::cli {
namespace {

// A non-negative decimal integer (digits only, at most 9 of them), or -1.
int parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stoi(s);
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  check(slash != std::string::npos, "--shard", "'" + text + "' must be k/N, e.g. 0/4");
  const int k = parse_count(text.substr(0, slash)), n = parse_count(text.substr(slash + 1));
  check(k >= 0 && n >= 1 && k < n, "--shard", "'" + text + "' must be k/N with 0 <= k < N");
  return {k, n};
}

}  // namespace rhap::cli
