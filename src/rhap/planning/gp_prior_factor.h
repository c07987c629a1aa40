#pragma once
// The constant-velocity GP prior between support states i and i+1 (GPMP2
// GaussianProcessPriorLinear / GaussianProcessPriorLie), whitened by Q(Δt)^{-1/2}:
//   vector robots:  e = Φ(Δt)·x_i − x_{i+1}
//   SE(2)×Rⁿ base:  e = [Log(q_i⁻¹∘q_{i+1}) − Δt·v_i; v_{i+1} − v_i]
// cost ½‖e‖²_{Q⁻¹}, Q(Δt) = [[Δt³/3, Δt²/2], [Δt²/2, Δt]] ⊗ Qc.
#include <memory>

#include "rhap/graph/factor.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

// The whitened Jacobians are R·Φ(Δt) and −R (constant) for vector robots; for the SE(2) base only
// the columns of q_i, q_{i+1} change, through the 3×3 SE(2) block of Log (the rest is constant),
// so evaluation precomputes the constant parts and never multiplies dense 2d×2d matrices.
// What a GP prior factor precomputes from (base, Δt, Qc) — the same for every interval of a
// trajectory, so a graph builds it once and shares it.
struct GpPriorConstants {
  robot::BaseType base = robot::BaseType::kVector;
  double dt_s = 0.0;
  MatX R;  // upper-triangular, RᵀR = Q(Δt)⁻¹
  // Constant whitened Jacobian parts: vector form R·Φ and −R; SE(2) form the q̇ columns
  // R·[−Δt·I; −I] (x_i) and R·[0; I] (x_{i+1}).
  MatX J_i_const, J_ip1_const;
  // Throws rhap::Error for an SE(2) base with fewer than 3 dof (and gp's checks of Δt, Qc).
  static std::shared_ptr<const GpPriorConstants> make(robot::BaseType base, double dt_s,
                                                      const MatX& Qc);
};

class GpPriorFactor final : public graph::Factor {
 public:
  GpPriorFactor(int key_i, int key_ip1, robot::BaseType base, double dt_s, const MatX& Qc);
  // Shares constants made once for all intervals (GpPriorConstants::make); not null.
  GpPriorFactor(int key_i, int key_ip1, std::shared_ptr<const GpPriorConstants> constants);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "gp_prior"; }

 private:
  std::shared_ptr<const GpPriorConstants> c_;
};

}  // namespace rhap::planning
