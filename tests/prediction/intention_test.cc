#include "rhap/prediction/intention.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

std::vector<Vec2> walk_x(int n, double step) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) p.push_back(Vec2(k * step, 0.0));
  return p;
}

TEST(Intention, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);  // (−π, π]
  EXPECT_NEAR(wrap_angle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
}

TEST(Intention, GoalAheadWinsOverGoalBehindAndToTheSide) {
  const IntentionRecogniser rec;
  const std::vector<Vec2> goals = {{-5, 0}, {10, 0.5}, {2, 6}};  // behind, ahead, left
  const IntentionEstimate e = rec.estimate(walk_x(6, 0.4), 0.4, goals);
  ASSERT_EQ(e.status, IntentionEstimate::Status::kOk);
  EXPECT_EQ(e.goal_index, 1);
  EXPECT_EQ(e.steps_used, 5);
  EXPECT_GT(e.posterior[2], e.posterior[0]);  // the side goal beats the one behind
  EXPECT_NEAR(std::abs(e.mean_relative_bearing_rad[0]), M_PI, 1e-12);
  // p ∝ exp(−λ|δθ̄|) with a uniform prior.
  double z = 0;
  for (double b : e.mean_relative_bearing_rad) z += std::exp(-std::abs(b));
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(e.likelihood[k], std::exp(-std::abs(e.mean_relative_bearing_rad[k])) / z, 1e-12);
    EXPECT_NEAR(e.posterior[k], e.likelihood[k], 1e-12);
  }
}

TEST(Intention, LeftAndRightAreSymmetric) {
  const IntentionRecogniser rec;
  const IntentionEstimate e = rec.estimate(walk_x(6, 0.4), 0.4, {{5, 3}, {5, -3}});
  EXPECT_NEAR(e.posterior[0], 0.5, 1e-12);
  EXPECT_NEAR(e.mean_relative_bearing_rad[0], -e.mean_relative_bearing_rad[1], 1e-12);
}

TEST(Intention, PriorShiftsThePosterior) {
  const IntentionRecogniser rec;
  const std::vector<Vec2> goals = {{5, 3}, {5, -3}};
  const IntentionEstimate e = rec.estimate(walk_x(6, 0.4), 0.4, goals, {3.0, 1.0});
  EXPECT_NEAR(e.posterior[0], 0.75, 1e-12);  // equal likelihoods: posterior = normalised prior
  EXPECT_EQ(e.goal_index, 0);
  EXPECT_NEAR(e.goal_probability, 0.75, 1e-12);
}

TEST(Intention, AveragesTheLastNSteps) {
  // The person walked +y, then turned to +x for the last two steps; goals ahead on each axis.
  std::vector<Vec2> p = {{0, 0}, {0, 0.4}, {0, 0.8}, {0, 1.2}, {0.4, 1.2}, {0.8, 1.2}};
  const std::vector<Vec2> goals = {{10, 1.2}, {0, 11}};
  IntentionParams two;
  two.history_steps = 2;
  EXPECT_EQ(IntentionRecogniser(two).estimate(p, 0.4, goals).goal_index, 0);
  IntentionParams five;
  five.history_steps = 5;
  const IntentionEstimate e5 = IntentionRecogniser(five).estimate(p, 0.4, goals);
  EXPECT_EQ(e5.steps_used, 5);
  EXPECT_EQ(e5.goal_index, 1);  // three of five steps went +y
}

TEST(Intention, CircularMeanHandlesGoalsDirectlyBehind) {
  // Zig-zag walk away from a goal behind: its bearings alternate around ±π.
  std::vector<Vec2> p = {{0, 0}, {0.4, 0.05}, {0.8, -0.05}, {1.2, 0.05}, {1.6, -0.05}};
  const std::vector<Vec2> goals = {{-10, 0}, {1.6, 5}};
  const IntentionEstimate circ = IntentionRecogniser().estimate(p, 0.4, goals);
  EXPECT_GT(std::abs(circ.mean_relative_bearing_rad[0]), 3.0);
  EXPECT_EQ(circ.goal_index, 1);
  IntentionParams lin;
  lin.circular_mean = false;  // the arithmetic mean cancels +π and −π to about 0
  const IntentionEstimate arith = IntentionRecogniser(lin).estimate(p, 0.4, goals);
  EXPECT_LT(std::abs(arith.mean_relative_bearing_rad[0]), 1.0);
}

