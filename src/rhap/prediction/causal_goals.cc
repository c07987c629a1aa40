#include "rhap/prediction/causal_goals.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

CausalGoalDiscovery::CausalGoalDiscovery(const Dataset& dataset, const Vec2& min_m,
                                         const Vec2& max_m, GoalMapParams params)
    : min_m_(min_m), max_m_(max_m), params_(params) {
  (void)GoalMap::covering(min_m, max_m, params);  // validates the box and params
  for (const TrackRecord& t : dataset.tracks) {
    check(t.times_s.size() == t.positions_m.size(), "CausalGoalDiscovery",
          "track " + std::to_string(t.id) + " has times and positions of different lengths");
    for (size_t k = 1; k < t.times_s.size(); ++k) {
      const double dt = t.times_s[k] - t.times_s[k - 1];
      check(std::isfinite(dt) && dt > 0.0 && t.positions_m[k].allFinite(), "CausalGoalDiscovery",
            "track " + std::to_string(t.id) + " has unsorted or non-finite samples");
      samples_.push_back(
          {t.times_s[k], t.positions_m[k], (t.positions_m[k] - t.positions_m[k - 1]).norm() / dt});
    }
  }
  std::stable_sort(samples_.begin(), samples_.end(),
                   [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
}

GoalMap CausalGoalDiscovery::map_at(double t_s) const {
  GoalMap map = GoalMap::covering(min_m_, max_m_, params_);
  for (const Sample& s : samples_) {
    if (s.t_s > t_s) break;
    map.observe(s.p_m, s.speed_mps);
  }
  return map;
}

void CausalGoalDiscovery::apply(PredictionScene& scene) const {
  const GoalMap map = map_at(scene.t_now_s);
  scene.goals_m = map.goal_positions();
  scene.goal_prior = map.goal_priors();
  scene.goals_discovered = true;
}

}  // namespace rhap::prediction
