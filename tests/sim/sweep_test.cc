// Parameter studies: a spec expands to the points of its grid (last key fastest) or its list,
// each key lands where the parameter tree has it, bad specs are refused naming the file and key,
// and merging the tasks' parts gives per point the rows of one process running that experiment.
#include "rhap/sim/sweep.h"

#include <gtest/gtest.h>

#include <fstream>

#include "rhap/core/error.h"

namespace rhap::sim {
namespace {

const std::string kDir = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios";

std::string write_spec(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  const std::string path = write_spec("bad_sweep.yaml", text);
  try {
    read_sweep_spec(path);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

const std::string kHead = "scenarios: [" + kDir + "/half_wall.yaml]\nmethods: [none]\nseeds: 1\n";

TEST(Sweep, GridExpandsInKeyOrderAndSetsEachKey) {
  const SweepSpec spec = read_sweep_spec(
      write_spec("grid.yaml", kHead + "shards_per_point: 2\nset: {episode.people: give-way}\n"
                                      "grid:\n  episode.radius_growth_mps: [0, 0.2]\n"
                                      "  receding_horizon.candidates: [1, 2, 3]\n"));
  ASSERT_EQ(spec.points.size(), 6u);
  EXPECT_EQ(spec.tasks(), 12);
  EXPECT_EQ(spec.keys,
            (std::vector<std::string>{"episode.radius_growth_mps", "receding_horizon.candidates"}));
  EXPECT_EQ(spec.points[1], (std::vector<std::string>{"0", "2"}));
  EXPECT_EQ(spec.points[3], (std::vector<std::string>{"0.2", "1"}));
  EXPECT_EQ(spec.experiments[3].episode.radius_growth_mps, 0.2);
  EXPECT_EQ(spec.experiments[3].episode.people, RobotResponse::kGiveWay);
  const ParamTree::Entry* c =
      spec.experiments[1].episode.config.receding_horizon.find("candidates");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->value, "2");
  EXPECT_EQ(spec.experiments[0].modes,
            std::vector<pipeline::PredictionMode>{pipeline::PredictionMode::kNone});
}

TEST(Sweep, RefusesBadSpecsNamingTheKey) {
  EXPECT_NE(refusal(kHead + "grid: {episode.nope: [1]}\n").find("nope"), std::string::npos);
  EXPECT_NE(refusal(kHead + "grid: {episode.candidates: [0]}\n").find("candidates"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "grid: {predictor.no_such_key: [1]}\n").find("no_such_key"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "grid: {a.b: [1]}\npoints: [{a.b: 1}]\n").find("not both"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "grid: {episode.candidates: []}\n").find("non-empty"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "points: [{episode.candidates: 1}, {episode.yield_distance_m: 1}]\n")
                .find("same keys"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "grid: {predictor: [1]}\n").find("names a section"), std::string::npos);
  EXPECT_NE(refusal(kHead + "colour: blue\n").find("colour"), std::string::npos);
  EXPECT_NE(refusal("methods: [none]\n").find("scenarios"), std::string::npos);
  EXPECT_NE(refusal(kHead + "shards_per_point: 0\n").find("shards_per_point"), std::string::npos);
}

TEST(Sweep, PartsMergeToEachPointsExperiment) {
  const SweepSpec spec =
      read_sweep_spec(write_spec("points.yaml", "scenarios: [" + kDir +
                                                    "/half_wall.yaml]\nmethods: [none]\n"
                                                    "seeds: 2\nshards_per_point: 2\n"
                                                    "points: [{episode.yield_distance_m: 0.5}, "
                                                    "{episode.yield_distance_m: 1.0}]\n")
                          .substr(0));
  ASSERT_EQ(spec.tasks(), 4);
  std::vector<nlohmann::json> parts;
  std::vector<std::string> names;
  for (int t = spec.tasks() - 1; t >= 0; --t) {  // any order
    parts.push_back(nlohmann::json::parse(run_sweep_task(spec, t, 1).dump()));
    names.push_back("part-" + std::to_string(t));
  }
  const SweepTable table = merge_sweep(parts, names);
  ASSERT_EQ(table.rows.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    const ExperimentResult single = run_experiment(spec.experiments[p]);
    EXPECT_EQ(table.rows[p].point, p);
    EXPECT_EQ(table.rows[p].summary.json(false).dump(), single.rows[0].json(false).dump()) << p;
  }
  const nlohmann::json j = to_json(table);
  EXPECT_EQ(j["rows"][1]["values"]["episode.yield_distance_m"], "1.0");
  EXPECT_NE(format_table(table).find("episode.yield_distance_m"), std::string::npos);

  EXPECT_THROW(merge_sweep({parts[0], parts[1], parts[2]}, {"a", "b", "c"}), Error);  // a shard
  nlohmann::json foreign = parts[3];
  foreign["sweep"]["hash"] = "0123456789abcdef";
  EXPECT_THROW(merge_sweep({parts[0], parts[1], parts[2], foreign}, names), Error);
  EXPECT_THROW(merge_sweep({parts[0], parts[1]}, {"a", "b"}), Error);  // point 0 missing
  EXPECT_THROW(run_sweep_task(spec, 4), Error);
}

}  // namespace
}  // namespace rhap::sim
