#include "rhap/planning/trajectory.h"

#include <cmath>

#include "rhap/gp/constant_velocity.h"
#include "rhap/gp/se2.h"
#include "rhap/planning/interpolation.h"

namespace rhap::planning {

void Trajectory::at(double t_s, VecX* q_out, VecX* v_out) const {
  const int d = dof();
  if (t_s <= t0_s || size() == 1) {
    if (q_out) *q_out = q(0);
    if (v_out) *v_out = t_s < t0_s ? VecX(VecX::Zero(d)) : v(0);
    return;
  }
  const double rel = (t_s - t0_s) / dt_s;
  if (rel >= size() - 1) {
    if (q_out) *q_out = q(size() - 1);
    if (v_out) *v_out = rel > size() - 1 ? VecX(VecX::Zero(d)) : v(size() - 1);
    return;
  }
  const int k = static_cast<int>(std::floor(rel));
  const double tau = (rel - k) * dt_s;
  const gp::GpInterpolator interp(tau, dt_s, Qc);
  VecX q, v;
  interpolate_state(base, states[k], states[k + 1], interp, &q, &v);
  if (q_out) *q_out = q;
  if (v_out) *v_out = v;
}

Trajectory straight_line(const VecX& start_q, const VecX& goal_q, double t0_s, double total_time_s,
                         int num_states, robot::BaseType base, const MatX& Qc) {
  Trajectory t;
  t.t0_s = t0_s;
  t.dt_s = total_time_s / (num_states - 1);
  t.base = base;
  t.Qc = Qc;
  const int d = static_cast<int>(start_q.size());
  VecX delta = goal_q - start_q;
  if (base == robot::BaseType::kPlanarSE2) delta[2] = gp::se2::wrap_angle(delta[2]);
  const VecX v_world = delta / total_time_s;
  for (int k = 0; k < num_states; ++k) {
    const double s = static_cast<double>(k) / (num_states - 1);
    VecX x(2 * d);
    x.head(d) = start_q + s * delta;
    VecX v = v_world;
    if (base == robot::BaseType::kPlanarSE2) {
      const double th = x[2], c = std::cos(th), sn = std::sin(th);
      v[0] = c * v_world[0] + sn * v_world[1];
      v[1] = -sn * v_world[0] + c * v_world[1];
    }
    x.tail(d) = v;
    t.states.push_back(x);
  }
  return t;
}

}  // namespace rhap::planning
