#pragma once
// The constant-velocity GP prior between support states i and i+1 (GPMP2
// GaussianProcessPriorLinear / GaussianProcessPriorLie), whitened by Q(Δt)^{-1/2}:
//   vector robots:  e = Φ(Δt)·x_i − x_{i+1}
//   SE(2)×Rⁿ base:  e = [Log(q_i⁻¹∘q_{i+1}) − Δt·v_i; v_{i+1} − v_i]
// cost ½‖e‖²_{Q⁻¹}, Q(Δt) = [[Δt³/3, Δt²/2], [Δt²/2, Δt]] ⊗ Qc.
#include "rhap/graph/factor.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

class GpPriorFactor final : public graph::Factor {
 public:
  GpPriorFactor(int key_i, int key_ip1, robot::BaseType base, double dt_s, const MatX& Qc);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "gp_prior"; }

 private:
  robot::BaseType base_;
  double dt_s_;
  MatX R_;  // upper-triangular, RᵀR = Q(Δt)⁻¹
};

}  // namespace rhap::planning
