#pragma once
// A continuous-time trajectory: support states [q_k; q̇_k] at t0_s + k·dt_s, k = 0 … N−1, read
// between supports by the GP interpolation of the prior that produced it (interpolation.h).
#include <vector>

#include "rhap/core/types.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

struct Trajectory {
  double t0_s = 0.0;  // absolute time of state 0
  double dt_s = 0.5;  // spacing of support states
  robot::BaseType base = robot::BaseType::kVector;
  MatX Qc;                   // the prior's power-spectral density (for interpolation)
  std::vector<VecX> states;  // [q; q̇] per support, each of size 2·dof

  int size() const { return static_cast<int>(states.size()); }
  int dof() const { return states.empty() ? 0 : static_cast<int>(states[0].size() / 2); }
  double duration_s() const { return (size() - 1) * dt_s; }
  double time(int k) const { return t0_s + k * dt_s; }
  VecX q(int k) const { return states[k].head(dof()); }
  VecX v(int k) const { return states[k].tail(dof()); }
  // q(t), q̇(t) by GP interpolation; times outside [t0, t_end] hold the first/last state
  // (with zero velocity beyond the end).
  void at(double t_s, VecX* q, VecX* v = nullptr) const;
};

// The straight line from start to goal at constant velocity (the GPMP2 initialisation): joint
// coordinates interpolate linearly; an SE(2) base takes the shortest yaw difference and its
// velocity is the constant world velocity expressed in each state's body frame.
Trajectory straight_line(const VecX& start_q, const VecX& goal_q, double t0_s, double total_time_s,
                         int num_states, robot::BaseType base, const MatX& Qc);

}  // namespace rhap::planning
