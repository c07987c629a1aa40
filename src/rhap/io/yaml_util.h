#pragma once
// Strict YAML reading for rhap's config files: every error names the file and the key path
// ("scene.yaml: boxes[2].min: expected a list of 3 numbers"), unknown keys are rejected, and
// numbers must be finite.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>

#include "rhap/core/types.h"

namespace rhap::io {

class YamlReader {
 public:
  // Loads `path`; throws rhap::Error naming it when missing or malformed.
  static YAML::Node load_file(const std::string& path);

  YamlReader(std::string file, std::string where)
      : file_(std::move(file)), where_(std::move(where)) {}

  // Throws when `node` is not a map or has a key outside `allowed`.
  void check_keys(const YAML::Node& node, std::initializer_list<const char*> allowed) const;
  double number(const YAML::Node& node, const std::string& key) const;
  double number_or(const YAML::Node& node, const std::string& key, double fallback) const;
  int64_t integer(const YAML::Node& node, const std::string& key) const;
  std::string text(const YAML::Node& node, const std::string& key) const;
  // A list of numbers; `size` > 0 requires exactly that many, 0 accepts any length >= 1.
  VecX vector(const YAML::Node& node, const std::string& key, int size = 0) const;
  template <int D>
  Vec<D> fixed(const YAML::Node& node, const std::string& key) const {
    return vector(node, key, D);
  }
  // The same reader one level down ("boxes[2]").
  YamlReader child(const std::string& name) const { return {file_, path(name)}; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  std::string path(const std::string& key) const {
    return where_.empty() ? key
                          : (key.empty() ? where_ : where_ + (key[0] == '[' ? "" : ".") + key);
  }
  std::string file_, where_;
};

}  // namespace rhap::io
