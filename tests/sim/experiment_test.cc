// Experiments: the table depends on the scenarios, parameters and seeds only (not on the number
// of threads), rows come in the grid's order, and scenarios are found by name or path.
#include "rhap/sim/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "rhap/core/error.h"

namespace rhap::sim {
namespace {

const std::string kDir = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios";

TEST(Experiment, TableIsTheSameOnOneThreadAndOnTwo) {
  ExperimentParams p;
  p.scenarios = {io::read_scenario(find_scenario("half_wall", {kDir}))};
  p.modes = {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm};
  p.seeds = 2;
  p.first_seed = 3;
  int calls = 0;
  p.progress = [&](const EpisodeResult&, Sensing, int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  };
  p.jobs = 1;
  const ExperimentResult one = run_experiment(p);
  p.jobs = 2;
  const ExperimentResult two = run_experiment(p);
  EXPECT_EQ(calls, 8);
  ASSERT_EQ(one.rows.size(), 2u);
  EXPECT_EQ(one.rows[0].method, "none");
  EXPECT_EQ(one.rows[1].method, "cvm");
  EXPECT_EQ(one.runs.dump(),
            two.runs.dump());  // per run, seeds 3 and 4, without timing (NaN: null)
  EXPECT_EQ(one.runs[0]["seed"], 3);
  for (size_t i = 0; i < one.rows.size(); ++i)
    EXPECT_EQ(one.rows[i].json(false).dump(), two.rows[i].json(false).dump()) << i;
  const nlohmann::json j = to_json(one, p);
  EXPECT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["people"], "yield-late");
  const std::string table = format_table(one, p);
  EXPECT_NE(table.find("half_wall (2 seeds)"), std::string::npos) << table;
}

TEST(Experiment, RefusesBadGridsBeforeRunning) {
  ExperimentParams p;
  EXPECT_THROW(run_experiment(p), Error);  // no scenarios
  p.scenarios = {io::read_scenario(kDir + "/half_wall.yaml")};
  p.seeds = 0;
  EXPECT_THROW(run_experiment(p), Error);
  p.seeds = 2;
  p.record_frames_dir = ::testing::TempDir() + "/never";
  EXPECT_THROW(run_experiment(p), Error);  // a camera log needs one rgbd run
  EXPECT_FALSE(std::filesystem::exists(p.record_frames_dir));
}

TEST(Experiment, FindsScenariosByNameOrPath) {
  EXPECT_EQ(find_scenario("multi_goal", {"/nonexistent", kDir}), kDir + "/multi_goal.yaml");
  EXPECT_EQ(find_scenario(kDir + "/half_wall.yaml", {}), kDir + "/half_wall.yaml");
  try {
    find_scenario("nowhere", {kDir});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(kDir), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("change_of_places"), std::string::npos);
  }
  EXPECT_EQ(paper_scenarios().size(), 5u);
  for (const std::string& name : paper_scenarios())
    EXPECT_NO_THROW(find_scenario(name, {kDir})) << name;
  EXPECT_FALSE(scenario_dirs().empty());
}

}  // namespace
}  // namespace rhap::sim
