#include "rhap/planning/evasion.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "rhap/core/error.h"
#include "rhap/planning/obstacle_factor.h"

namespace rhap::planning {

void EvasionParams::validate() const {
  const std::string where = "EvasionParams";
  check(!radii_m.empty(), where, "radii_m must not be empty");
  for (double r : radii_m) check(std::isfinite(r) && r > 0, where, "radii_m must be > 0");
  check(directions >= 1, where, "directions must be >= 1");
  check(std::isfinite(hold_s) && hold_s >= 0, where, "hold_s must be >= 0");
  check(std::isfinite(sample_dt_s) && sample_dt_s > 0, where, "sample_dt_s must be > 0");
  check(max_tries >= 1, where, "max_tries must be >= 1");
  check(std::isfinite(escape_gain_m) && escape_gain_m >= 0, where, "escape_gain_m must be >= 0");
  check(std::isfinite(threat_horizon_s) && threat_horizon_s >= 0, where,
        "threat_horizon_s must be >= 0");
  check(std::isfinite(threat_clearance_m), where, "threat_clearance_m must be finite");
}

namespace {

double clearance_at(const robot::RobotModel& robot, const distance::TimedField3& field,
                    const VecX& q, double t_s) {
  VecX h, dist;
  sphere_hinges<3>(robot, field, t_s, 0.0, q, &h, nullptr, &dist);
  return dist.minCoeff();
}

}  // namespace

double hold_clearance(const robot::RobotModel& robot, const distance::TimedField3& field,
                      const VecX& q, double t_from_s, double t_to_s, double dt_s) {
  double c = INFINITY;
  for (double t = t_from_s;; t += dt_s) {
    const double tt = std::min(t, t_to_s);
    c = std::min(c, clearance_at(robot, field, q, tt));
    if (tt >= t_to_s) break;
  }
  return c;
}

std::vector<EvasionTarget> rank_evasion_targets(const robot::RobotModel& robot,
                                                const distance::TimedField3& field, double t_s,
                                                const VecX& q, double speed_mps,
                                                const EvasionParams& params) {
  std::vector<EvasionTarget> out;
  if (robot.base_type() != robot::BaseType::kPlanarSE2) return out;
  check(std::isfinite(speed_mps) && speed_mps > 0, "rank_evasion_targets", "speed must be > 0");
  for (double r : params.radii_m) {
    for (int i = 0; i < params.directions; ++i) {
      const double a = 2.0 * M_PI * i / params.directions;
      EvasionTarget w;
      w.q = q;
      w.q.head<2>() += r * Vec2(std::cos(a), std::sin(a));
      w.arrive_s = r / speed_mps;
      double c = INFINITY;
      VecX qq = q;
      // The approach along the straight line, then the hold.
      for (double tau = 0.0;; tau += params.sample_dt_s) {
        const double u = std::min(1.0, tau / w.arrive_s);
        qq.head<2>() = (1.0 - u) * q.head<2>() + u * w.q.head<2>();
        c = std::min(c, clearance_at(robot, field, qq, t_s + tau));
        if (tau >= w.arrive_s + params.hold_s) break;
      }
      w.clearance_m = c;
      out.push_back(std::move(w));
    }
  }
  std::vector<size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return out[a].clearance_m > out[b].clearance_m + 1e-9 ||
           (std::abs(out[a].clearance_m - out[b].clearance_m) <= 1e-9 &&
            out[a].arrive_s < out[b].arrive_s);
  });
  std::vector<EvasionTarget> ranked;
  for (size_t i : order) ranked.push_back(out[i]);
  return ranked;
}

}  // namespace rhap::planning
