#pragma once
// Priors on a support state x = [q; q̇] (GPMP2's start/goal priors): whitened residual
//   e = [wrap(q − q̄) / σ_q ; (q̇ − q̄̇) / σ_v]
// where, for a planar SE(2) base, the yaw difference is wrapped to (−π, π] so a goal yaw of π
// and a state at −π agree. Either part can be switched off (σ = 0 means "no prior on it").
#include "rhap/graph/factor.h"

namespace rhap::planning {

class StatePriorFactor final : public graph::Factor {
 public:
  // q_mean / v_mean of size dof; sigma_q / sigma_v > 0, or 0 to leave that part free.
  // wrap_yaw_index: index of a yaw coordinate to wrap (−1 for none; 2 for an SE(2) base).
  StatePriorFactor(int key, const VecX& q_mean, const VecX& v_mean, double sigma_q, double sigma_v,
                   int wrap_yaw_index = -1);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "state_prior"; }

 private:
  VecX q_mean_, v_mean_;
  double sigma_q_, sigma_v_;
  int wrap_;
};

}  // namespace rhap::planning