TEST(Intention, StandingStillGivesThePriorAndNoGoal) {
  const IntentionRecogniser rec;
  std::vector<Vec2> still(6, Vec2(1, 1));
  still[3] += Vec2(0.01, 0);  // jitter below 0.1 m/s
  const IntentionEstimate e = rec.estimate(still, 0.4, {{5, 5}, {-5, 0}}, {1.0, 3.0});
  EXPECT_EQ(e.status, IntentionEstimate::Status::kNoHeading);
  EXPECT_FALSE(e.has_goal());
  ASSERT_EQ(e.posterior.size(), 2u);
  EXPECT_NEAR(e.posterior[1], 0.75, 1e-12);
  EXPECT_TRUE(e.likelihood.empty());
}

TEST(Intention, ShortHistoriesAndNoGoals) {
  const IntentionRecogniser rec;
  const IntentionEstimate one = rec.estimate({Vec2(0, 0)}, 0.4, {{1, 1}});
  EXPECT_EQ(one.status, IntentionEstimate::Status::kTooShort);
  EXPECT_EQ(one.posterior, std::vector<double>{1.0});
  EXPECT_FALSE(one.has_goal());
  EXPECT_EQ(rec.estimate({}, 0.4, {{1, 1}}).status, IntentionEstimate::Status::kTooShort);
  const IntentionEstimate none = rec.estimate(walk_x(5, 0.4), 0.4, {});
  EXPECT_EQ(none.status, IntentionEstimate::Status::kNoGoals);
  EXPECT_TRUE(none.posterior.empty());
  // Two samples are enough for one heading.
  EXPECT_EQ(rec.estimate(walk_x(2, 0.4), 0.4, {{5, 0}, {0, 5}}).goal_index, 0);
}

TEST(Intention, LowConfidenceRefusesAGoal) {
  IntentionParams p;
  p.min_probability = 0.9;
  const IntentionEstimate e =
      IntentionRecogniser(p).estimate(walk_x(6, 0.4), 0.4, {{5, 3}, {5, -3}});
  EXPECT_EQ(e.status, IntentionEstimate::Status::kLowConfidence);
  EXPECT_FALSE(e.has_goal());
  EXPECT_NEAR(e.goal_probability, 0.5, 1e-12);
}

TEST(Intention, LargeLambdaDoesNotUnderflow) {
  IntentionParams p;
  p.lambda_per_rad = 1000.0;
  // The prior is zero on the goal ahead; the others are behind, (−5, −2) a little less so.
  const IntentionEstimate e = IntentionRecogniser(p).estimate(
      walk_x(6, 0.4), 0.4, {{10, 0}, {-5, 1}, {-5, -2}}, {0.0, 0.5, 0.5});
  ASSERT_EQ(e.status, IntentionEstimate::Status::kOk);
  EXPECT_EQ(e.goal_index, 2);
  EXPECT_NEAR(e.posterior[0] + e.posterior[1] + e.posterior[2], 1.0, 1e-12);
}

TEST(Intention, SceneOverloadAndBadInput) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back({1, walk_x(6, 0.4)});
  s.goals_m = {{10, 0}, {0, 10}};
  const IntentionRecogniser rec;
  EXPECT_EQ(rec.estimate(s, 0).goal_index, 0);
  EXPECT_THROW(rec.estimate(s, 1), Error);
  std::vector<Vec2> nan_walk = walk_x(4, 0.4);
  nan_walk[1].y() = NAN;
  EXPECT_THROW(rec.estimate(nan_walk, 0.4, s.goals_m), Error);
  EXPECT_THROW(rec.estimate(walk_x(4, 0.4), 0.4, {{NAN, 0}}), Error);
  EXPECT_THROW(rec.estimate(walk_x(4, 0.4), 0.0, s.goals_m), Error);
  EXPECT_THROW(rec.estimate(walk_x(4, 0.4), 0.4, s.goals_m, {1.0}), Error);        // size
  EXPECT_THROW(rec.estimate(walk_x(4, 0.4), 0.4, s.goals_m, {0.0, 0.0}), Error);   // sum 0
  EXPECT_THROW(rec.estimate(walk_x(4, 0.4), 0.4, s.goals_m, {-1.0, 2.0}), Error);  // negative
  IntentionParams bad;
  bad.history_steps = 0;
  EXPECT_THROW(IntentionRecogniser{bad}, Error);
}

}  // namespace
}  // namespace rhap::prediction
