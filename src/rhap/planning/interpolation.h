#pragma once
// GP interpolation of a support-state pair [q_i; q̇_i], [q_{i+1}; q̇_{i+1}] at τ ∈ [0, Δt],
// choosing the vector form x(τ) = Λx_i + Ψx_{i+1} or the SE(2)×Rⁿ Lie form (gp/lie_prior.h)
// from the robot's base type. Jacobians are w.r.t. the stacked states x_i, x_{i+1} (d × 2d).
#include "rhap/gp/constant_velocity.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

void interpolate_state(robot::BaseType base, const VecX& x_i, const VecX& x_ip1,
                       const gp::GpInterpolator& interp, VecX* q_tau, VecX* v_tau,
                       MatX* J_q_xi = nullptr, MatX* J_q_xip1 = nullptr, MatX* J_v_xi = nullptr,
                       MatX* J_v_xip1 = nullptr);

}  // namespace rhap::planning
