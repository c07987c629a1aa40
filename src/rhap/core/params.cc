#include "rhap/core/params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace rhap {

double parse_param_number(const std::string& text, const std::string& where) {
  // Infinity is a setting some fields document ("inf: unweighted", "∞ turns it off"); each
  // params struct's validate() says where it is allowed. NaN never is.
  if (text == "inf" || text == "+inf" || text == ".inf" || text == "+.inf")
    return std::numeric_limits<double>::infinity();
  if (text == "-inf" || text == "-.inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  check(!text.empty() && end && *end == '\0' && std::isfinite(v), where,
        "'" + text + "' is not a number (a finite one, or inf / -inf)");
  return v;
}

int parse_param_int(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  check(!text.empty() && end && *end == '\0' && v >= -2147483647L && v <= 2147483647L, where,
        "'" + text + "' is not an integer");
  return static_cast<int>(v);
}

int64_t parse_param_int64(const std::string& text, const std::string& where) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  check(!text.empty() && end && *end == '\0' && errno != ERANGE, where,
        "'" + text + "' is not an integer");
  return static_cast<int64_t>(v);
}

uint64_t parse_param_uint64(const std::string& text, const std::string& where) {
  char* end = nullptr;
  errno = 0;
  // strtoull would read "-1" as 2⁶⁴ − 1: only digits are taken.
  const bool digits = !text.empty() && text.front() >= '0' && text.front() <= '9';
  const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
  check(digits && end && *end == '\0' && errno != ERANGE, where,
        "'" + text + "' is not an integer >= 0");
  return static_cast<uint64_t>(v);
}

float parse_param_float(const std::string& text, const std::string& where) {
  const double v = parse_param_number(text, where);
  check(!std::isfinite(v) || std::abs(v) <= std::numeric_limits<float>::max(), where,
        "'" + text + "' is outside the range of a float");
  return static_cast<float>(v);
}

bool parse_param_bool(const std::string& text, const std::string& where) {
  if (text == "true") return true;
  if (text == "false") return false;
  throw Error(where + ": '" + text + "' is not true or false");
}

std::vector<double> parse_param_list(const std::string& text, const std::string& where) {
  std::string t = text;
  check(t.size() >= 2 && t.front() == '[' && t.back() == ']', where,
        "'" + text + "' is not a list of numbers [a, b, …]");
  t = t.substr(1, t.size() - 2);
  std::vector<double> out;
  std::stringstream in(t);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty() && out.empty() && in.eof()) break;  // "[]"
    out.push_back(parse_param_number(item, where));
  }
  return out;
}

namespace {

// The items of "[a, b, …]", trimmed ("[]" and "[ ]" have none); rhap::Error naming `where`
// unless the brackets are there and no item is empty.
std::vector<std::string> list_items(const std::string& text, const std::string& where,
                                    const char* what) {
  const std::string refused = "'" + text + "' is not a list of " + what + " [a, b, …]";
  check(text.size() >= 2 && text.front() == '[' && text.back() == ']', where, refused);
  std::vector<std::string> out;
  std::stringstream in(text.substr(1, text.size() - 2));
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty() && out.empty() && in.eof()) break;  // "[ ]"
    check(!item.empty(), where, refused);
    out.push_back(item);
  }
  return out;
}

}  // namespace

std::vector<int> parse_param_int_list(const std::string& text, const std::string& where) {
  std::vector<int> out;
  for (const std::string& item : list_items(text, where, "integers"))
    out.push_back(parse_param_int(item, where));
  return out;
}

std::vector<std::string> parse_param_name_list(const std::string& text, const std::string& where) {
  return list_items(text, where, "names");
}

std::string format_param_list(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_exact(v[i]);
  return s + "]";
}

std::string format_param_list(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::string format_param_name_list(const std::vector<std::string>& names) {
  std::string s = "[";
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s + "]";
}

void ParamReader::finish() const {
  for (const ParamTree::Entry& e : tree_.entries) {
    bool known = false;
    for (const std::string& a : allowed_) known |= a == e.key;
    if (known) continue;
    std::string list;
    for (const std::string& a : allowed_) list += (list.empty() ? "" : ", ") + a;
    throw Error(where_ + ": unknown key '" + e.key + "'; allowed: " + list);
  }
}

}  // namespace rhap
