// Parameters as YAML: the defaults written with their comments read back to the same values;
// a file changes only what it lists; unknown sections and keys, bad values and groups in the
// wrong place are refused naming the file and the key path.
#include "rhap/io/params_yaml.h"

#include <gtest/gtest.h>

#include <fstream>

#include "rhap/core/error.h"
#include "rhap/distance/predicted_people.h"
#include "rhap/perception/person_perception.h"
#include "rhap/perception/static_map.h"
#include "rhap/planning/planner.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/tracks.h"
#include "rhap/sim/walkers.h"
#include "support/param_trees.h"

namespace rhap::io {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  return test::write_params_file(name, text);
}

using test::expect_same;

TEST(ParamsYaml, DefaultsWrittenAsYamlReadBackUnchanged) {
  const prediction::GpPredictorParams paper = prediction::GpPredictorParams::paper_thor();
  const planning::PlannerParams hsr = planning::PlannerParams::rhap_hsr();
  const std::string path =
      write_file("roundtrip", params_to_yaml("predictor", to_tree(paper), "the paper") + "\n" +
                                  params_to_yaml("planner", to_tree(hsr)));
  const auto sections = read_params_yaml(path, {"planner", "predictor"});
  prediction::GpPredictorParams p;  // the shipped defaults, overwritten by every key
  from_tree(params_section(sections, "predictor"), &p, "predictor");
  planning::PlannerParams q;
  from_tree(params_section(sections, "planner"), &q, "planner");
  expect_same(to_tree(p), to_tree(paper));
  expect_same(to_tree(q), to_tree(hsr));
  EXPECT_EQ(p.qc, 0.05);
  EXPECT_FALSE(p.use_calibrated_intention);
  EXPECT_EQ(q.lm.lambda_initial, 1.0);
  EXPECT_EQ(q.lm.linear_solver, graph::LinearSolverType::kAuto);
}

TEST(ParamsYaml, TheRecedingHorizonWithItsListsAndChoicesRoundTrips) {
  planning::RecedingHorizonParams rh;
  rh.budget_clock = planning::BudgetClock::kModel;
  rh.evasion.radii_m = {0.5, 1.5};
  rh.planner.lm.linear_solver = graph::LinearSolverType::kSparse;
  const std::string path = write_file("rh", params_to_yaml("receding_horizon", to_tree(rh)));
  const auto sections = read_params_yaml(path, {"receding_horizon"});
  planning::RecedingHorizonParams back;
  from_tree(params_section(sections, "receding_horizon"), &back, path);
  expect_same(to_tree(back), to_tree(rh));
  EXPECT_EQ(back.budget_clock, planning::BudgetClock::kModel);
  EXPECT_EQ(back.evasion.radii_m, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(back.planner.lm.linear_solver, graph::LinearSolverType::kSparse);
}

// Written, read back and written again, every section gives the same text; and a value with more
// than six significant digits, a float and infinity come back exactly.
template <class P>
P round_trip(const P& p, const std::string& name) {
  const std::string path = write_file("rt_" + name, params_to_yaml(name, to_tree(p)));
  P back{};
  from_tree(params_section(read_params_yaml(path, {name}), name), &back, path);
  expect_same(to_tree(back), to_tree(p), name);
  return back;
}

TEST(ParamsYaml, EverySectionRoundTripsExactly) {
  round_trip(distance::CompositeParams{}, "composite");
  round_trip(perception::PersonPerceptionParams{}, "perception");
  round_trip(sim::WalkerParams{}, "walkers");
  prediction::TrackParams tracks;
  tracks.velocity_time_constant_s = INFINITY;  // documented: unweighted
  tracks.max_gap_s = 1.0 / 3.0;
  const prediction::TrackParams t = round_trip(tracks, "tracks");
  EXPECT_EQ(t.velocity_time_constant_s, INFINITY);
  EXPECT_EQ(t.max_gap_s, 1.0 / 3.0);  // all 17 digits
  perception::StaticMapParams map;
  map.hit_log_odds = 0.8473f;
  map.min_component_voxels = int64_t{1} << 40;
  const perception::StaticMapParams m = round_trip(map, "static_map");
  EXPECT_EQ(m.hit_log_odds, 0.8473f);
  EXPECT_EQ(m.min_component_voxels, int64_t{1} << 40);
  prediction::GpPredictorParams gp;
  EXPECT_EQ(round_trip(gp, "predictor").max_goal_bearing_rad, gp.max_goal_bearing_rad);
}

TEST(ParamsYaml, AFileChangesOnlyWhatItLists) {
  const std::string path = write_file("partial",
                                      "planner:\n  qc: 0.5\n  lm: {max_iterations: 7, "
                                      "linear_solver: dense}\n");
  const auto sections = read_params_yaml(path, {"planner", "predictor"});
  planning::PlannerParams q = planning::PlannerParams::point2d_example();
  from_tree(params_section(sections, "planner"), &q, path);
  EXPECT_EQ(q.qc, 0.5);
  EXPECT_EQ(q.lm.max_iterations, 7);
  EXPECT_EQ(q.lm.linear_solver, graph::LinearSolverType::kDense);
  EXPECT_EQ(q.check_inter, planning::PlannerParams::point2d_example().check_inter);
  prediction::GpPredictorParams p;
  from_tree(params_section(sections, "predictor"), &p, path);  // absent: nothing changes
  expect_same(to_tree(p), to_tree(prediction::GpPredictorParams{}));
}

void expect_refused(const std::string& name, const std::string& text, const std::string& fragment) {
  const std::string path = write_file(name, text);
  try {
    const auto sections = read_params_yaml(path, {"planner", "predictor"});
    planning::PlannerParams q;
    from_tree(params_section(sections, "planner"), &q, path + ": planner");
    prediction::GpPredictorParams p;
    from_tree(params_section(sections, "predictor"), &p, path + ": predictor");
    FAIL() << "no error for " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ParamsYaml, RefusesWhatItDoesNotKnowNamingTheKey) {
  expect_refused("section", "planer:\n  qc: 1\n", "unknown section 'planer'");
  expect_refused("key", "planner:\n  qcc: 1\n", "planner: unknown key 'qcc'; allowed: qc,");
  expect_refused("nested", "planner:\n  lm: {max_iteration: 3}\n",
                 "planner.lm: unknown key 'max_iteration'");
  expect_refused("number", "planner:\n  qc: fast\n", "planner.qc: 'fast' is not a number");
  expect_refused("int", "planner:\n  check_inter: 2.5\n", "check_inter: '2.5' is not an integer");
  expect_refused("bool", "predictor:\n  blend: yes please\n", "blend: 'yes please' is not true");
  expect_refused("enum", "planner:\n  lm: {linear_solver: qr}\n", "linear solver 'qr' is unknown");
  expect_refused("group", "planner:\n  lm: 3\n", "planner.lm: must be a group of keys");
  expect_refused("scalar", "planner:\n  qc: {a: 1}\n", "planner.qc: must be a value");
  expect_refused("complex", "planner:\n  ? [a, b]\n  : 1\n", "plain names");
  expect_refused("twice", "planner:\n  qc: 1\n  qc: 2\n", "appears twice");
  expect_refused("root", "- planner\n", "must be a map of sections");
  expect_refused("syntax", "planner: [\n", "not valid YAML");
}

}  // namespace
}  // namespace rhap::io
