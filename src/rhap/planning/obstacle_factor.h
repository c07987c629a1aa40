#pragma once
// Obstacle factor on one support state x_i = [q_i; q̇_i] (GPMP2 ObstacleSDFFactor): for each body
// sphere s with centre p_s(q) and radius r_s, the whitened residual
//   e_s = h(d(p_s(q), t_i); ε + r_s) / σ_obs,   h(d; a) = max(0, a − d),
// with d the signed distance of a (timed) field queried at the state's absolute time t_i, and
// ∂e_s/∂q = −∇d(p_s)ᵀ·J_s(q)/σ_obs inside the band. The q̇ block of the Jacobian is zero.
// D = 2 checks the spheres' (x, y) against a 2-D field (planar robots), D = 3 the full centre.
#include <memory>

#include "rhap/distance/field.h"
#include "rhap/graph/factor.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

struct ObstacleCostParams {
  double epsilon_m = 0.2;  // safety distance ε added to each sphere radius
  double sigma = 0.1;      // σ_obs of the isotropic noise over the sphere residuals
  template <class V>
  void visit(V& v) {
    v.field("epsilon_m", epsilon_m, "safety distance ε added to each sphere radius");
    v.field("sigma", sigma, "σ_obs of the obstacle hinges");
  }
};

template <int D>
class ObstacleFactor final : public graph::Factor {
 public:
  ObstacleFactor(int key, std::shared_ptr<const robot::RobotModel> robot,
                 std::shared_ptr<const distance::TimedField<D>> field, double t_s,
                 const ObstacleCostParams& params);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "obstacle"; }

  // Hinge residual and Jacobian w.r.t. q only (shared with the GP-interpolated factor).
  void evaluate_q(const VecX& q, VecX* e, MatX* J_e_q) const;

 private:
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const distance::TimedField<D>> field_;
  double t_s_;
  ObstacleCostParams params_;
};

// The hinge residuals of all spheres at q against a field at time t_s (unwhitened: h itself),
// with ∂h/∂q when wanted. Also used for collision checking and cost reporting.
template <int D>
void sphere_hinges(const robot::RobotModel& robot, const distance::TimedField<D>& field, double t_s,
                   double epsilon_m, const VecX& q, VecX* h, MatX* J_h_q,
                   VecX* distances_m = nullptr);

}  // namespace rhap::planning
