#include "rhap/prediction/goals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// An Oxford-IHM-like walker: walks between stops at 1.2 m/s, pauses `pause_s` at each.
std::vector<TrackSample> walker(const std::vector<Vec2>& stops, double pause_s, double dt,
                                std::mt19937& rng) {
  std::normal_distribution<double> jitter(0.0, 0.02);
  std::vector<TrackSample> s;
  double t = 0.0;
  for (size_t g = 0; g + 1 < stops.size(); ++g) {
    for (double u = 0.0; u < pause_s; u += dt, t += dt)
      s.push_back({t, stops[g] + Vec2(jitter(rng), jitter(rng))});
    const Vec2 d = stops[g + 1] - stops[g];
    const int steps = static_cast<int>(d.norm() / (1.2 * dt));
    for (int k = 1; k < steps; ++k, t += dt)
      s.push_back({t, stops[g] + d * (static_cast<double>(k) / steps)});
  }
  return s;
}

TEST(Goals, DiscoversWhereWalkersPause) {
  std::mt19937 rng(5);
  GoalMap map = GoalMap::covering(Vec2(-3.55, -2.1), Vec2(3.55, 2.1));  // 7.1 x 4.2 m arena
  const std::vector<Vec2> goals = {{-2.5, -1.2}, {2.4, 1.3}, {0.3, -1.5}};
  map.observe(walker({goals[0], goals[1], goals[2], goals[0], goals[1], goals[2], goals[0]}, 4.0,
                     0.1, rng));
  const std::vector<Goal> found = map.goals();
  ASSERT_EQ(found.size(), 3u);
  double prior_sum = 0.0;
  for (const Vec2& g : goals) {
    double best = 1e9;
    for (const Goal& f : found) best = std::min(best, (f.position_m - g).norm());
    EXPECT_LT(best, 0.5) << "goal " << g.transpose();
  }
  for (const Goal& f : found) {
    EXPECT_TRUE(f.discovered);
    EXPECT_FALSE(f.semantic);
    prior_sum += f.prior;
  }
  EXPECT_NEAR(prior_sum, 1.0, 1e-12);
  EXPECT_EQ(map.visits().size(), Vec2i(15, 9));
  EXPECT_GT(map.max_visits(), 10.0);
}

TEST(Goals, AdjacentCellsMergeAtTheirWeightedMean) {
  const auto g = grid::GridGeometry2::make(Vec2i(10, 10), Vec2(0.25, 0.25), 0.5);
  GoalMap map(g);
  // Cells (2, 2) centre (1.25, 1.25): 6 visits; (3, 3) centre (1.75, 1.75) (diagonal): 4 visits;
  // (8, 8): 2 visits (below half of the max 6, not a goal).
  for (int k = 0; k < 6; ++k) map.observe(Vec2(1.25, 1.25), 0.0);
  for (int k = 0; k < 4; ++k) map.observe(Vec2(1.75, 1.8), 0.1);
  for (int k = 0; k < 2; ++k) map.observe(Vec2(4.25, 4.25), 0.0);
  map.observe(Vec2(4.25, 4.25), 0.5);  // too fast: not counted
  map.observe(Vec2(40, 40), 0.0);      // outside: counted apart
  EXPECT_EQ(map.outside_samples(), 1);
  EXPECT_EQ(map.counted_samples(), 12);
  EXPECT_EQ(map.visits().at(Vec2i(8, 8)), 2.0f);
  const std::vector<Goal> goals = map.goals();
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_NEAR((goals[0].position_m - Vec2(1.45, 1.45)).norm(), 0.0, 1e-12);  // (6·1.25+4·1.75)/10
  EXPECT_EQ(goals[0].visits, 10.0);
  EXPECT_EQ(goals[0].prior, 1.0);
}

TEST(Goals, PriorProportionalToVisits) {
  const auto g = grid::GridGeometry2::make(Vec2i(10, 10), Vec2(0.25, 0.25), 0.5);
  GoalMap map(g);
  for (int k = 0; k < 6; ++k) map.observe(Vec2(1.25, 1.25), 0.0);
  for (int k = 0; k < 4; ++k) map.observe(Vec2(4.25, 4.25), 0.0);
  const std::vector<double> prior = map.goal_priors();
  ASSERT_EQ(prior.size(), 2u);
  EXPECT_NEAR(prior[0], 0.6, 1e-12);
  EXPECT_NEAR(prior[1], 0.4, 1e-12);
}

