#include "rhap/sim/sweep.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "rhap/core/error.h"
#include "rhap/io/params_yaml.h"
#include "rhap/io/yaml_util.h"

namespace rhap::sim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::vector<std::string> split_key(const std::string& key, const std::string& where) {
  std::vector<std::string> parts;
  for (size_t a = 0; a <= key.size();) {
    const size_t b = std::min(key.find('.', a), key.size());
    check(b > a, where, "'" + key + "' must be a dotted key path, e.g. episode.candidates");
    parts.push_back(key.substr(a, b - a));
    a = b + 1;
  }
  return parts;
}

// Sets tree[path…] = value, making the groups on the way.
void put(ParamTree* tree, const std::vector<std::string>& path, size_t i,
         const std::string& value) {
  for (ParamTree::Entry& e : tree->entries) {
    if (e.key != path[i]) continue;
    if (i + 1 == path.size()) {
      e = {path[i], value, "", nullptr};
    } else {
      if (!e.group) e = {path[i], "", "", std::make_shared<ParamTree>()};
      put(e.group.get(), path, i + 1, value);
    }
    return;
  }
  if (i + 1 == path.size()) {
    tree->entries.push_back({path[i], value, "", nullptr});
  } else {
    tree->entries.push_back({path[i], "", "", std::make_shared<ParamTree>()});
    put(tree->entries.back().group.get(), path, i + 1, value);
  }
}

// A scalar's text, or a list of scalars as "[a, b]".
std::string value_text(const YAML::Node& n, const std::string& where) {
  if (n.IsScalar()) return n.Scalar();
  check(n.IsSequence(), where, "must be a value or a list of values");
  std::string s = "[";
  for (size_t i = 0; i < n.size(); ++i) {
    check(n[i].IsScalar(), where, "a list's items must be values");
    s += (i ? ", " : "") + n[i].Scalar();
  }
  return s + "]";
}

std::vector<std::string> string_list(const YAML::Node& n, const std::string& where) {
  check(n.IsSequence() && n.size() > 0, where, "must be a non-empty list");
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    check(n[i].IsScalar(), where + "[" + std::to_string(i) + "]", "must be a name");
    out.push_back(n[i].Scalar());
  }
  return out;
}

// The key's value onto the experiment: a config section's tree, or the experiment's own tree.
void apply(const std::string& key, const std::string& value, const std::string& where,
           ExperimentParams* p, ParamTree* own) {
  const std::vector<std::string> path = split_key(key, where);
  if (ParamTree* section = p->episode.config.section(path[0])) {
    check(path.size() >= 2, where, "'" + key + "' names a section; give a key in it");
    put(section, {path.begin() + 1, path.end()}, 0, value);
  } else {
    put(own, path, 0, value);
  }
}

std::string scenario_path(const std::string& name, const std::string& spec_dir) {
  const fs::path beside = fs::path(spec_dir) / name;
  if (!fs::is_regular_file(name) && fs::is_regular_file(beside)) return beside.string();
  return find_scenario(name);
}

}  // namespace

