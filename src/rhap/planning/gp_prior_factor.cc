#include "rhap/planning/gp_prior_factor.h"

#include "rhap/gp/constant_velocity.h"
#include "rhap/gp/lie_prior.h"

namespace rhap::planning {

GpPriorFactor::GpPriorFactor(int key_i, int key_ip1, robot::BaseType base, double dt_s,
                             const MatX& Qc)
    : graph::Factor({key_i, key_ip1}, 2 * static_cast<int>(Qc.rows())),
      base_(base),
      dt_s_(dt_s),
      R_(gp::sqrt_information(dt_s, Qc)) {}

void GpPriorFactor::evaluate(const std::vector<const VecX*>& x, VecX* e,
                             std::vector<MatX>* J) const {
  const int d = dim() / 2;
  thread_local MatX Ji, Jj, Jqi, Jvi, Jqj, Jvj;  // scratch reused across calls
  if (base_ == robot::BaseType::kVector) {
    e->noalias() =
        R_ * gp::linear_prior_error(*x[0], *x[1], dt_s_, J ? &Ji : nullptr, J ? &Jj : nullptr);
    if (J) {
      (*J)[0].noalias() = R_ * Ji;
      (*J)[1].noalias() = R_ * Jj;
    }
    return;
  }
  const bool jac = J != nullptr;
  e->noalias() =
      R_ * gp::lie_prior_error(x[0]->head(d), x[0]->tail(d), x[1]->head(d), x[1]->tail(d), dt_s_,
                               jac ? &Jqi : nullptr, jac ? &Jvi : nullptr, jac ? &Jqj : nullptr,
                               jac ? &Jvj : nullptr);
  if (jac) {
    Ji.resize(2 * d, 2 * d);
    Jj.resize(2 * d, 2 * d);
    Ji << Jqi, Jvi;
    Jj << Jqj, Jvj;
    (*J)[0].noalias() = R_ * Ji;
    (*J)[1].noalias() = R_ * Jj;
  }
}

}  // namespace rhap::planning
