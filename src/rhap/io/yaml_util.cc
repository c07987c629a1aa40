#include "rhap/io/yaml_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rhap/core/error.h"

namespace rhap::io {

YAML::Node YamlReader::load_file(const std::string& path) {
  std::error_code ec;  // e.g. a name longer than the system allows
  if (!std::filesystem::exists(path, ec)) {
    throw Error(path + (ec ? ": cannot be looked up (" + ec.message() + ")" : ": file not found"));
  }
  // yaml-cpp would read a folder as a stream and fail with std::ios_base::failure.
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a YAML file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": malformed YAML: " + e.what());
  }
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  const std::string p = path(key);
  throw Error(file_ + ": " + (p.empty() ? "" : p + ": ") + what);
}

void YamlReader::check_keys(const YAML::Node& node,
                            std::initializer_list<const char*> allowed) const {
  // A missing section (`benchmark:` without `setup:`) is an invalid node, on which even IsMap()
  // throws.
  if (!node.IsDefined()) fail("", "missing; expected a map of keys");
  if (!node.IsMap()) fail("", "expected a map of keys");
  std::vector<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail("", "keys must be plain names (a complex key '? …' is not)");
    const std::string key = kv.first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) fail(key, "appears twice");
    seen.push_back(key);
    bool ok = false;
    for (const char* a : allowed) ok |= key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(key, "unknown key; allowed keys here: " + list);
    }
  }
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  const YAML::Node v = node[key];
  if (!v) fail(key, "missing required key");
  double d = 0.0;
  try {
    d = v.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number");
  }
  if (!std::isfinite(d)) fail(key, "must be finite");
  return d;
}

double YamlReader::number_or(const YAML::Node& node, const std::string& key,
                             double fallback) const {
  return node[key] ? number(node, key) : fallback;
}

int64_t YamlReader::integer(const YAML::Node& node, const std::string& key) const {
  const double d = number(node, key);
  if (d != std::floor(d)) fail(key, "expected an integer");
  return static_cast<int64_t>(d);
}

std::string YamlReader::text(const YAML::Node& node, const std::string& key) const {
  const YAML::Node v = node[key];
  if (!v) fail(key, "missing required key");
  if (!v.IsScalar()) fail(key, "expected a string");
  return v.as<std::string>();
}

VecX YamlReader::vector(const YAML::Node& node, const std::string& key, int size) const {
  const YAML::Node v = node[key];
  if (!v) fail(key, "missing required key");
  const std::string want =
      size > 0 ? "a list of " + std::to_string(size) + " numbers" : "a list of numbers";
  if (!v.IsSequence() || v.size() == 0 || (size > 0 && static_cast<int>(v.size()) != size)) {
    fail(key, "expected " + want);
  }
  VecX out(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    try {
      out[i] = v[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected " + want + " (element " + std::to_string(i) + " is not a number)");
    }
    if (!std::isfinite(out[i])) fail(key, "element " + std::to_string(i) + " must be finite");
  }
  return out;
}

}  // namespace rhap::io
