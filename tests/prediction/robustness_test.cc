// The predictor with its shipped defaults on generated data: a person heading for a place that
// is not in the goal list stays close to CVM; every prediction in the five simulation scenarios
// stays in free space; and a problem's future cannot change its prediction.
#include <gtest/gtest.h>

#include <filesystem>

#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/scenario.h"
#include "rhap/io/scene.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/causal_goals.h"
#include "rhap/prediction/geodesic.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/sim/arena.h"
#include "rhap/sim/walker_dataset.h"

namespace rhap::prediction {
namespace {

ObservedTrack walking(const Vec2& end, const Vec2& velocity_mps) {
  ObservedTrack t;
  t.id = 1;
  for (int k = 7; k >= 0; --k) t.positions_m.push_back(end - k * 0.4 * velocity_mps);
  return t;
}

TEST(Robustness, APersonHeadingForAPlaceNotInTheGoalListStaysCloseToCvm) {
  PredictionScene scene;
  scene.dt_s = 0.4;
  scene.t_now_s = 5.0;
  scene.people = {walking(Vec2(0, 0), Vec2(1.2, 0.0))};
  scene.goals_m = {Vec2(0.5, 6.0), Vec2(-5.0, 1.0), Vec2(1.0, -6.0)};  // none ahead
  const Prediction cvm = CvmPredictor().predict(scene, 12);
  const GpPredictor rhap;
  const PersonPrediction p = rhap.predict_person(scene, 0, 4.8);
  EXPECT_GT(p.posterior.none, 0.9);
  const Prediction mine = rhap.predict(scene, 12);
  for (int k = 0; k < 12; ++k) EXPECT_LT((mine[0][k] - cvm[0][k]).norm(), 0.25) << k;
  // With a goal straight ahead the same person is predicted to walk to it and stop.
  // With a goal straight ahead the same person is pulled towards stopping there.
  scene.goals_m.push_back(Vec2(3.0, 0.0));
  const Prediction to_goal = rhap.predict(scene, 12);
  EXPECT_LT((to_goal[0][11] - Vec2(3.0, 0.0)).norm(), (cvm[0][11] - Vec2(3.0, 0.0)).norm() - 1.0);
}

grid::Grid<float, 2> sdf_of(const io::Scene& scene) {
  return distance::signed_distance(io::rasterise2(scene));
}

TEST(Robustness, EveryPredictionInTheSimulationScenariosStaysInFreeSpace) {
  const std::string dir = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios";
  int scenarios = 0;
  long positions = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const io::Scenario sc = io::read_scenario(entry.path().string());
    const grid::Grid<float, 2> sdf = sdf_of(sc.scene);
    auto field = std::make_shared<distance::GridDistanceField2>(sdf, distance::Outside::kFree);
    // Walkers going between the scenario's person goals and route points.
    std::vector<Vec2> goals = sc.person_goals_m;
    for (const io::ScenarioPerson& person : sc.people)
      for (const Vec2& r : person.route_m) goals.push_back(r);
    sim::WalkerDatasetParams wp;
    wp.duration_s = 60.0;
    const sim::WalkerDataset d = sim::generate_walker_dataset(sdf, goals, wp, 5);
    ProtocolParams protocol = ProtocolParams::atlas_causal();
    protocol.resampling = Resampling::kLinear;
    const std::vector<PredictionProblem> problems = extract_problems(d.dataset, protocol, 20);
    // The defaults, and the paper's method that the predictive planner runs.
    const GpPredictor rhap, paper(GpPredictorParams::paper_oxford_ihm());
    const Vec2 lo = sdf.geometry().first_centre_m(), hi = sdf.geometry().last_centre_m();
    const auto paths = std::make_shared<GoalGeodesics>(field, sdf.geometry().min_corner_m(),
                                                       sdf.geometry().max_corner_m());
    for (const GpPredictor* predictor : {&rhap, &paper})
      for (PredictionProblem pb : problems) {
        pb.scene.goals_m = goals;
        pb.scene.obstacles = field;
        pb.scene.goal_paths = paths;
        for (size_t i = 0; i < pb.scene.people.size(); ++i) {
          const PersonPrediction p = predictor->predict_person(pb.scene, i, 8.0);
          const double d0 = field->distance(p.start_m, nullptr);
          for (const SampledPath* path : {&p.path}) {
            for (const Vec2& q : path->positions_m) {
              ++positions;
              EXPECT_GE(field->distance(q, nullptr), std::min(0.0, d0) - 1e-6)
                  << sc.name << " t " << pb.scene.t_now_s << " at " << q.transpose();
              EXPECT_TRUE((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all())
                  << sc.name << " outside the map at " << q.transpose();
            }
          }
          for (const PredictedHypothesis& h : p.hypotheses)
            for (const Vec2& q : h.path.positions_m)
              EXPECT_GE(field->distance(q, nullptr), std::min(0.0, d0) - 1e-6) << sc.name;
        }
      }
    ++scenarios;
  }
  EXPECT_EQ(scenarios, 5);
  EXPECT_GT(positions, 20000);
}

TEST(Robustness, AProblemsFutureCannotChangeItsPrediction) {
  const grid::Grid<float, 2> sdf = sdf_of(sim::oxford_ihm_arena());
  auto field = std::make_shared<distance::GridDistanceField2>(sdf, distance::Outside::kFree);
  sim::WalkerDatasetParams wp;
  wp.duration_s = 120.0;
  wp.sample_period_s = 0.4;  // on the protocol grid: resampling reads no later sample
  const sim::WalkerDataset d = sim::generate_walker_dataset(sdf, sim::oxford_ihm_goals(), wp, 9);
  ProtocolParams protocol = ProtocolParams::atlas_causal();
  protocol.resampling = Resampling::kLinear;
  const Vec2 lo(-3.0, -4.0), hi(3.0, 5.0);
  const std::vector<PredictionProblem> problems = extract_problems(d.dataset, protocol, 12);
  ASSERT_GT(problems.size(), 40u);
  const GpPredictor rhap;
  int checked = 0;
  for (size_t pi = 20; pi < problems.size(); pi += problems.size() / 4) {
    const double t_now = problems[pi].scene.t_now_s;
    // Another future: everyone after t_now walks somewhere else.
    Dataset other = d.dataset;
    for (TrackRecord& t : other.tracks)
      for (size_t k = 0; k < t.times_s.size(); ++k)
        if (t.times_s[k] > t_now + 1e-6) t.positions_m[k] = Vec2(0.3 * k, -0.2 * k);
    const std::vector<PredictionProblem> changed = extract_problems(other, protocol, 12);
    const CausalGoalDiscovery a(d.dataset, lo, hi), b(other, lo, hi);
    bool found = false;
    for (const PredictionProblem& pc : changed) {
      if (pc.first_step != problems[pi].first_step) continue;
      found = true;
      PredictionScene sa = problems[pi].scene, sb = pc.scene;
      a.apply(sa);
      b.apply(sb);
      sa.obstacles = sb.obstacles = field;
      EXPECT_EQ(sa.goals_m, sb.goals_m);
      EXPECT_EQ(sa.goal_prior, sb.goal_prior);
      ASSERT_EQ(sa.people.size(), sb.people.size());
      const Prediction pa = rhap.predict(sa, 12), pb = rhap.predict(sb, 12);
      for (size_t i = 0; i < pa.size(); ++i)
        for (int k = 0; k < 12; ++k) EXPECT_LT((pa[i][k] - pb[i][k]).norm(), 1e-6);
      ++checked;
    }
    EXPECT_TRUE(found) << "t_now " << t_now;
    // The futures do differ.
    for (const PredictionProblem& pc : changed) {
      if (pc.first_step == problems[pi].first_step) {
        EXPECT_GT((pc.futures_m[0].back() - problems[pi].futures_m[0].back()).norm(), 0.1);
      }
    }
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace rhap::prediction
