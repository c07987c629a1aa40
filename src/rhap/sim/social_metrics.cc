#include "rhap/sim/social_metrics.h"

#include <cmath>

#include "rhap/gp/se2.h"
#include "rhap/sim/episode.h"

namespace rhap::sim {
namespace {

double path_irregularity(const std::vector<Vec2>& path) {
  double turn = 0.0, length = 0.0, last_heading = NAN;
  for (size_t k = 1; k < path.size(); ++k) {
    const Vec2 d = path[k] - path[k - 1];
    if (d.norm() < 1e-4) continue;
    const double heading = std::atan2(d.y(), d.x());
    if (std::isfinite(last_heading)) turn += std::abs(gp::se2::wrap_angle(heading - last_heading));
    last_heading = heading;
    length += d.norm();
  }
  return length > 0.0 ? turn / length : 0.0;
}

double mean_jerk(const std::vector<Vec2>& path, double dt_s) {
  if (path.size() < 4) return 0.0;
  double sum = 0.0;
  for (size_t k = 2; k + 1 < path.size(); ++k)
    sum += (path[k + 1] - 3.0 * path[k] + 3.0 * path[k - 1] - path[k - 2]).norm();
  return sum / (static_cast<double>(path.size() - 3) * dt_s * dt_s * dt_s);
}

}  // namespace

void SocialMetrics::observe(double nearest_person_m) {
  if (std::isfinite(nearest_person_m)) {
    ++person_steps_;
    person_distance_sum_m_ += nearest_person_m;
    if (nearest_person_m < 0.45)
      ++zone_steps_[0];
    else if (nearest_person_m < 1.2)
      ++zone_steps_[1];
    else if (nearest_person_m < 3.6)
      ++zone_steps_[2];
  }
}

void SocialMetrics::finish(EpisodeMetrics* m) const {
  const double steps = static_cast<double>(path_.size());
  if (person_steps_ > 0) m->mean_person_distance_m = person_distance_sum_m_ / person_steps_;
  m->intimate_share = zone_steps_[0] / steps;
  m->personal_share = zone_steps_[1] / steps;
  m->social_share = zone_steps_[2] / steps;
  m->path_irregularity_rad_per_m = path_irregularity(path_);
  m->jerk_mean_mps3 = mean_jerk(path_, dt_s_);
}

}  // namespace rhap::sim
