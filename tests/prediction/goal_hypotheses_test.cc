#include "rhap/prediction/goal_hypotheses.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

std::vector<Vec2> walking_x(int n = 8) {
  std::vector<Vec2> x;
  for (int k = 0; k < n; ++k) x.push_back(Vec2(0.5 * k, 0.0));
  return x;
}

double sum(const GoalPosterior& p) {
  double s = p.none;
  for (double g : p.goal) s += g;
  return s;
}

TEST(GoalHypotheses, AGoalAheadIsLikelyAndNoneIsNot) {
  const GoalPosterior p =
      goal_posterior(walking_x(), 0.4, {Vec2(10, 0), Vec2(0, 10)}, {}, GoalHypothesisParams{});
  ASSERT_EQ(p.goal.size(), 2u);
  EXPECT_GT(p.goal[0], 0.7);
  EXPECT_GT(p.goal[0], 100.0 * p.goal[1]);
  EXPECT_LT(p.none, 0.3);
  EXPECT_NEAR(sum(p), 1.0, 1e-12);
}

TEST(GoalHypotheses, WalkingTowardsNoGoalMakesNoneMostProbable) {
  // Goals to the side and behind: the person heads for a place not in the list.
  const GoalPosterior p =
      goal_posterior(walking_x(), 0.4, {Vec2(3.5, 8), Vec2(-5, 0)}, {}, GoalHypothesisParams{});
  EXPECT_GT(p.none, 0.6);
  EXPECT_GT(p.none, p.goal[0]);
  EXPECT_NEAR(sum(p), 1.0, 1e-12);
}

TEST(GoalHypotheses, PriorsWeighTheGoalsAndNoneHasItsOwn) {
  GoalHypothesisParams hp;
  hp.none_prior = 0.0;
  const GoalPosterior a = goal_posterior(walking_x(), 0.4, {Vec2(10, 1), Vec2(10, -1)}, {}, hp);
  EXPECT_NEAR(a.goal[0], a.goal[1], 1e-12);
  EXPECT_EQ(a.none, 0.0);
  const GoalPosterior b =
      goal_posterior(walking_x(), 0.4, {Vec2(10, 1), Vec2(10, -1)}, {3.0, 1.0}, hp);
  EXPECT_NEAR(b.goal[0] / b.goal[1], 3.0, 1e-9);
}

TEST(GoalHypotheses, WithoutAHeadingThePosteriorIsThePrior) {
  const GoalPosterior p = goal_posterior({Vec2(1, 1), Vec2(1, 1)}, 0.4, {Vec2(5, 0), Vec2(0, 5)},
                                         {1.0, 3.0}, GoalHypothesisParams{});
  EXPECT_FALSE(p.has_heading());
  EXPECT_NEAR(p.none, 0.7, 1e-12);
  EXPECT_NEAR(p.goal[1], 0.3 * 0.75, 1e-12);
  const GoalPosterior none = goal_posterior(walking_x(), 0.4, {}, {}, GoalHypothesisParams{});
  EXPECT_EQ(none.none, 1.0);
  EXPECT_TRUE(none.goal.empty());
}

TEST(GoalHypotheses, BadInputIsAnError) {
  GoalHypothesisParams bad;
  bad.none_prior = 1.5;
  EXPECT_THROW(goal_posterior(walking_x(), 0.4, {Vec2(1, 0)}, {}, bad), Error);
  bad = GoalHypothesisParams{};
  bad.lambda_per_rad = 0.0;
  EXPECT_THROW(goal_posterior(walking_x(), 0.4, {Vec2(1, 0)}, {}, bad), Error);
  EXPECT_THROW(goal_posterior(walking_x(), 0.4, {Vec2(1, 0)}, {1.0, 2.0}, {}), Error);
  EXPECT_THROW(goal_posterior({Vec2(NAN, 0)}, 0.4, {Vec2(1, 0)}, {}, {}), Error);
}

}  // namespace
}  // namespace rhap::prediction
