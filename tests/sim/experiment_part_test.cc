// Shards of an experiment merge to the single run exactly (rows, runs and replay frames, through
// the JSON files the CLI writes, in any order), runs round-trip through JSON bit for bit, and
// every way a set of parts can be wrong is refused naming the file.
#include "rhap/sim/experiment_part.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "rhap/core/error.h"
#include "rhap/sim/episode_json.h"
#include "rhap/sim/run_summary.h"

namespace rhap::sim {
namespace {

const std::string kDir = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios";

ExperimentParams small_grid() {
  ExperimentParams p;
  p.scenarios = {io::read_scenario(kDir + "/half_wall.yaml")};
  p.modes = {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm};
  p.seeds = 2;
  p.first_seed = 5;
  p.jobs = 2;
  p.record_first_seed = true;
  return p;
}

// As a file written by one process and read by another.
nlohmann::json through_text(const nlohmann::json& j) { return nlohmann::json::parse(j.dump(1)); }

nlohmann::json without_timing(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [k, v] : j.items())
      if (k.size() < 3 || k.compare(k.size() - 3, 3, "_ms") != 0) out[k] = without_timing(v);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = without_timing(v);
  return j;
}

// The table without its last column (cycle ms median / p99) and without trailing spaces.
std::string without_timing_column(const std::string& table) {
  std::string out;
  size_t a = 0;
  while (a < table.size()) {
    size_t b = table.find('\n', a);
    if (b == std::string::npos) b = table.size();
    std::string line = table.substr(a, b - a);
    const size_t slash = line.rfind(" / ");
    if (slash != std::string::npos && line.find("oracle") != std::string::npos)
      line = line.substr(0, line.rfind("  ", slash - 1));
    // The column's width follows the widest timing figure: padding is not compared.
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
    a = b + 1;
  }
  return out;
}

std::string expect_refused(const std::vector<nlohmann::json>& parts,
                           const std::vector<std::string>& names) {
  try {
    merge_shards(parts, names);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "merge accepted the parts";
  return "";
}

TEST(EpisodeJson, RoundTripsEveryFieldExactly) {
  EpisodeResult r;
  r.scenario = "s";
  r.method = "rhap";
  r.seed = 12345678901234ull;
  r.metrics.collisions = 2;
  r.metrics.time_to_goal_s = NAN;
  r.metrics.min_person_clearance_m = INFINITY;
  r.metrics.min_obstacle_clearance_m = -INFINITY;
  r.metrics.jerk_mean_mps3 = 0.1 + 0.2;  // not short in decimal
  r.metrics.map_missing_voxels_max = int64_t{1} << 40;
  r.metrics.goal_reached = true;
  Frame f;
  f.t_s = 1.0 / 3.0;
  f.q = VecX::LinSpaced(8, -1.0, 1.0);
  f.spheres = {Vec3(1, 2, 0.1)};
  f.people = {Vec2(0.5, std::nexttoward(0.5, 1.0))};
  f.predictions = {{Vec2(1, 1), Vec2(2, 2)}, {}};
  f.chosen_goals = {Vec2(NAN, NAN)};
  f.plan = {Vec2(3, 4)};
  f.yielding = {1, 0};
  f.candidate = 3;
  f.action = "replan";
  f.message = "ok \"quoted\"";
  r.frames = {f, Frame{}};
  const nlohmann::json j = through_text(episode_to_json(r));
  const EpisodeResult back = episode_from_json(j, "t");
  EXPECT_EQ(episode_to_json(back).dump(), episode_to_json(r).dump());
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_TRUE(std::isnan(back.metrics.time_to_goal_s));
  EXPECT_EQ(back.metrics.min_person_clearance_m, INFINITY);
  EXPECT_EQ(back.metrics.min_obstacle_clearance_m, -INFINITY);
  EXPECT_EQ(back.metrics.jerk_mean_mps3, 0.1 + 0.2);
  EXPECT_EQ(back.metrics.map_missing_voxels_max, int64_t{1} << 40);
  ASSERT_EQ(back.frames.size(), 2u);
  EXPECT_EQ(back.frames[0].t_s, 1.0 / 3.0);
  EXPECT_EQ(back.frames[0].q, f.q);
  EXPECT_EQ(back.frames[0].people[0].y(), f.people[0].y());
  EXPECT_TRUE(std::isnan(back.frames[0].chosen_goals[0].x()));
  EXPECT_EQ(back.frames[0].predictions[1].size(), 0u);
  EXPECT_EQ(back.frames[0].message, f.message);
}

TEST(EpisodeJson, NamesTheKeyOfABadValue) {
  EpisodeResult r;
  r.frames = {Frame{}};
  nlohmann::json j = episode_to_json(r);
  j["metrics"]["collisions"] = "two";
  EXPECT_THROW(
      {
        try {
          episode_from_json(j, "part.json: runs[0]");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("part.json: runs[0].metrics.collisions"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      Error);
  j = episode_to_json(r);
  j["frames"][0].erase("plan");
  EXPECT_THROW(episode_from_json(j, "p"), Error);
  j = episode_to_json(r);
  j["metrics"]["time_to_goal_s"] = "NaN";  // only "nan", "inf", "-inf"
  EXPECT_THROW(episode_from_json(j, "p"), Error);
}

TEST(ExperimentShards, MergeToTheSingleRunInAnyOrder) {
  const ExperimentParams p = small_grid();
  const ExperimentResult single = run_experiment(p);
  std::vector<nlohmann::json> parts;
  size_t runs = 0;
  for (int k = 0; k < 3; ++k) {
    ExperimentParams shard_params = p;
    shard_params.jobs = 1 + k % 2;  // the thread count is not part of the experiment
    const ExperimentShard shard = run_experiment_shard(shard_params, k, 3);
    EXPECT_EQ(shard.tasks, 4);
    for (const auto& [t, run] : shard.runs) EXPECT_EQ(t % 3, k);
    runs += shard.runs.size();
    parts.push_back(through_text(shard_to_json(shard, shard_params)));
  }
  EXPECT_EQ(runs, 4u);
  std::swap(parts[0], parts[2]);
  const MergedExperiment merged = merge_shards(parts, {"p2", "p1", "p0"});
  EXPECT_EQ(merged.result.runs.dump(), single.runs.dump());
  ASSERT_EQ(merged.result.rows.size(), single.rows.size());
  // Everything but the wall-clock timing fields (they differ between any two runs).
  for (size_t i = 0; i < single.rows.size(); ++i)
    EXPECT_EQ(merged.result.rows[i].json(false).dump(), single.rows[i].json(false).dump()) << i;
  ASSERT_EQ(merged.result.recorded.size(), 2u);  // seed 5 of none and of cvm
  for (size_t i = 0; i < single.recorded.size(); ++i) {
    EXPECT_EQ(episode_to_json(merged.result.recorded[i])["frames"].dump(),
              episode_to_json(single.recorded[i])["frames"].dump());
    EXPECT_EQ(run_metrics_json(merged.result.recorded[i].metrics, false).dump(),
              run_metrics_json(single.recorded[i].metrics, false).dump());
  }
  EXPECT_EQ(without_timing(to_json(merged.result, merged.params)).dump(),
            without_timing(to_json(single, p)).dump());
  EXPECT_EQ(without_timing_column(format_table(merged.result, merged.params)),
            without_timing_column(format_table(single, p)));
  MergedExperiment with_scenes = merged;
  load_scenarios(&with_scenes);
  EXPECT_EQ(with_scenes.params.scenarios[0].start_q, p.scenarios[0].start_q);
}

TEST(ExperimentShards, RefuseIncompleteRepeatedOrForeignParts) {
  ExperimentParams p = small_grid();
  p.record_first_seed = false;
  p.modes = {pipeline::PredictionMode::kNone};
  std::vector<nlohmann::json> parts;
  for (int k = 0; k < 2; ++k)
    parts.push_back(through_text(shard_to_json(run_experiment_shard(p, k, 2), p)));
  EXPECT_NO_THROW(merge_shards(parts, {"a", "b"}));
  EXPECT_NE(expect_refused({parts[0]}, {"a"}).find("shards missing of 2: 1"), std::string::npos);
  EXPECT_NE(expect_refused({parts[0], parts[0]}, {"a", "b"}).find("also given as a"),
            std::string::npos);
  nlohmann::json other = parts[1];
  other["experiment"]["params"]["episode"]["candidates"] = "2";
  EXPECT_NE(expect_refused({parts[0], other}, {"a", "b"}).find("/params/episode/candidates"),
            std::string::npos);
  nlohmann::json three = parts[1];
  three["shard"] = {1, 3};
  EXPECT_NE(expect_refused({parts[0], three}, {"a", "b"}).find("of 2 shards"), std::string::npos);
  nlohmann::json moved = parts[1];
  moved["runs"][0]["task"] = 0;
  EXPECT_NE(expect_refused({parts[0], moved}, {"a", "b"}).find("not in shard 1/2"),
            std::string::npos);
  nlohmann::json unfinished = parts[1];
  unfinished["runs"] = nlohmann::json::array();
  EXPECT_NE(expect_refused({parts[0], unfinished}, {"a", "b"}).find("lacks the run of task 1"),
            std::string::npos);
  EXPECT_NE(
      expect_refused({nlohmann::json{{"table", 1}}}, {"x.json"}).find("x.json: is not a shard"),
      std::string::npos);
  MergedExperiment m = merge_shards(parts, {"a", "b"});
  m.fingerprint["scenarios"][0]["hash"] = "0000000000000000";
  EXPECT_THROW(load_scenarios(&m), Error);  // the scenario file is not the one the shards ran
  EXPECT_THROW(run_experiment_shard(p, 2, 2), Error);
}

TEST(ParamTreeJson, RoundTripsNestedTrees) {
  const ParamTree tree = to_tree(small_grid());
  const nlohmann::json j = param_tree_json(tree);
  EXPECT_EQ(param_tree_json(param_tree_from_json(through_text(j), "t")).dump(), j.dump());
  EXPECT_THROW(param_tree_from_json(nlohmann::json{{"a", 1}}, "t"), Error);  // values are text
}

}  // namespace
}  // namespace rhap::sim
