#include "rhap/planning/limit_factor.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::planning {

LimitFactor::LimitFactor(int key, Part part, const VecX& lower, const VecX& upper, double sigma,
                         double threshold)
    : graph::Factor({key}, static_cast<int>(lower.size())),
      part_(part),
      lower_(lower),
      upper_(upper),
      sigma_(sigma),
      threshold_(threshold) {
  check(lower_.size() == upper_.size(), "LimitFactor", "lower and upper bounds differ in size");
  check(!lower_.hasNaN() && !upper_.hasNaN(), "LimitFactor", "bounds must not be NaN");
  check((lower_.array() <= upper_.array()).all(), "LimitFactor", "lower bound above upper bound");
  check(std::isfinite(sigma_) && sigma_ > 0, "LimitFactor", "sigma must be finite and > 0");
  check(std::isfinite(threshold_) && threshold_ >= 0, "LimitFactor",
        "threshold must be finite and >= 0");
}

void LimitFactor::evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const {
  const int dof = static_cast<int>(lower_.size());
  const int offset = part_ == Part::kPosition ? 0 : dof;
  e->setZero(dof);
  if (J) (*J)[0].setZero(dof, 2 * dof);
  for (int j = 0; j < dof; ++j) {
    double dh_dp = 0.0;
    (*e)[j] = limit_hinge((*x[0])[offset + j], lower_[j], upper_[j], threshold_, &dh_dp) / sigma_;
    if (J) (*J)[0](j, offset + j) = dh_dp / sigma_;
  }
}

}  // namespace rhap::planning