SweepSpec read_sweep_spec(const std::string& path) {
  const YAML::Node root = io::YamlReader::load_file(path);
  const io::YamlReader r(path, "");
  r.check_keys(root, {"scenarios", "methods", "seeds", "first_seed", "shards_per_point", "config",
                      "set", "grid", "points"});
  SweepSpec spec;
  spec.file = path;
  spec.hash = file_hash(path);
  const std::string dir = fs::path(path).parent_path().string();
  const std::string at = path + ": ";
  check(root["scenarios"].IsDefined(), path, "scenarios: missing (a list of names or files)");

  ExperimentParams base;
  for (const std::string& s : string_list(root["scenarios"], at + "scenarios"))
    base.scenarios.push_back(io::read_scenario(scenario_path(s, dir)));
  if (root["methods"]) {
    base.modes.clear();
    for (const std::string& m : string_list(root["methods"], at + "methods"))
      base.modes.push_back(pipeline::parse_prediction_mode(m));
  }
  if (root["seeds"]) base.seeds = static_cast<int>(r.integer(root, "seeds"));
  if (root["first_seed"]) base.first_seed = static_cast<int>(r.integer(root, "first_seed"));
  if (root["shards_per_point"])
    spec.shards_per_point = static_cast<int>(r.integer(root, "shards_per_point"));
  check(spec.shards_per_point >= 1, at + "shards_per_point", "must be >= 1");
  if (root["config"]) {
    std::string config = r.text(root, "config");
    if (!fs::is_regular_file(config) && fs::is_regular_file(fs::path(dir) / config))
      config = (fs::path(dir) / config).string();
    const auto sections = io::read_params_yaml(config, EpisodeConfig::section_names());
    for (const std::string& name : EpisodeConfig::section_names())
      *base.episode.config.section(name) = io::params_section(sections, name);
  }
  base.episode.config.source = path;
  std::vector<std::pair<std::string, std::string>> fixed;
  if (const YAML::Node set = root["set"]) {
    check(set.IsMap(), at + "set", "must be a map of key: value");
    for (const auto& kv : set)
      fixed.emplace_back(kv.first.Scalar(), value_text(kv.second, at + "set." + kv.first.Scalar()));
  }

  const YAML::Node grid = root["grid"], points = root["points"];
  check(!(grid && points), path, "give grid or points, not both");
  if (grid) {
    check(grid.IsMap() && grid.size() > 0, at + "grid", "must be a map of key: [values]");
    std::vector<std::vector<std::string>> values;
    for (const auto& kv : grid) {
      const std::string key = kv.first.Scalar();
      check(kv.second.IsSequence() && kv.second.size() > 0, at + "grid." + key,
            "must be a non-empty list of values");
      spec.keys.push_back(key);
      values.emplace_back();
      for (size_t i = 0; i < kv.second.size(); ++i)
        values.back().push_back(
            value_text(kv.second[i], at + "grid." + key + "[" + std::to_string(i) + "]"));
    }
    std::vector<size_t> index(values.size(), 0);
    for (;;) {
      std::vector<std::string> point;
      for (size_t k = 0; k < values.size(); ++k) point.push_back(values[k][index[k]]);
      spec.points.push_back(point);
      size_t k = values.size();
      while (k > 0 && ++index[k - 1] == values[k - 1].size()) index[--k] = 0;
      if (k == 0) break;
    }
  } else if (points) {
    check(points.IsSequence() && points.size() > 0, at + "points",
          "must be a non-empty list of maps key: value");
    for (size_t i = 0; i < points.size(); ++i) {
      const std::string where = at + "points[" + std::to_string(i) + "]";
      check(points[i].IsMap() && points[i].size() > 0, where, "must be a map of key: value");
      std::vector<std::string> keys, point;
      for (const auto& kv : points[i]) {
        keys.push_back(kv.first.Scalar());
        point.push_back(value_text(kv.second, where + "." + kv.first.Scalar()));
      }
      if (i == 0) spec.keys = keys;
      check(keys == spec.keys, where, "must set the same keys, in the same order, as points[0]");
      spec.points.push_back(point);
    }
  } else {
    spec.points.push_back({});  // one point: the spec's settings
  }

  for (size_t p = 0; p < spec.points.size(); ++p) {
    ExperimentParams e = base;
    ParamTree own;
    for (const auto& [key, value] : fixed) apply(key, value, at + "set." + key, &e, &own);
    for (size_t k = 0; k < spec.keys.size(); ++k)
      apply(spec.keys[k], spec.points[p][k], at + spec.keys[k], &e, &own);
    from_tree(own, &e, path);
    e.episode.config.check();
    e.validate();
    spec.experiments.push_back(std::move(e));
  }
  return spec;
}

json run_sweep_task(const SweepSpec& spec, int task, int jobs) {
  check(task >= 0 && task < spec.tasks(), "--task",
        std::to_string(task) + " is outside 0 … " + std::to_string(spec.tasks() - 1) + " (" +
            spec.file + " has " + std::to_string(spec.tasks()) + " tasks)");
  const int point = task / spec.shards_per_point, shard = task % spec.shards_per_point;
  ExperimentParams e = spec.experiments[point];
  e.jobs = jobs;
  json j = shard_to_json(run_experiment_shard(e, shard, spec.shards_per_point), e);
  json values = json::object();
  for (size_t k = 0; k < spec.keys.size(); ++k) values[spec.keys[k]] = spec.points[point][k];
  j["sweep"] = {{"spec", spec.file},
                {"hash", spec.hash},
                {"task", task},
                {"point", point},
                {"points", spec.points.size()},
                {"keys", spec.keys},
                {"values", spec.points[point]}};
  return j;
}

