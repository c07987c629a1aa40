#include "rhap/io/params_yaml.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::io {
namespace {

ParamTree to_tree(const YAML::Node& map, const std::string& where) {
  check(map.IsMap(), where, "must be a map of keys");
  ParamTree t;
  for (const auto& kv : map) {
    check(kv.first.IsScalar(), where, "keys must be plain names (no complex keys)");
    const std::string key = kv.first.Scalar();
    const std::string at = where + "." + key;
    check(t.find(key) == nullptr, at, "appears twice");
    const YAML::Node& v = kv.second;
    if (v.IsMap()) {
      t.entries.push_back({key, "", "", std::make_shared<ParamTree>(to_tree(v, at))});
    } else if (v.IsSequence()) {
      std::string list = "[";
      for (size_t i = 0; i < v.size(); ++i) {
        check(v[i].IsScalar(), at, "lists hold numbers only");
        list += (i ? ", " : "") + v[i].Scalar();
      }
      t.entries.push_back({key, list + "]", "", nullptr});
    } else if (v.IsScalar()) {
      t.entries.push_back({key, v.Scalar(), "", nullptr});
    } else {
      throw Error(at + ": has no value");
    }
  }
  return t;
}

void write(std::ostringstream& os, const ParamTree& t, int indent) {
  const std::string pad(indent, ' ');
  for (const ParamTree::Entry& e : t.entries) {
    if (!e.doc.empty()) os << pad << "# " << e.doc << "\n";
    if (e.group) {
      os << pad << e.key << ":\n";
      write(os, *e.group, indent + 2);
    } else {
      os << pad << e.key << ": " << (e.value.empty() ? "\"\"" : e.value) << "\n";
    }
  }
}

}  // namespace

std::vector<std::pair<std::string, ParamTree>> read_params_yaml(
    const std::string& path, const std::vector<std::string>& allowed) {
  check(std::filesystem::is_regular_file(path), path, "no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": not valid YAML: " + e.what());
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  check(root.IsMap(), path, "must be a map of sections (" + list + ")");
  std::vector<std::pair<std::string, ParamTree>> out;
  try {
    for (const auto& kv : root) {
      check(kv.first.IsScalar(), path, "section names must be plain names");
      const std::string name = kv.first.Scalar();
      bool ok = false;
      for (const std::string& a : allowed) ok |= a == name;
      check(ok, path, "unknown section '" + name + "'; this command reads " + list);
      out.emplace_back(name, to_tree(kv.second, path + ": " + name));
    }
  } catch (const YAML::Exception& e) {
    throw Error(path + ": " + e.what());
  }
  return out;
}

ParamTree params_section(const std::vector<std::pair<std::string, ParamTree>>& sections,
                         const std::string& name) {
  for (const auto& [n, t] : sections)
    if (n == name) return t;
  return {};
}

std::string params_to_yaml(const std::string& name, const ParamTree& tree, const std::string& doc) {
  std::ostringstream os;
  if (!doc.empty()) os << "# " << doc << "\n";
  os << name << ":\n";
  write(os, tree, 2);
  return os.str();
}

}  // namespace rhap::io
