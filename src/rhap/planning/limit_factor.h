#pragma once
// Joint-position and velocity limit hinges (GPMP2 JointLimitFactorVector / VelocityLimitFactor):
// for each coordinate p with bounds [lo, hi] and threshold th,
//   e = (lo + th − p)/σ  if p < lo + th;   0 if p ≤ hi − th;   (p − hi + th)/σ otherwise,
// applied to q (position limits) or q̇ (velocity limits, bounds [−v_max, v_max]) of one state.
// Infinite bounds never activate.
#include "rhap/graph/factor.h"

namespace rhap::planning {

// The hinge above for one coordinate p (unwhitened), with dh/dp ∈ {−1, 0, +1}.
inline double limit_hinge(double p, double lo, double hi, double threshold, double* dh_dp) {
  if (p < lo + threshold) {
    *dh_dp = -1.0;
    return lo + threshold - p;
  }
  if (p > hi - threshold) {
    *dh_dp = 1.0;
    return p - hi + threshold;
  }
  *dh_dp = 0.0;
  return 0.0;
}

class LimitFactor final : public graph::Factor {
 public:
  enum class Part { kPosition, kVelocity };
  // lower/upper of size dof (±inf for unbounded); sigma > 0; threshold >= 0.
  LimitFactor(int key, Part part, const VecX& lower, const VecX& upper, double sigma,
              double threshold);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override {
    return part_ == Part::kPosition ? "position_limit" : "velocity_limit";
  }

 private:
  Part part_;
  VecX lower_, upper_;
  double sigma_, threshold_;
};

}  // namespace rhap::planning
