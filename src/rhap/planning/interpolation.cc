#include "rhap/planning/interpolation.h"

#include "rhap/gp/lie_prior.h"

namespace rhap::planning {

void interpolate_state(robot::BaseType base, const VecX& x_i, const VecX& x_ip1,
                       const gp::GpInterpolator& interp, VecX* q_tau, VecX* v_tau, MatX* J_q_xi,
                       MatX* J_q_xip1, MatX* J_v_xi, MatX* J_v_xip1) {
  const int d = interp.dof();
  if (base == robot::BaseType::kVector) {
    MatX Ji, Jip1;
    const bool jac = J_q_xi || J_q_xip1 || J_v_xi || J_v_xip1;
    const VecX x =
        gp::linear_interpolate(x_i, x_ip1, interp, jac ? &Ji : nullptr, jac ? &Jip1 : nullptr);
    if (q_tau) *q_tau = x.head(d);
    if (v_tau) *v_tau = x.tail(d);
    if (J_q_xi) *J_q_xi = Ji.topRows(d);
    if (J_q_xip1) *J_q_xip1 = Jip1.topRows(d);
    if (J_v_xi) *J_v_xi = Ji.bottomRows(d);
    if (J_v_xip1) *J_v_xip1 = Jip1.bottomRows(d);
    return;
  }
  MatX Jq_qi, Jq_vi, Jq_qj, Jq_vj, Jv_qi, Jv_vi, Jv_qj, Jv_vj;
  const bool jq = J_q_xi || J_q_xip1, jv = J_v_xi || J_v_xip1;
  VecX q, v;
  gp::lie_interpolate(x_i.head(d), x_i.tail(d), x_ip1.head(d), x_ip1.tail(d), interp, &q,
                      v_tau ? &v : nullptr, jq ? &Jq_qi : nullptr, jq ? &Jq_vi : nullptr,
                      jq ? &Jq_qj : nullptr, jq ? &Jq_vj : nullptr, jv ? &Jv_qi : nullptr,
                      jv ? &Jv_vi : nullptr, jv ? &Jv_qj : nullptr, jv ? &Jv_vj : nullptr);
  if (q_tau) *q_tau = q;
  if (v_tau) *v_tau = v;
  const auto stack = [d](const MatX& a, const MatX& b, MatX* out) {
    out->resize(d, 2 * d);
    out->leftCols(d) = a;
    out->rightCols(d) = b;
  };
  if (J_q_xi) stack(Jq_qi, Jq_vi, J_q_xi);
  if (J_q_xip1) stack(Jq_qj, Jq_vj, J_q_xip1);
  if (J_v_xi) stack(Jv_qi, Jv_vi, J_v_xi);
  if (J_v_xip1) stack(Jv_qj, Jv_vj, J_v_xip1);
}

}  // namespace rhap::planning
