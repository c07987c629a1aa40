#include "rhap/planning/prior_factor.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/gp/se2.h"

namespace rhap::planning {

namespace {
int prior_dim(const VecX& q, double sq, double sv) {
  return (sq > 0 ? static_cast<int>(q.size()) : 0) + (sv > 0 ? static_cast<int>(q.size()) : 0);
}
}  // namespace

StatePriorFactor::StatePriorFactor(int key, const VecX& q_mean, const VecX& v_mean, double sigma_q,
                                   double sigma_v, int wrap_yaw_index)
    : graph::Factor({key}, prior_dim(q_mean, sigma_q, sigma_v)),
      q_mean_(q_mean),
      v_mean_(v_mean),
      sigma_q_(sigma_q),
      sigma_v_(sigma_v),
      wrap_(wrap_yaw_index) {
  check(q_mean_.size() == v_mean_.size(), "StatePriorFactor", "q and q̇ means differ in size");
  check(q_mean_.allFinite() && v_mean_.allFinite(), "StatePriorFactor", "means must be finite");
  check(std::isfinite(sigma_q_) && sigma_q_ >= 0 && std::isfinite(sigma_v_) && sigma_v_ >= 0 &&
            (sigma_q_ > 0 || sigma_v_ > 0),
        "StatePriorFactor", "sigmas must be finite, >= 0 and not both 0");
  check(wrap_ < static_cast<int>(q_mean_.size()), "StatePriorFactor", "yaw index out of range");
}

void StatePriorFactor::evaluate(const std::vector<const VecX*>& x, VecX* e,
                                std::vector<MatX>* J) const {
  const int dof = static_cast<int>(q_mean_.size());
  e->resize(dim());
  if (J) (*J)[0].setZero(dim(), 2 * dof);
  int row = 0;
  if (sigma_q_ > 0) {
    VecX dq = x[0]->head(dof) - q_mean_;
    if (wrap_ >= 0) dq[wrap_] = gp::se2::wrap_angle(dq[wrap_]);
    e->segment(row, dof) = dq / sigma_q_;
    if (J) (*J)[0].block(row, 0, dof, dof).diagonal().setConstant(1.0 / sigma_q_);
    row += dof;
  }
  if (sigma_v_ > 0) {
    e->segment(row, dof) = (x[0]->segment(dof, dof) - v_mean_) / sigma_v_;
    if (J) (*J)[0].block(row, dof, dof, dof).diagonal().setConstant(1.0 / sigma_v_);
  }
}

}  // namespace rhap::planning
