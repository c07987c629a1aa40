#include "rhap/planning/gp_prior_factor.h"

#include "rhap/core/error.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/gp/se2.h"

namespace rhap::planning {

std::shared_ptr<const GpPriorConstants> GpPriorConstants::make(robot::BaseType base, double dt_s,
                                                               const MatX& Qc) {
  const int d = static_cast<int>(Qc.rows());
  check(base == robot::BaseType::kVector || d >= 3, "GpPriorFactor",
        "an SE(2) base needs dof >= 3, got " + std::to_string(d));
  auto c = std::make_shared<GpPriorConstants>();
  c->base = base;
  c->dt_s = dt_s;
  c->R = gp::sqrt_information(dt_s, Qc);
  if (base == robot::BaseType::kVector) {
    c->J_i_const = c->R * gp::phi(dt_s, d);
    c->J_ip1_const = -c->R;
  } else {
    MatX Jvi = MatX::Zero(2 * d, d), Jvj = MatX::Zero(2 * d, d);
    Jvi.topRows(d).diagonal().setConstant(-dt_s);
    Jvi.bottomRows(d).diagonal().setConstant(-1.0);
    Jvj.bottomRows(d).diagonal().setConstant(1.0);
    c->J_i_const = c->R * Jvi;
    c->J_ip1_const = c->R * Jvj;
  }
  return c;
}

GpPriorFactor::GpPriorFactor(int key_i, int key_ip1, robot::BaseType base, double dt_s,
                             const MatX& Qc)
    : GpPriorFactor(key_i, key_ip1, GpPriorConstants::make(base, dt_s, Qc)) {}

GpPriorFactor::GpPriorFactor(int key_i, int key_ip1,
                             std::shared_ptr<const GpPriorConstants> constants)
    : graph::Factor({key_i, key_ip1}, constants ? static_cast<int>(constants->R.rows()) : 0),
      c_(std::move(constants)) {
  check(c_ != nullptr, "GpPriorFactor", "constants must not be null");
}

void GpPriorFactor::evaluate(const std::vector<const VecX*>& x, VecX* e,
                             std::vector<MatX>* J) const {
  const int d = dim() / 2;
  const VecX& xi = *x[0];
  const VecX& xj = *x[1];
  if (xi.size() != 2 * d || xj.size() != 2 * d) {
    throw Error("GpPriorFactor: states have sizes " + std::to_string(xi.size()) + " and " +
                std::to_string(xj.size()) + "; expected " + std::to_string(2 * d));
  }
  thread_local VecX raw;  // scratch reused across calls
  raw.resize(2 * d);
  if (c_->base == robot::BaseType::kVector) {
    // e = R·(Φ(Δt)·x_i − x_{i+1}).
    raw = xi - xj;
    raw.head(d) += c_->dt_s * xi.tail(d);
    e->noalias() = c_->R * raw;
    if (J) {
      (*J)[0] = c_->J_i_const;
      (*J)[1] = c_->J_ip1_const;
    }
    return;
  }
  // e = R·[r − Δt·v_i; v_{i+1} − v_i] with r = [Log(between(base_i, base_{i+1})); joints_{i+1} −
  // joints_i] (gp::lie_prior_error, the oracle in the tests).
  gp::se2::Mat3 J_b_a, J_b_b, J_l_b;
  const Vec3 b =
      gp::se2::between(xi.head<3>(), xj.head<3>(), J ? &J_b_a : nullptr, J ? &J_b_b : nullptr);
  raw.head<3>() = gp::se2::log(b, J ? &J_l_b : nullptr);
  raw.segment(3, d - 3) = xj.segment(3, d - 3) - xi.segment(3, d - 3);
  raw.head(d) -= c_->dt_s * xi.tail(d);
  raw.tail(d) = xj.tail(d) - xi.tail(d);
  e->noalias() = c_->R * raw;
  if (!J) return;
  // q columns: R.leftCols(d)·J_r_q with J_r_q = diag(A, ∓I); q̇ columns constant.
  const gp::se2::Mat3 A_i = J_l_b * J_b_a, A_j = J_l_b * J_b_b;
  MatX& Ji = (*J)[0];
  MatX& Jj = (*J)[1];
  Ji.resize(2 * d, 2 * d);
  Jj.resize(2 * d, 2 * d);
  Ji.leftCols<3>().noalias() = c_->R.leftCols<3>() * A_i;
  Jj.leftCols<3>().noalias() = c_->R.leftCols<3>() * A_j;
  Ji.middleCols(3, d - 3) = -c_->R.middleCols(3, d - 3);
  Jj.middleCols(3, d - 3) = c_->R.middleCols(3, d - 3);
  Ji.rightCols(d) = c_->J_i_const;
  Jj.rightCols(d) = c_->J_ip1_const;
}

}  // namespace rhap::planning
