#include "rhap/prediction/gp_predictor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"
#include "rhap/prediction/baselines.h"

namespace rhap::prediction {
namespace {

// A person walking along +x at speed_mps, observed for 8 steps of 0.4 s ending at `end`.
ObservedTrack walking(const Vec2& end, const Vec2& velocity_mps, int id = 1) {
  ObservedTrack t;
  t.id = id;
  for (int k = 7; k >= 0; --k) t.positions_m.push_back(end - k * 0.4 * velocity_mps);
  return t;
}

PredictionScene one_person(const ObservedTrack& t) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.t_now_s = 10.0;
  s.people = {t};
  return s;
}

// The paper's method (one hypothesis, its softmax intention): these tests pin the GP mechanics.
GpPredictorParams paper() { return GpPredictorParams::paper_oxford_ihm(); }

std::shared_ptr<const distance::DistanceField2> box_field(const Box2& box) {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(240, 120), Vec2(-2.0, -3.0), 0.05), 0);
  grid::mark_box(occ, box);
  return std::make_shared<distance::GridDistanceField2>(
      distance::GridDistanceField2::from_occupancy(occ, distance::Outside::kFree));
}

TEST(GpPredictor, WithoutContextItIsConstantVelocity) {
  const PredictionScene scene = one_person(walking(Vec2(1, 2), Vec2(1.2, 0.3)));
  const Prediction gp = GpPredictor(paper()).predict(scene, 20);
  const Prediction cvm = CvmPredictor().predict(scene, 20);
  ASSERT_EQ(gp.size(), 1u);
  ASSERT_EQ(gp[0].size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_LT((gp[0][k] - cvm[0][k]).norm(), 1e-6) << k;
  const PersonPrediction p = GpPredictor(paper()).predict_person(scene, 0, 8.0);
  EXPECT_EQ(p.mode, PersonPrediction::Mode::kNoGoal);
}

TEST(GpPredictor, WalksToTheGoalAheadAndStaysThere) {
  PredictionScene scene = one_person(walking(Vec2(0, 0), Vec2(1.0, 0.0)));
  scene.goals_m = {Vec2(4.0, 0.0), Vec2(-4.0, 0.0)};
  const GpPredictor predictor(paper());
  const PersonPrediction p = predictor.predict_person(scene, 0, 8.0);
  ASSERT_EQ(p.mode, PersonPrediction::Mode::kGoal);
  EXPECT_EQ(p.goal_index, 0);
  EXPECT_NEAR(p.trajectory.duration_s(), 4.0, 1e-9);  // distance / speed
  EXPECT_LT((p.position_at(scene.t_now_s + 2.0) - Vec2(2.0, 0.0)).norm(), 1e-3);
  EXPECT_LT((p.position_at(scene.t_now_s + 4.0) - Vec2(4.0, 0.0)).norm(), 1e-2);
  EXPECT_LT((p.position_at(scene.t_now_s + 7.0) - Vec2(4.0, 0.0)).norm(), 1e-2);  // stays
  const Prediction steps = predictor.predict(scene, 20);
  EXPECT_LT((steps[0][19] - Vec2(4.0, 0.0)).norm(), 1e-2);
}

TEST(GpPredictor, BendsTowardsAGoalToTheSideKeepingItsStartVelocity) {
  PredictionScene scene = one_person(walking(Vec2(0, 0), Vec2(1.0, 0.0)));
  scene.goals_m = {Vec2(3.0, 1.5)};
  const PersonPrediction p = GpPredictor(paper()).predict_person(scene, 0, 8.0);
  ASSERT_EQ(p.mode, PersonPrediction::Mode::kGoal);
  // Start state honoured (σ = 1e-3), the end at the goal, y increasing monotonically.
  EXPECT_LT((p.trajectory.states.front().head<2>() - Vec2(0, 0)).norm(), 1e-2);
  EXPECT_LT((p.trajectory.states.front().tail<2>() - Vec2(1, 0)).norm(), 1e-2);
  EXPECT_LT((p.trajectory.states.back().head<2>() - Vec2(3.0, 1.5)).norm(), 1e-2);
  double y = -1;
  for (double t = 0; t <= p.trajectory.duration_s(); t += 0.2) {
    const Vec2 q = p.position_at(scene.t_now_s + t);
    EXPECT_GE(q.y(), y - 1e-6);
    y = q.y();
  }
  // Early on it is closer to constant velocity than to the straight line to the goal.
  const Vec2 early = p.position_at(scene.t_now_s + 0.4);
  const Vec2 line = Vec2(3.0, 1.5) * (0.4 / p.trajectory.duration_s());
  EXPECT_LT((early - Vec2(0.4, 0.0)).norm(), (early - line).norm() + 0.05);
}

TEST(GpPredictor, KeepsOutOfObstaclesThatConstantVelocityHits) {
  // Heading for the box's upper half: the obstacle hinges push the path over its top edge.
  PredictionScene scene = one_person(walking(Vec2(0, 0.25), Vec2(1.0, 0.0)));
  scene.obstacles = box_field(Box2{Vec2(3.0, -0.5), Vec2(3.6, 0.5)});
  const Prediction cvm = CvmPredictor().predict(scene, 20);
  const Prediction gp = GpPredictor(paper()).predict(scene, 20);
  double cvm_min = INFINITY, gp_min = INFINITY;
  for (int k = 0; k < 20; ++k) {
    cvm_min = std::min(cvm_min, scene.obstacles->distance(cvm[0][k]));
    gp_min = std::min(gp_min, scene.obstacles->distance(gp[0][k]));
  }
  EXPECT_LT(cvm_min, 0.0);
  EXPECT_GT(gp_min, 0.0);
}

TEST(GpPredictor, GivesWayToTheRobotOnlyWhenTheRobotFactorIsOn) {
  PredictionScene scene = one_person(walking(Vec2(0, 0.05), Vec2(1.0, 0.0)));
  scene.robot_positions_m.assign(25, Vec2(2.0, 0.0));  // the robot stands in the way
  GpPredictorParams on = paper();
  GpPredictorParams off = paper();
  off.use_robot = false;
  const Prediction with = GpPredictor(on).predict(scene, 20);
  const Prediction without = GpPredictor(off).predict(scene, 20);
  double with_min = INFINITY, without_min = INFINITY;
  for (int k = 0; k < 20; ++k) {
    with_min = std::min(with_min, (with[0][k] - Vec2(2, 0)).norm());
    without_min = std::min(without_min, (without[0][k] - Vec2(2, 0)).norm());
  }
  EXPECT_LT(without_min, 0.1);
  EXPECT_GT(with_min, 0.5);
}

TEST(GpPredictor, StandsStillWithOneSampleOrTooSlow) {
  PredictionScene one = one_person(ObservedTrack{3, {Vec2(1, 1)}});
  const PersonPrediction a = GpPredictor(paper()).predict_person(one, 0, 8.0);
  EXPECT_EQ(a.mode, PersonPrediction::Mode::kStationary);
  EXPECT_EQ(a.position_at(20.0), Vec2(1, 1));
  const PredictionScene slow = one_person(walking(Vec2(1, 1), Vec2(0.05, 0.0)));
  const Prediction p = GpPredictor(paper()).predict(slow, 5);
  for (const Vec2& q : p[0]) EXPECT_EQ(q, Vec2(1, 1));
}

TEST(GpPredictor, SkipsGoalsHereOrInsideObstaclesAndCountsThem) {
  PredictionScene scene = one_person(walking(Vec2(0, 0.1), Vec2(1.0, 0.0)));
  scene.obstacles = box_field(Box2{Vec2(3.0, -0.5), Vec2(3.6, 0.5)});
  scene.goals_m = {Vec2(3.3, 0.0), Vec2(0.2, 0.1), Vec2(5.0, 2.0)};
  const PersonPrediction p = GpPredictor(paper()).predict_person(scene, 0, 8.0);
  EXPECT_EQ(p.goals_in_obstacles, 1);
  EXPECT_EQ(p.goals_too_close, 1);
  ASSERT_EQ(p.candidate_goals, std::vector<int>{2});
  EXPECT_EQ(p.goal_index, 2);
}

TEST(GpPredictor, LowConfidenceOrNoIntentionDropsTheGoalFactor) {
  PredictionScene scene = one_person(walking(Vec2(0, 0), Vec2(1.0, 0.0)));
  scene.goals_m = {Vec2(4.0, 1.0), Vec2(4.0, -1.0)};  // symmetric: posterior ½ each
  GpPredictorParams strict = paper();
  strict.intention.min_probability = 0.6;
  EXPECT_EQ(GpPredictor(strict).predict_person(scene, 0, 8.0).mode,
            PersonPrediction::Mode::kNoGoal);
  GpPredictorParams no_intent = paper();
  no_intent.use_goals = false;
  const PersonPrediction p = GpPredictor(no_intent).predict_person(scene, 0, 8.0);
  EXPECT_EQ(p.mode, PersonPrediction::Mode::kNoGoal);
  EXPECT_TRUE(p.candidate_goals.empty());
  GpPredictorParams facing = paper();
  facing.max_goal_bearing_rad = 0.1;  // both goals are ~0.25 rad off the heading
  const PersonPrediction q = GpPredictor(facing).predict_person(scene, 0, 8.0);
  EXPECT_EQ(q.mode, PersonPrediction::Mode::kNoGoal);
  EXPECT_TRUE(q.goal_refused_bearing);
}

TEST(GpPredictor, PositionsAtAnyTimeInterpolateTheSupports) {
  PredictionScene scene = one_person(walking(Vec2(0, 0), Vec2(1.0, 0.0)));
  scene.goals_m = {Vec2(3.0, 1.5)};
  const PersonPrediction p = GpPredictor(paper()).predict_person(scene, 0, 8.0);
  for (int k = 0; k < p.trajectory.size(); ++k)
    EXPECT_LT((p.position_at(p.trajectory.time(k)) - p.trajectory.states[k].head<2>()).norm(),
              k + 1 < p.trajectory.size() ? 5e-3 : 0.1)
        << k;  // the path is sampled every 0.1 s (at arrival: within one sample's walk)
  // Between supports: continuous (no jumps bigger than speed × small step).
  for (double t = 10.0; t < 10.0 + p.trajectory.duration_s(); t += 0.01)
    EXPECT_LT((p.position_at(t + 0.01) - p.position_at(t)).norm(), 0.03);
  // Before the start: the start.
  EXPECT_EQ(p.position_at(0.0), p.position_at(10.0));
}

TEST(GpPredictor, APersonOutsideTheMapWalksOnUnhindered) {
  // The map covers x ∈ [−2, 10], y ∈ [−3, 3]; the person walks at y = 5, outside it, along +x.
  PredictionScene scene = one_person(walking(Vec2(0, 5), Vec2(1.0, 0.0)));
  scene.obstacles = box_field(Box2{Vec2(3.0, -0.5), Vec2(3.6, 0.5)});
  const Prediction gp = GpPredictor(paper()).predict(scene, 20);
  const Prediction cvm = CvmPredictor().predict(scene, 20);
  for (int k = 0; k < 20; ++k) EXPECT_LT((gp[0][k] - cvm[0][k]).norm(), 1e-6) << k;
}

TEST(GpPredictor, BadInputIsAnError) {
  PredictionScene empty = one_person(ObservedTrack{4, {}});
  EXPECT_THROW(GpPredictor().predict(empty, 5), Error);
  PredictionScene nan = one_person(walking(Vec2(0, 0), Vec2(1, 0)));
  nan.people[0].positions_m[3].x() = NAN;
  EXPECT_THROW(GpPredictor().predict(nan, 5), Error);
  PredictionScene bad_goal = one_person(walking(Vec2(0, 0), Vec2(1, 0)));
  bad_goal.goals_m = {Vec2(NAN, 0)};
  EXPECT_THROW(GpPredictor().predict(bad_goal, 5), Error);
  GpPredictorParams p;
  p.qc = 0.0;
  EXPECT_THROW(GpPredictor{p}, Error);
  p = GpPredictorParams();
  p.max_intervals = 0;
  EXPECT_THROW(GpPredictor{p}, Error);
  EXPECT_THROW(GpPredictor().predict(nan, -1), Error);
}

TEST(GpPredictor, APersonWhoJustSetOffIsWalkedTowardsThePreferredSpeed) {
  // Two samples 0.4 s apart at 0.6 m/s towards a goal 6 m ahead: still accelerating.
  PredictionScene scene = one_person(ObservedTrack{1, {Vec2(-0.24, 0.0), Vec2(0.0, 0.0)}});
  scene.goals_m = {Vec2(6.0, 0.0)};
  GpPredictorParams params = paper();
  const PersonPrediction off = GpPredictor(params).predict_person(scene, 0, 8.0);
  params.speed_prior = SpeedPriorParams{};
  const PersonPrediction on = GpPredictor(params).predict_person(scene, 0, 8.0);
  ASSERT_EQ(off.mode, PersonPrediction::Mode::kGoal);
  ASSERT_EQ(on.mode, PersonPrediction::Mode::kGoal);
  EXPECT_NEAR(off.trajectory.duration_s(), 6.0 / 0.6, 1e-6);
  const double s = prior_adjusted_speed(0.6, 0.4, params.speed_prior);  // 0.75·1.3 + 0.25·0.6
  EXPECT_NEAR(s, 1.125, 1e-12);
  EXPECT_NEAR(on.trajectory.duration_s(), 6.0 / s, 1e-6);
  EXPECT_NEAR(on.velocity_mps.x(), s, 1e-9);
  // A full 3.2 s history is not changed, and a standing person stays standing.
  PredictionScene full = one_person(walking(Vec2(0, 0), Vec2(0.6, 0.0)));
  full.goals_m = scene.goals_m;
  EXPECT_NEAR(GpPredictor(params).predict_person(full, 0, 8.0).trajectory.duration_s(),
              GpPredictor(paper()).predict_person(full, 0, 8.0).trajectory.duration_s(), 1e-9);
  PredictionScene still = one_person(ObservedTrack{1, {Vec2(0.0, 0.0), Vec2(0.01, 0.0)}});
  still.goals_m = scene.goals_m;
  EXPECT_EQ(GpPredictor(params).predict_person(still, 0, 8.0).mode,
            PersonPrediction::Mode::kStationary);
}

TEST(GpPredictor, ASpeedChangeUnderWayCarriesOnAlongTheSamePath) {
  // Slowing from 1.0 to 0.6 m/s over the last steps, walking along +x past a wall at y = 1:
  // the prediction is the constant-velocity path re-timed by w(t) (speed_trend.h).
  ObservedTrack t{1, {}};
  double x = 0.0;
  for (double s : {1.0, 1.0, 1.0, 1.0, 1.0, 0.8, 0.6}) {
    t.positions_m.push_back(Vec2(x, 0.0));
    x += 0.4 * s;
  }
  t.positions_m.push_back(Vec2(x, 0.0));
  PredictionScene scene = one_person(t);
  scene.obstacles = box_field(Box2{Vec2(-2.0, 1.0), Vec2(10.0, 2.0)});
  GpPredictorParams params = paper();
  const PersonPrediction plain = GpPredictor(params).predict_person(scene, 0, 4.8);
  params.speed_trend = SpeedTrendParams{};  // τ = 1 s, k = 3
  const PersonPrediction slowing = GpPredictor(params).predict_person(scene, 0, 4.8);
  const SpeedTrend trend = observe_speed_trend(t.positions_m, 0.4, 0.1, params.speed_trend);
  ASSERT_TRUE(trend.active());
  EXPECT_NEAR(trend.accel_mps2(), (0.6 - 1.0) / 0.8, 1e-9);
  for (double dt : {0.4, 1.6, 3.2, 4.8}) {
    const Vec2 expected = plain.position_at(scene.t_now_s + trend.warped_s(dt));
    EXPECT_LT((slowing.position_at(scene.t_now_s + dt) - expected).norm(), 1e-6) << dt;
    EXPECT_LT(slowing.position_at(scene.t_now_s + dt).x(),
              plain.position_at(scene.t_now_s + dt).x());
    EXPECT_GT(scene.obstacles->distance(slowing.position_at(scene.t_now_s + dt), nullptr), 0.0);
  }
  // Walking at a constant speed, the trend changes nothing.
  PredictionScene steady = one_person(walking(Vec2(0, 0), Vec2(0.9, 0.2)));
  const PersonPrediction a = GpPredictor(paper()).predict_person(steady, 0, 4.8);
  const PersonPrediction b = GpPredictor(params).predict_person(steady, 0, 4.8);
  for (double dt : {0.4, 2.0, 4.8})
    EXPECT_LT((a.position_at(steady.t_now_s + dt) - b.position_at(steady.t_now_s + dt)).norm(),
              1e-9);
}

TEST(GpPredictor, APersonTurningGoesOnTurningWithoutAGoal) {
  // Walking at 1 m/s and turning left at 0.5 rad/s: "none" curves left of constant velocity, by
  // the turn trend (turn_trend.h) on the constant-velocity path.
  ObservedTrack t{1, {}};
  Vec2 p(0.0, 0.0);
  double heading = 0.0;
  for (int k = 0; k < 8; ++k) {
    t.positions_m.push_back(p);
    heading += 0.5 * 0.4;
    p += 0.4 * Vec2(std::cos(heading), std::sin(heading));
  }
  const PredictionScene scene = one_person(t);
  GpPredictorParams params = paper();
  const PersonPrediction straight = GpPredictor(params).predict_person(scene, 0, 4.8);
  params.turn_trend = TurnTrendParams{};
  const PersonPrediction turning = GpPredictor(params).predict_person(scene, 0, 4.8);
  const double omega = observe_turn_rate(t.positions_m, 0.4, params.turn_trend);
  EXPECT_NEAR(omega, 0.5, 1e-9);
  std::vector<Vec2> expected = straight.path.positions_m;
  turn_path(expected, straight.path.dt_s, omega, params.turn_trend.tau_s);
  ASSERT_EQ(turning.path.positions_m.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_LT((turning.path.positions_m[k] - expected[k]).norm(), 1e-9) << k;
  // Left of the straight path, relative to the last heading.
  const Vec2 dir = (t.positions_m.back() - t.positions_m[6]).normalized();
  const Vec2 off =
      turning.position_at(scene.t_now_s + 4.8) - straight.position_at(scene.t_now_s + 4.8);
  EXPECT_GT(dir.x() * off.y() - dir.y() * off.x(), 0.1);
}

TEST(GpPredictor, PaperPresets) {
  EXPECT_EQ(GpPredictorParams::paper_oxford_ihm().qc, 0.2);
  EXPECT_EQ(GpPredictorParams::paper_thor().qc, 0.05);
  const GpPredictorParams p;
  EXPECT_EQ(p.obstacle_sigma, 0.1);
  EXPECT_EQ(p.obstacle_epsilon_m, 0.4);
  EXPECT_EQ(p.robot_epsilon_m, 0.8);
  EXPECT_EQ(p.robot_sigma, p.obstacle_sigma);
  EXPECT_EQ(p.lm.lambda_initial, 0.01);
  EXPECT_EQ(p.intention.lambda_per_rad, 1.0);
  EXPECT_EQ(p.speed_prior.full_history_s, 1.6);
  EXPECT_EQ(GpPredictorParams::paper_oxford_ihm().speed_prior.full_history_s, 0.0);
  EXPECT_EQ(p.speed_trend.tau_s, 1.0);
  EXPECT_EQ(GpPredictorParams::paper_oxford_ihm().speed_trend.tau_s, 0.0);
  EXPECT_EQ(p.turn_trend.tau_s, 0.5);
  EXPECT_EQ(GpPredictorParams::paper_oxford_ihm().turn_trend.tau_s, 0.0);
}

}  // namespace
}  // namespace rhap::prediction
