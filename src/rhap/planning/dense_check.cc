#include "rhap/planning/dense_check.h"

#include <algorithm>

#include "rhap/core/error.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/planning/interpolation.h"
#include "rhap/planning/obstacle_factor.h"

namespace rhap::planning {

template <int D>
TrajectoryCheck dense_check(const robot::RobotModel& robot, const distance::TimedField<D>& field,
                            const Trajectory& t, int per_interval, double from_s,
                            bool stop_at_collision) {
  check(per_interval >= 1 && t.size() >= 1, "dense_check",
        "needs a trajectory with states and per_interval >= 1");
  TrajectoryCheck c;
  const VecX& vmax = robot.limits().velocity_max;
  VecX h, dist, q, v;
  // One state; false once the check may stop.
  const auto visit = [&](double time_s, const VecX& qq, const VecX& vv) {
    sphere_hinges<D>(robot, field, time_s, 0.0, qq, &h, nullptr, &dist);
    const double m = dist.minCoeff();
    c.min_clearance_m = std::min(c.min_clearance_m, m);
    if (m < 0.0 && c.collision_free) {
      c.collision_free = false;
      c.first_collision_time_s = time_s;
    }
    for (int j = 0; j < vv.size(); ++j)
      if (std::isfinite(vmax[j]))
        c.max_velocity_ratio = std::max(c.max_velocity_ratio, std::abs(vv[j]) / vmax[j]);
    ++c.checked_states;
    return !(stop_at_collision && !c.collision_free);
  };
  const int last = t.size() - 1;
  const double end = t.time(last);
  if (from_s >= end) {
    t.at(std::max(from_s, end), &q, &v);
    visit(std::max(from_s, end), q, v);
    return c;
  }
  // The grid t_k + j·Δt/m of the intervals from the one holding from_s; a from_s between grid
  // points is checked itself first. Every interval has the same Δt: Λ(τ), Ψ(τ) are built once.
  std::vector<gp::GpInterpolator> interp;
  for (int j = 1; j < per_interval; ++j)
    interp.emplace_back(t.dt_s * j / per_interval, t.dt_s, t.Qc);
  const int k0 =
      from_s <= t.t0_s ? 0 : std::min(last - 1, static_cast<int>((from_s - t.t0_s) / t.dt_s));
  const double grid_eps = 1e-9 * t.dt_s;
  bool first = from_s > t.t0_s;
  for (int k = k0; k < last; ++k) {
    for (int j = 0; j < per_interval; ++j) {
      const double time_s = j == 0 ? t.time(k) : t.time(k) + interp[j - 1].tau_s();
      if (time_s < from_s - grid_eps) continue;
      if (first) {
        first = false;
        if (time_s > from_s + grid_eps) {
          t.at(from_s, &q, &v);
          if (!visit(from_s, q, v)) return c;
        }
      }
      if (j == 0) {
        if (!visit(time_s, t.q(k), t.v(k))) return c;
      } else {
        interpolate_state(t.base, t.states[k], t.states[k + 1], interp[j - 1], &q, &v);
        if (!visit(time_s, q, v)) return c;
      }
    }
  }
  if (first && from_s < end - grid_eps) {  // from_s inside the last interval, past its grid
    t.at(from_s, &q, &v);
    if (!visit(from_s, q, v)) return c;
  }
  visit(end, t.q(last), t.v(last));
  return c;
}

template TrajectoryCheck dense_check<2>(const robot::RobotModel&, const distance::TimedField<2>&,
                                        const Trajectory&, int, double, bool);
template TrajectoryCheck dense_check<3>(const robot::RobotModel&, const distance::TimedField<3>&,
                                        const Trajectory&, int, double, bool);

}  // namespace rhap::planning