SweepTable merge_sweep(const std::vector<json>& parts, const std::vector<std::string>& names) {
  check(!parts.empty() && parts.size() == names.size(), "rhap sweep merge", "no part files given");
  SweepTable table;
  std::string hash;
  size_t n_points = 0;
  std::map<int, std::pair<std::vector<json>, std::vector<std::string>>> by_point;
  for (size_t i = 0; i < parts.size(); ++i) {
    const json& p = parts[i];
    check(p.is_object() && p.contains("sweep") && p["sweep"].is_object(), names[i],
          "is not a part of `rhap sweep run`");
    const json& s = p["sweep"];
    try {
      if (i == 0) {
        hash = s.at("hash").get<std::string>();
        n_points = s.at("points").get<size_t>();
        table.keys = s.at("keys").get<std::vector<std::string>>();
        table.points.assign(n_points, {});
      }
      check(s.at("hash").get<std::string>() == hash, names[i],
            "is a part of another sweep (or of an edited spec) than " + names[0]);
      const int point = s.at("point").get<int>();
      check(point >= 0 && static_cast<size_t>(point) < n_points, names[i], "bad point index");
      table.points[point] = s.at("values").get<std::vector<std::string>>();
      by_point[point].first.push_back(p);
      by_point[point].second.push_back(names[i]);
    } catch (const json::exception& e) {
      throw Error(names[i] + ": sweep: " + e.what());
    }
  }
  std::string missing;
  for (size_t p = 0; p < n_points; ++p)
    if (!by_point.count(static_cast<int>(p))) missing += " " + std::to_string(p);
  check(missing.empty(), "rhap sweep merge",
        "no parts for point(s)" + missing + " of " + std::to_string(n_points));
  for (auto& [point, files] : by_point) {
    const MergedExperiment m = merge_shards(files.first, files.second);
    table.seeds = m.params.seeds;
    for (const RunSummary& r : m.result.rows) table.rows.push_back({point, r});
  }
  return table;
}

json to_json(const SweepTable& t) {
  json j;
  j["keys"] = t.keys;
  j["seeds"] = t.seeds;
  j["rows"] = json::array();
  for (const SweepTable::Row& r : t.rows) {
    json row = {{"point", r.point}};
    for (size_t k = 0; k < t.keys.size(); ++k) row["values"][t.keys[k]] = t.points[r.point][k];
    row.update(r.summary.json(false));
    j["rows"].push_back(std::move(row));
  }
  return j;
}

std::string format_table(const SweepTable& t) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "\n%zu points, %d seeds each\n", t.points.size(), t.seeds);
  out += line;
  std::vector<size_t> width;
  for (size_t k = 0; k < t.keys.size(); ++k) {
    width.push_back(t.keys[k].size());
    for (const auto& p : t.points) width[k] = std::max(width[k], p[k].size());
  }
  std::string head = "  point";
  for (size_t k = 0; k < t.keys.size(); ++k)
    head += "  " + t.keys[k] + std::string(width[k] - t.keys[k].size(), ' ');
  out += head +
         "  scenario                   method       sensing  collision runs  forced-yield runs  "
         "goal   t_goal s  min clear m (median)  mean dist m  path m\n";
  for (const SweepTable::Row& r : t.rows) {
    std::snprintf(line, sizeof line, "  %5d", r.point);
    std::string s = line;
    for (size_t k = 0; k < t.keys.size(); ++k)
      s += "  " + t.points[r.point][k] + std::string(width[k] - t.points[r.point][k].size(), ' ');
    const json j = r.summary.json(false);
    std::snprintf(
        line, sizeof line,
        "  %-25s  %-11s  %-7s  %6d / %-5d  %9d / %-5d   %3.0f%%  %7.1f   %6.2f (%5.2f)  "
        "      %6.2f  %6.2f\n",
        r.summary.scenario.c_str(), r.summary.method.c_str(), r.summary.sensing.c_str(),
        j["runs_with_collision"].get<int>(), j["runs"].get<int>(),
        j["runs_with_forced_yield"].get<int>(), j["runs"].get<int>(),
        100.0 * j["goal_reached_fraction"].get<double>(), j["time_to_goal_median_s"].get<double>(),
        j["min_person_clearance_m"].get<double>(), j["median_min_person_clearance_m"].get<double>(),
        j["mean_person_distance_m"].get<double>(), j["path_length_median_m"].get<double>());
    out += s + line;
  }
  return out;
}

}  // namespace rhap::sim
