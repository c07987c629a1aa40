#pragma once
// Goal discovery without looking ahead: the occupancy analysis of goals.h over the samples a
// recording holds up to a moment t only (t_i ≤ t), each sample's speed from the sample before it
// (a backward difference; a track's first sample has none and is not counted). A problem whose
// last observed step is at t therefore gets goals and priors that no later sample — neither its
// own scored future nor anyone's later walk — can change.
#include <map>
#include <vector>

#include "rhap/prediction/goals.h"
#include "rhap/prediction/protocol.h"

namespace rhap::prediction {

class CausalGoalDiscovery {
 public:
  // The grid covers the box [min_m, max_m] (GoalMap::covering). rhap::Error on bad params or
  // non-finite samples.
  CausalGoalDiscovery(const Dataset& dataset, const Vec2& min_m, const Vec2& max_m,
                      GoalMapParams params = {});
  // The visit grid over the samples at t_i ≤ t_s.
  GoalMap map_at(double t_s) const;
  // Its goals and priors, set on the scene at scene.t_now_s (replacing goals_m and goal_prior).
  void apply(PredictionScene& scene) const;

 private:
  struct Sample {
    double t_s;
    Vec2 p_m;
    double speed_mps;
  };
  Vec2 min_m_, max_m_;
  GoalMapParams params_;
  std::vector<Sample> samples_;  // sorted by time
};

}  // namespace rhap::prediction
