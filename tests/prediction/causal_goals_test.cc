#include "rhap/prediction/causal_goals.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// A person pausing 4 s at (1, 1) from t = 0, then walking; later one pausing at (6, 1) from t = 20.
Dataset two_pauses() {
  Dataset d;
  TrackRecord a{1, {}, {}}, b{2, {}, {}};
  for (int k = 0; k <= 40; ++k) {
    a.times_s.push_back(0.1 * k);
    a.positions_m.push_back(Vec2(1.0 + 0.001 * k, 1.0));
  }
  for (int k = 1; k <= 20; ++k) {
    a.times_s.push_back(4.0 + 0.1 * k);
    a.positions_m.push_back(Vec2(1.0 + 0.12 * k, 1.0));
  }
  for (int k = 0; k <= 40; ++k) {
    b.times_s.push_back(20.0 + 0.1 * k);
    b.positions_m.push_back(Vec2(6.0, 1.0 + 0.001 * k));
  }
  d.tracks = {a, b};
  return d;
}

TEST(CausalGoals, OnlySamplesUpToTheMomentCount) {
  const CausalGoalDiscovery c(two_pauses(), Vec2(0, 0), Vec2(8, 3));
  PredictionScene early, late;
  early.t_now_s = 10.0;
  late.t_now_s = 30.0;
  c.apply(early);
  c.apply(late);
  ASSERT_EQ(early.goals_m.size(), 1u);
  EXPECT_LT((early.goals_m[0] - Vec2(1, 1)).norm(), 0.5);
  EXPECT_TRUE(early.goals_discovered);
  ASSERT_EQ(late.goals_m.size(), 2u);
  EXPECT_NEAR(late.goal_prior[0] + late.goal_prior[1], 1.0, 1e-12);
  PredictionScene before;
  before.t_now_s = -1.0;
  c.apply(before);
  EXPECT_TRUE(before.goals_m.empty());
}

TEST(CausalGoals, BadInputIsAnError) {
  Dataset d = two_pauses();
  d.tracks[0].times_s[5] = d.tracks[0].times_s[4];
  EXPECT_THROW(CausalGoalDiscovery(d, Vec2(0, 0), Vec2(8, 3)), Error);
  EXPECT_THROW(CausalGoalDiscovery(two_pauses(), Vec2(0, 0), Vec2(-1, 3)), Error);  // inverted
}

}  // namespace
}  // namespace rhap::prediction
