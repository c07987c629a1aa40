#include "rhap/planning/interpolated_factors.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/planning/interpolation.h"
#include "rhap/planning/limit_factor.h"

namespace rhap::planning {

template <int D>
InterpolatedObstacleFactor<D>::InterpolatedObstacleFactor(
    int key_i, int key_ip1, std::shared_ptr<const robot::RobotModel> robot,
    std::shared_ptr<const distance::TimedField<D>> field, double t_i_s,
    const gp::GpInterpolator& interp, const ObstacleCostParams& params)
    : graph::Factor({key_i, key_ip1}, robot ? static_cast<int>(robot->spheres().size()) : 0),
      robot_(std::move(robot)),
      field_(std::move(field)),
      t_s_(t_i_s + interp.tau_s()),
      interp_(interp),
      params_(params) {
  check(robot_ != nullptr && field_ != nullptr, "InterpolatedObstacleFactor",
        "robot and field are required");
  check(interp_.dof() == robot_->dof(), "InterpolatedObstacleFactor",
        "interpolator and robot differ in dof");
  check(std::isfinite(params_.sigma) && params_.sigma > 0, "InterpolatedObstacleFactor",
        "sigma must be finite and > 0");
}

template <int D>
void InterpolatedObstacleFactor<D>::evaluate(const std::vector<const VecX*>& x, VecX* e,
                                             std::vector<MatX>* J) const {
  thread_local VecX q;  // scratch reused across calls (no allocation in the solver loop)
  thread_local MatX J_q_xi, J_q_xj, J_h_q;
  interpolate_state(robot_->base_type(), *x[0], *x[1], interp_, &q, nullptr, J ? &J_q_xi : nullptr,
                    J ? &J_q_xj : nullptr);
  sphere_hinges<D>(*robot_, *field_, t_s_, params_.epsilon_m, q, e, J ? &J_h_q : nullptr);
  *e /= params_.sigma;
  if (J) {
    J_h_q /= params_.sigma;
    (*J)[0].noalias() = J_h_q * J_q_xi;
    (*J)[1].noalias() = J_h_q * J_q_xj;
  }
}

InterpolatedVelocityLimitFactor::InterpolatedVelocityLimitFactor(int key_i, int key_ip1,
                                                                 robot::BaseType base,
                                                                 const gp::GpInterpolator& interp,
                                                                 const VecX& velocity_max,
                                                                 double sigma, double threshold)
    : graph::Factor({key_i, key_ip1}, static_cast<int>(velocity_max.size())),
      base_(base),
      interp_(interp),
      velocity_max_(velocity_max),
      sigma_(sigma),
      threshold_(threshold) {
  check(velocity_max_.size() == interp_.dof(), "InterpolatedVelocityLimitFactor",
        "velocity limits and interpolator differ in dof");
  check((velocity_max_.array() > 0).all(), "InterpolatedVelocityLimitFactor",
        "velocity limits must be > 0");
  check(std::isfinite(sigma_) && sigma_ > 0 && std::isfinite(threshold_) && threshold_ >= 0,
        "InterpolatedVelocityLimitFactor", "sigma must be > 0 and threshold >= 0");
}

void InterpolatedVelocityLimitFactor::evaluate(const std::vector<const VecX*>& x, VecX* e,
                                               std::vector<MatX>* J) const {
  const int d = dim();
  thread_local VecX v;  // scratch reused across calls
  thread_local MatX J_v_xi, J_v_xj;
  interpolate_state(base_, *x[0], *x[1], interp_, nullptr, &v);
  e->setZero(d);
  if (J) {
    // The Jacobian of q̇(τ) only matters when some hinge is active (rarely: it is computed then).
    bool active = false;
    for (int j = 0; j < d && !active; ++j) {
      double sign = 0.0;
      active = limit_hinge(v[j], -velocity_max_[j], velocity_max_[j], threshold_, &sign) != 0.0 ||
               sign != 0.0;
    }
    if (active) {
      interpolate_state(base_, *x[0], *x[1], interp_, nullptr, nullptr, nullptr, nullptr, &J_v_xi,
                        &J_v_xj);
    }
    (*J)[0].setZero(d, 2 * d);
    (*J)[1].setZero(d, 2 * d);
  }
  for (int j = 0; j < d; ++j) {
    double sign = 0.0;
    (*e)[j] = limit_hinge(v[j], -velocity_max_[j], velocity_max_[j], threshold_, &sign) / sigma_;
    if (J && sign != 0.0) {
      (*J)[0].row(j) = sign / sigma_ * J_v_xi.row(j);
      (*J)[1].row(j) = sign / sigma_ * J_v_xj.row(j);
    }
  }
}

template class InterpolatedObstacleFactor<2>;
template class InterpolatedObstacleFactor<3>;

}  // namespace rhap::planning