TEST(Goals, OnlineUpdatesChangeTheGoals) {
  const auto g = grid::GridGeometry2::make(Vec2i(10, 10), Vec2(0.25, 0.25), 0.5);
  GoalMap map(g);
  EXPECT_TRUE(map.goals().empty());
  map.observe(Vec2(1.25, 1.25), 0.0);
  EXPECT_EQ(map.goals().size(), 1u);
  for (int k = 0; k < 5; ++k) map.observe(Vec2(4.25, 4.25), 0.0);
  // Now (1.25, 1.25) has 1 visit < 5/2: no longer a goal.
  const auto positions = map.goal_positions();
  ASSERT_EQ(positions.size(), 1u);
  EXPECT_NEAR((positions[0] - Vec2(4.25, 4.25)).norm(), 0.0, 1e-12);
  map.clear_visits();
  EXPECT_TRUE(map.goals().empty());
}

TEST(Goals, SemanticGoalsMergeOrJoin) {
  const auto g = grid::GridGeometry2::make(Vec2i(10, 10), Vec2(0.25, 0.25), 0.5);
  GoalMapParams p;
  p.semantic_relative_weight = 0.5;
  GoalMap map(g, p);
  // Without history the semantic goals share a uniform prior.
  map.set_semantic_goals({{1.0, 1.0}, {4.0, 0.5}});
  std::vector<Goal> goals = map.goals();
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0].prior, 0.5);
  EXPECT_TRUE(goals[0].semantic && !goals[0].discovered);
  // A discovered goal near the first semantic one absorbs it; the other joins with half the mean.
  for (int k = 0; k < 8; ++k) map.observe(Vec2(1.25, 1.25), 0.0);
  goals = map.goals();
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_TRUE(goals[0].discovered && goals[0].semantic);
  EXPECT_EQ(goals[0].visits, 8.0);
  EXPECT_FALSE(goals[1].discovered);
  EXPECT_EQ(goals[1].visits, 4.0);
  EXPECT_NEAR(goals[0].prior, 8.0 / 12.0, 1e-12);
  EXPECT_THROW(map.set_semantic_goals({{NAN, 0.0}}), Error);
}

TEST(Goals, TrackInputAndBadInput) {
  const auto g = grid::GridGeometry2::make(Vec2i(10, 10), Vec2(0.25, 0.25), 0.5);
  GoalMap map(g);
  map.observe(std::vector<TrackSample>{});               // empty: nothing
  map.observe(std::vector<TrackSample>{{0.0, {1, 1}}});  // one sample: no speed, skipped
  EXPECT_EQ(map.counted_samples(), 0);
  TrackHistory h;
  for (int k = 0; k < 5; ++k) h.add(0.1 * k, Vec2(2.0, 2.0));  // standing still
  map.observe(h);
  EXPECT_EQ(map.counted_samples(), 5);
  EXPECT_THROW(map.observe(Vec2(NAN, 1.0), 0.0), Error);
  EXPECT_THROW(map.observe(Vec2(1.0, 1.0), -1.0), Error);
  EXPECT_THROW(map.observe(std::vector<TrackSample>{{1.0, {1, 1}}, {0.5, {1, 1}}}), Error);
  GoalMapParams bad;
  bad.cell_size_m = 0.0;
  EXPECT_THROW(GoalMap::covering(Vec2(0, 0), Vec2(1, 1), bad), Error);
  EXPECT_THROW(GoalMap::covering(Vec2(0, 0), Vec2(-1, 1)), Error);  // inverted
  // Every track on one line (or one point): a box one cell wide on that axis.
  const GoalMap flat = GoalMap::covering(Vec2(0, 0), Vec2(0, 1));
  EXPECT_EQ(flat.visits().geometry().size, Vec2i(1, 2));
}

}  // namespace
}  // namespace rhap::prediction
