#pragma once
// The social-navigation metrics of a run (sim/episode.h's EpisodeMetrics), accumulated per
// control step: the nearest person's clearance d (robot spheres to person cylinder) gives the
// mean distance and the proxemic shares (Hall: intimate d < 0.45 m, personal 0.45–1.2 m, social
// 1.2–3.6 m, as shares of all steps); the base path p_k (one per step, dt apart) gives
//   irregularity = Σ |Δ heading of motion| / path length   (steps that moved > 0.1 mm),
//   jerk = mean ‖p_{k+1} − 3p_k + 3p_{k−1} − p_{k−2}‖ / dt³.
#include <vector>

#include "rhap/core/types.h"

namespace rhap::sim {

struct EpisodeMetrics;

class SocialMetrics {
 public:
  SocialMetrics(const Vec2& base_start_m, double dt_s) : path_{base_start_m}, dt_s_(dt_s) {}
  // The nearest person's clearance at a control step (+inf: nobody present).
  void observe(double nearest_person_m);
  // The base position after a control step's motion (the shares are of these steps, plus one).
  void move(const Vec2& base_m) { path_.push_back(base_m); }
  // Writes mean_person_distance_m, the shares, path_irregularity_rad_per_m and jerk_mean_mps3.
  void finish(EpisodeMetrics* m) const;

 private:
  std::vector<Vec2> path_;
  double dt_s_;
  int person_steps_ = 0, zone_steps_[3] = {0, 0, 0};
  double person_distance_sum_m_ = 0.0;
};

}  // namespace rhap::sim
