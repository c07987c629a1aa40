#pragma once
// Factors on a GP-interpolated state between supports i and i+1 (GPMP2 ObstacleSDFFactorGP):
// q(τ), q̇(τ) from planning/interpolation.h, chained into
//   InterpolatedObstacleFactor:  e_s = h(d(p_s(q(τ)), t_i + τ); ε + r_s) / σ_obs
//   InterpolatedVelocityLimitFactor: the velocity-limit hinge of limit_factor.h on q̇(τ),
// so obstacles and velocity limits are enforced between support states too.
#include <memory>

#include "rhap/distance/field.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/graph/factor.h"
#include "rhap/planning/obstacle_factor.h"

namespace rhap::planning {

template <int D>
class InterpolatedObstacleFactor final : public graph::Factor {
 public:
  InterpolatedObstacleFactor(int key_i, int key_ip1, std::shared_ptr<const robot::RobotModel> robot,
                             std::shared_ptr<const distance::TimedField<D>> field, double t_i_s,
                             const gp::GpInterpolator& interp, const ObstacleCostParams& params);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "interpolated_obstacle"; }

 private:
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const distance::TimedField<D>> field_;
  double t_s_;  // absolute time of the interpolated state
  gp::GpInterpolator interp_;
  ObstacleCostParams params_;
};

class InterpolatedVelocityLimitFactor final : public graph::Factor {
 public:
  InterpolatedVelocityLimitFactor(int key_i, int key_ip1, robot::BaseType base,
                                  const gp::GpInterpolator& interp, const VecX& velocity_max,
                                  double sigma, double threshold);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "interpolated_velocity_limit"; }

 private:
  robot::BaseType base_;
  gp::GpInterpolator interp_;
  VecX velocity_max_;
  double sigma_, threshold_;
};

}  // namespace rhap::planning
