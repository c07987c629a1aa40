#pragma once
// Parameters as a tree of named, documented values. A params struct lists its fields once,
//   template <class V> void visit(V& v) {
//     v.field("qc", qc, "Qc·I of the GP prior");
//     v.group("lm", lm, "the solver");
//   }
// and that one list gives: the defaults as a tree (to_tree; io/params_yaml.h writes it as YAML
// with each field's comment, `rhap config defaults`), and reading a tree onto a struct
// (from_tree) with every unknown key refused, naming where it was and what is allowed.
// Fields: double, float, int, int64_t, uint64_t, bool, std::string, std::vector<double> and
// std::vector<int> ([a, b]); v.choice an enum by its names, v.choices a list of them ([a, b]).
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rhap/core/error.h"

namespace rhap {

struct ParamTree {
  struct Entry {
    std::string key;
    std::string value;                 // a scalar's text (empty for a group)
    std::string doc;                   // one line of documentation (may be empty)
    std::shared_ptr<ParamTree> group;  // a nested group (null for a scalar)
  };
  std::vector<Entry> entries;  // in declaration order
  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries)
      if (e.key == key) return &e;
    return nullptr;
  }
};

// Text ↔ value for the scalar kinds params use. Throws rhap::Error(where: key = 'text' …).
double parse_param_number(const std::string& text, const std::string& where);
int parse_param_int(const std::string& text, const std::string& where);
int64_t parse_param_int64(const std::string& text, const std::string& where);
float parse_param_float(const std::string& text, const std::string& where);
bool parse_param_bool(const std::string& text, const std::string& where);
uint64_t parse_param_uint64(const std::string& text, const std::string& where);
std::vector<double> parse_param_list(const std::string& text, const std::string& where);
std::string format_param_list(const std::vector<double>& v);
// "[4, 8, 12]" ↔ integers (each as parse_param_int).
std::vector<int> parse_param_int_list(const std::string& text, const std::string& where);
std::string format_param_list(const std::vector<int>& v);
// "[rhap, cvm]" ↔ names (each non-empty; a choice's from() decides which are known).
std::vector<std::string> parse_param_name_list(const std::string& text, const std::string& where);
std::string format_param_name_list(const std::vector<std::string>& names);

// Collects a struct's fields into a tree.
class ParamWriter {
 public:
  void field(const char* key, double& v, const char* doc = "") { add(key, format_exact(v), doc); }
  void field(const char* key, float& v, const char* doc = "") { add(key, format_exact(v), doc); }
  void field(const char* key, int& v, const char* doc = "") { add(key, std::to_string(v), doc); }
  void field(const char* key, int64_t& v, const char* doc = "") {
    add(key, std::to_string(v), doc);
  }
  void field(const char* key, uint64_t& v, const char* doc = "") {
    add(key, std::to_string(v), doc);
  }
  void field(const char* key, bool& v, const char* doc = "") {
    add(key, v ? "true" : "false", doc);
  }
  void field(const char* key, std::string& v, const char* doc = "") { add(key, v, doc); }
  void field(const char* key, std::vector<double>& v, const char* doc = "") {
    add(key, format_param_list(v), doc);
  }
  void field(const char* key, std::vector<int>& v, const char* doc = "") {
    add(key, format_param_list(v), doc);
  }
  // An enum with its names: to(E) gives a name, from(name) parses one (throwing on others).
  template <class E, class To, class From>
  void choice(const char* key, E& v, To to, From /*from*/, const char* doc = "") {
    add(key, to(v), doc);
  }
  // A list of such enum values, written [a, b].
  template <class E, class To, class From>
  void choices(const char* key, std::vector<E>& v, To to, From /*from*/, const char* doc = "") {
    std::vector<std::string> names;
    for (const E& e : v) names.emplace_back(to(e));
    add(key, format_param_name_list(names), doc);
  }
  template <class P>
  void group(const char* key, P& p, const char* doc = "") {
    ParamWriter w;
    p.visit(w);
    tree_.entries.push_back({key, "", doc, std::make_shared<ParamTree>(std::move(w.tree_))});
  }
  ParamTree take() { return std::move(tree_); }

 private:
  void add(const char* key, std::string value, const char* doc) {
    tree_.entries.push_back({key, std::move(value), doc, nullptr});
  }
  ParamTree tree_;
};

// Sets a struct's fields from a tree; finish() refuses keys the struct does not have.
class ParamReader {
 public:
  ParamReader(const ParamTree& tree, std::string where) : tree_(tree), where_(std::move(where)) {}
  void field(const char* key, double& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_number(e->value, at(key));
  }
  void field(const char* key, float& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_float(e->value, at(key));
  }
  void field(const char* key, int& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_int(e->value, at(key));
  }
  void field(const char* key, int64_t& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_int64(e->value, at(key));
  }
  void field(const char* key, uint64_t& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_uint64(e->value, at(key));
  }
  void field(const char* key, bool& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_bool(e->value, at(key));
  }
  void field(const char* key, std::string& v, const char* = "") {
    if (const auto* e = scalar(key)) v = e->value;
  }
  void field(const char* key, std::vector<double>& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_list(e->value, at(key));
  }
  void field(const char* key, std::vector<int>& v, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_param_int_list(e->value, at(key));
  }
  template <class E, class To, class From>
  void choice(const char* key, E& v, To, From from, const char* = "") {
    if (const auto* e = scalar(key)) v = parse_choice(key, e->value, from);
  }
  template <class E, class To, class From>
  void choices(const char* key, std::vector<E>& v, To, From from, const char* = "") {
    const auto* e = scalar(key);
    if (!e) return;
    std::vector<E> out;
    for (const std::string& name : parse_param_name_list(e->value, at(key)))
      out.push_back(parse_choice(key, name, from));
    v = std::move(out);
  }
  template <class P>
  void group(const char* key, P& p, const char* = "") {
    allowed_.push_back(key);
    const ParamTree::Entry* e = tree_.find(key);
    if (!e) return;
    check(e->group != nullptr, at(key), "must be a group of keys, not a value");
    ParamReader r(*e->group, at(key));
    p.visit(r);
    r.finish();
  }
  // Throws rhap::Error for the first key not visited, listing the allowed ones.
  void finish() const;

 private:
  const ParamTree::Entry* scalar(const char* key) {
    allowed_.push_back(key);
    const ParamTree::Entry* e = tree_.find(key);
    if (e) check(e->group == nullptr, at(key), "must be a value, not a group of keys");
    return e;
  }
  std::string at(const char* key) const { return where_ + "." + key; }
  template <class From>
  auto parse_choice(const char* key, const std::string& name, From from) const {
    try {
      return from(name);
    } catch (const Error& err) {
      throw Error(at(key) + ": " + err.what());
    }
  }
  const ParamTree& tree_;
  std::string where_;
  std::vector<std::string> allowed_;
};

template <class P>
ParamTree to_tree(P p) {
  ParamWriter w;
  p.visit(w);
  return w.take();
}

// Overwrites the fields `tree` names (the others keep their values). `where` prefixes messages,
// e.g. "config.yaml: planner".
template <class P>
void from_tree(const ParamTree& tree, P* p, const std::string& where) {
  ParamReader r(tree, where);
  p->visit(r);
  r.finish();
}

}  // namespace rhap
