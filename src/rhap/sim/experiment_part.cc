#include "rhap/sim/experiment_part.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rhap/core/error.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/episode_json.h"

namespace rhap::sim {
namespace {

using nlohmann::json;

const char* const kFormat = "rhap-sim-shard";
// The first JSON pointer at which a and b differ ("" when equal).
std::string first_difference(const json& a, const json& b) {
  const json patch = json::diff(a, b);
  return patch.empty() ? "" : patch[0].value("path", "/");
}

}  // namespace

// The merged experiment's parameters and scenario names from its fingerprint.
static void read_fingerprint(const std::string& name, MergedExperiment* merged);

json param_tree_json(const ParamTree& tree) {
  json j = json::object();
  for (const ParamTree::Entry& e : tree.entries)
    j[e.key] = e.group ? param_tree_json(*e.group) : json(e.value);
  return j;
}

ParamTree param_tree_from_json(const json& j, const std::string& where) {
  check(j.is_object(), where, "must be an object of parameter values");
  ParamTree tree;
  for (const auto& [key, value] : j.items()) {
    if (value.is_object()) {
      tree.entries.push_back(
          {key, "", "",
           std::make_shared<ParamTree>(param_tree_from_json(value, where + "." + key))});
    } else {
      check(value.is_string(), where + "." + key, "must be a value's text or an object");
      tree.entries.push_back({key, value.get<std::string>(), "", nullptr});
    }
  }
  return tree;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check(in.good(), path, "cannot be read");
  uint64_t h = 1469598103934665603ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

json experiment_fingerprint(const ExperimentParams& params) {
  json f;
  json tree = param_tree_json(to_tree(params));
  tree.erase("jobs");  // results never depend on it
  f["params"] = std::move(tree);
  for (const std::string& name : EpisodeConfig::section_names())
    f["config"][name] = param_tree_json(*params.episode.config.section(name));
  f["scenarios"] = json::array();
  for (const io::Scenario& s : params.scenarios)
    f["scenarios"].push_back({{"name", s.name},
                              {"file", std::filesystem::absolute(s.file).lexically_normal()},
                              {"hash", file_hash(s.file)}});
  return f;
}

json shard_to_json(const ExperimentShard& shard, const ExperimentParams& params) {
  json j = {{"format", kFormat},
            {"version", 1},
            {"shard", {shard.index, shard.count}},
            {"tasks", shard.tasks},
            {"experiment", experiment_fingerprint(params)}};
  j["runs"] = json::array();
  for (const auto& [task, run] : shard.runs) {
    json r = episode_to_json(run);
    r["task"] = task;
    j["runs"].push_back(std::move(r));
  }
  return j;
}

MergedExperiment merge_shards(const std::vector<json>& parts,
                              const std::vector<std::string>& names) {
  check(!parts.empty() && parts.size() == names.size(), "rhap sim merge", "no shard files given");
  MergedExperiment m;
  int count = -1, tasks = -1;
  std::vector<int> seen_shard;
  std::vector<EpisodeResult> results;
  std::vector<bool> have;
  for (size_t i = 0; i < parts.size(); ++i) {
    const json& p = parts[i];
    const std::string& name = names[i];
    check(p.is_object() && p.value("format", "") == kFormat, name,
          "is not a shard of `rhap sim --shard k/N --out FILE`");
    check(p.value("version", 0) == 1, name, "shard format version must be 1");
    check(p.contains("shard") && p["shard"].is_array() && p["shard"].size() == 2 &&
              p["shard"][0].is_number_integer() && p["shard"][1].is_number_integer(),
          name, "'shard' must be [k, N]");
    const int k = p["shard"][0].get<int>(), n = p["shard"][1].get<int>();
    check(p.contains("tasks") && p["tasks"].is_number_integer(), name, "'tasks' missing");
    check(p.contains("experiment") && p.contains("runs") && p["runs"].is_array(), name,
          "'experiment' or 'runs' missing");
    if (i == 0) {
      count = n;
      tasks = p["tasks"].get<int>();
      check(count >= 1 && tasks >= 0, name, "bad shard count or task count");
      m.fingerprint = p["experiment"];
      seen_shard.assign(count, -1);
      results.resize(tasks);
      have.assign(tasks, false);
    } else {
      check(n == count, name,
            "is shard " + std::to_string(k) + "/" + std::to_string(n) + ", but " + names[0] +
                " is of " + std::to_string(count) + " shards");
      const std::string diff = first_difference(m.fingerprint, p["experiment"]);
      check(diff.empty(), name,
            "is a shard of a different experiment than " + names[0] + " (they differ at " + diff +
                ")");
    }
    check(k >= 0 && k < count, name, "shard index " + std::to_string(k) + " outside 0 … N−1");
    check(seen_shard[k] < 0, name,
          "shard " + std::to_string(k) + " is also given as " +
              (seen_shard[k] >= 0 ? names[seen_shard[k]] : std::string()));
    seen_shard[k] = static_cast<int>(i);
    for (size_t r = 0; r < p["runs"].size(); ++r) {
      const json& run = p["runs"][r];
      const std::string where = name + ": runs[" + std::to_string(r) + "]";
      check(run.contains("task") && run["task"].is_number_integer(), where, "'task' missing");
      const int t = run["task"].get<int>();
      check(t >= 0 && t < tasks && t % count == k, where,
            "task " + std::to_string(t) + " is not in shard " + std::to_string(k) + "/" +
                std::to_string(count));
      check(!have[t], where, "task " + std::to_string(t) + " given twice");
      results[t] = episode_from_json(run, where);
      have[t] = true;
    }
  }
  std::string missing;
  for (int k = 0; k < count; ++k)
    if (seen_shard[k] < 0) missing += " " + std::to_string(k);
  check(missing.empty(), "rhap sim merge",
        "shards missing of " + std::to_string(count) + ":" + missing);
  for (int t = 0; t < tasks; ++t)
    check(have[t], names[seen_shard[t % count]],
          "lacks the run of task " + std::to_string(t) + " (an unfinished shard?)");

  try {
    read_fingerprint(names[0], &m);
  } catch (const json::exception& e) {
    throw Error(names[0] + ": experiment: " + e.what());
  }
  m.result = aggregate_experiment(m.params, std::move(results));
  return m;
}

static void read_fingerprint(const std::string& name, MergedExperiment* merged) {
  MergedExperiment& m = *merged;
  from_tree(param_tree_from_json(m.fingerprint.at("params"), "experiment.params"), &m.params,
            name + ": experiment");
  for (const std::string& section : EpisodeConfig::section_names())
    *m.params.episode.config.section(section) = param_tree_from_json(
        m.fingerprint.at("config").at(section), "experiment.config." + section);
  // The grid's scenarios as names only, until load_scenarios (aggregating needs their count).
  for (const json& s : m.fingerprint.at("scenarios")) {
    io::Scenario sc;
    sc.name = s.at("name").get<std::string>();
    sc.file = s.at("file").get<std::string>();
    m.params.scenarios.push_back(std::move(sc));
  }
}

void load_scenarios(MergedExperiment* merged) {
  const json& list = merged->fingerprint.at("scenarios");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string file = list[i].at("file").get<std::string>();
    check(file_hash(file) == list[i].at("hash").get<std::string>(), file,
          "has changed since the shards ran (its bytes differ)");
    merged->params.scenarios[i] = io::read_scenario(file);
  }
}

}  // namespace rhap::sim
