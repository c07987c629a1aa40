#include "rhap/planning/candidates.h"

#include <algorithm>
#include <cmath>

namespace rhap::planning {

void set_base_velocities_from_positions(Trajectory* t) {
  const int n = t->size(), d = t->dof();
  for (int k = 1; k < n; ++k) {
    const int a = std::max(k - 1, 0), b = std::min(k + 1, n - 1);
    const Vec2 w = (t->states[b].head<2>() - t->states[a].head<2>()) / (t->dt_s * (b - a));
    const double th = t->states[k][2], c = std::cos(th), s = std::sin(th);
    t->states[k][d] = c * w.x() + s * w.y();
    t->states[k][d + 1] = -s * w.x() + c * w.y();
  }
}

std::optional<Trajectory> passing_initialisation(const Trajectory& init,
                                                 const MovingObstacle& obstacle, int side,
                                                 double pass_distance_m, double margin_m,
                                                 double lateral_speed_mps) {
  const int n = init.size();
  if (n < 3 || obstacle.path.positions_m.empty()) return std::nullopt;
  int k_star = 0;
  double d_star = INFINITY;
  std::vector<double> gap(n);
  for (int k = 0; k < n; ++k) {
    gap[k] = (init.states[k].head<2>() - obstacle.position_at(init.time(k))).norm();
    if (gap[k] < d_star) {
      d_star = gap[k];
      k_star = k;
    }
  }
  const double near = pass_distance_m + margin_m;
  if (d_star > near) return std::nullopt;
  // The path's direction at k*, else the direction from its start to its end.
  Vec2 u = init.states[std::min(k_star + 1, n - 1)].head<2>() -
           init.states[std::max(k_star - 1, 0)].head<2>();
  if (u.norm() < 1e-6) u = init.states[n - 1].head<2>() - init.states[0].head<2>();
  if (u.norm() < 1e-6) u = Vec2(1.0, 0.0);
  u.normalize();
  const Vec2 normal(-u.y(), u.x());
  const Vec2 c = obstacle.position_at(init.time(k_star));
  const double shift = side * pass_distance_m - (init.states[k_star].head<2>() - c).dot(normal);
  // The plateau: the states that come within `near` of the obstacle (k* among them).
  int k_a = k_star, k_b = k_star;
  while (k_a > 1 && gap[k_a - 1] <= near) --k_a;
  while (k_b < n - 2 && gap[k_b + 1] <= near) ++k_b;
  k_a = std::max(k_a, 1);
  k_b = std::min(k_b, n - 2);
  Trajectory out = init;
  for (int k = 1; k < n - 1; ++k) {
    double w = 1.0;
    if (k < k_a)
      w = std::min(1.0, std::max(static_cast<double>(k) / k_a,
                                 (init.time(k) - init.time(0)) * lateral_speed_mps /
                                     std::max(std::abs(shift), 1e-9)));
    if (k > k_b) w = static_cast<double>(n - 1 - k) / (n - 1 - k_b);
    out.states[k].head<2>() += w * shift * normal;
  }
  set_base_velocities_from_positions(&out);
  return out;
}

}  // namespace rhap::planning
