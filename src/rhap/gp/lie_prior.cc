#include "rhap/gp/lie_prior.h"

#include <cmath>
#include <string>

#include "rhap/core/error.h"
#include "rhap/gp/se2.h"

namespace rhap::gp {
namespace {

// These checks run on the solver's hot path: messages are only built on failure.
void check_config(const VecX& x, int d, const char* where, const char* name) {
  if (x.size() != d) {
    throw Error(std::string(where) + ": " + name + " has size " + std::to_string(x.size()) +
                "; must be " + std::to_string(d) +
                " (= [x, y, θ, joints…] / [v_x, v_y, ω, rates…], size >= 3)");
  }
  if (!x.allFinite()) throw Error(std::string(where) + ": " + name + " must be finite");
}

void check_min_size(int d, const char* where, const char* name) {
  if (d < 3) {
    throw Error(std::string(where) + ": " + name + " has size " + std::to_string(d) +
                "; must be >= 3 ([x, y, θ, joints…])");
  }
}

int check_four(const VecX& q_i, const VecX& v_i, const VecX& q_ip1, const VecX& v_ip1,
               const char* where) {
  const int d = static_cast<int>(q_i.size());
  check_min_size(d, where, "q_i");
  check_config(q_i, d, where, "q_i");
  check_config(v_i, d, where, "v_i");
  check_config(q_ip1, d, where, "q_ip1");
  check_config(v_ip1, d, where, "v_ip1");
  return d;
}

// Unchecked r = Log(q_i⁻¹∘q_{i+1}) with its Jacobians.
VecX log_between(const VecX& q_i, const VecX& q_ip1, MatX* J_r_qi, MatX* J_r_qip1) {
  const int d = static_cast<int>(q_i.size()), n = d - 3;
  se2::Mat3 J_b_a, J_b_b, J_l_b;
  const Vec3 b = se2::between(q_i.head<3>(), q_ip1.head<3>(), &J_b_a, &J_b_b);
  VecX r(d);
  r.head<3>() = se2::log(b, &J_l_b);
  r.tail(n) = q_ip1.tail(n) - q_i.tail(n);
  if (J_r_qi) {
    J_r_qi->setZero(d, d);
    J_r_qi->topLeftCorner<3, 3>() = J_l_b * J_b_a;
    J_r_qi->bottomRightCorner(n, n).diagonal().setConstant(-1.0);
  }
  if (J_r_qip1) {
    J_r_qip1->setZero(d, d);
    J_r_qip1->topLeftCorner<3, 3>() = J_l_b * J_b_b;
    J_r_qip1->bottomRightCorner(n, n).diagonal().setConstant(1.0);
  }
  return r;
}

// Unchecked q∘Exp(ξ) with its Jacobians.
VecX compose_exp(const VecX& q, const VecX& xi, MatX* J_out_q, MatX* J_out_xi) {
  const int d = static_cast<int>(q.size()), n = d - 3;
  se2::Mat3 J_e_xi, J_c_a, J_c_b;
  const Vec3 E = se2::exp(xi.head<3>(), J_out_xi ? &J_e_xi : nullptr);
  VecX out(d);
  out.head<3>() =
      se2::compose(q.head<3>(), E, J_out_q ? &J_c_a : nullptr, J_out_xi ? &J_c_b : nullptr);
  out.tail(n) = q.tail(n) + xi.tail(n);
  if (J_out_q) {
    J_out_q->setIdentity(d, d);
    J_out_q->topLeftCorner<3, 3>() = J_c_a;
  }
  if (J_out_xi) {
    J_out_xi->setIdentity(d, d);
    J_out_xi->topLeftCorner<3, 3>() = J_c_b * J_e_xi;
  }
  return out;
}

}  // namespace

VecX lie_log_between(const VecX& q_i, const VecX& q_ip1, MatX* J_r_qi, MatX* J_r_qip1) {
  const char* where = "gp::lie_log_between";
  const int d = static_cast<int>(q_i.size());
  check_min_size(d, where, "q_i");
  check_config(q_i, d, where, "q_i");
  check_config(q_ip1, d, where, "q_ip1");
  return log_between(q_i, q_ip1, J_r_qi, J_r_qip1);
}

VecX lie_compose_exp(const VecX& q, const VecX& xi, MatX* J_out_q, MatX* J_out_xi) {
  const char* where = "gp::lie_compose_exp";
  const int d = static_cast<int>(q.size());
  check_min_size(d, where, "q");
  check_config(q, d, where, "q");
  check_config(xi, d, where, "xi");
  return compose_exp(q, xi, J_out_q, J_out_xi);
}

VecX lie_prior_error(const VecX& q_i, const VecX& v_i, const VecX& q_ip1, const VecX& v_ip1,
                     double dt_s, MatX* J_e_qi, MatX* J_e_vi, MatX* J_e_qip1, MatX* J_e_vip1) {
  const char* where = "gp::lie_prior_error";
  const int d = check_four(q_i, v_i, q_ip1, v_ip1, where);
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw Error(std::string(where) + ": dt_s = " + std::to_string(dt_s) +
                " s; must be finite and > 0");
  }
  MatX J_r_qi, J_r_qip1;
  const VecX r =
      log_between(q_i, q_ip1, J_e_qi ? &J_r_qi : nullptr, J_e_qip1 ? &J_r_qip1 : nullptr);
  VecX e(2 * d);
  e.head(d) = r - dt_s * v_i;
  e.tail(d) = v_ip1 - v_i;
  if (J_e_qi) {
    J_e_qi->setZero(2 * d, d);
    J_e_qi->topRows(d) = J_r_qi;
  }
  if (J_e_vi) {
    J_e_vi->setZero(2 * d, d);
    J_e_vi->topRows(d).diagonal().setConstant(-dt_s);
    J_e_vi->bottomRows(d).diagonal().setConstant(-1.0);
  }
  if (J_e_qip1) {
    J_e_qip1->setZero(2 * d, d);
    J_e_qip1->topRows(d) = J_r_qip1;
  }
  if (J_e_vip1) {
    J_e_vip1->setZero(2 * d, d);
    J_e_vip1->bottomRows(d).diagonal().setConstant(1.0);
  }
  return e;
}

void lie_interpolate(const VecX& q_i, const VecX& v_i, const VecX& q_ip1, const VecX& v_ip1,
                     const GpInterpolator& interp, VecX* q_tau, VecX* v_tau, MatX* J_qtau_qi,
                     MatX* J_qtau_vi, MatX* J_qtau_qip1, MatX* J_qtau_vip1, MatX* J_vtau_qi,
                     MatX* J_vtau_vi, MatX* J_vtau_qip1, MatX* J_vtau_vip1) {
  const char* where = "gp::lie_interpolate";
  const int d = check_four(q_i, v_i, q_ip1, v_ip1, where);
  if (interp.dof() != d) {
    throw Error(std::string(where) + ": the interpolator has dof " + std::to_string(interp.dof()) +
                "; the states have " + std::to_string(d));
  }
  // Λ = L ⊗ I, Ψ = P ⊗ I: ξ = L₀₁·v_i + P₀₀·r + P₀₁·v_{i+1}, v(τ) = L₁₁·v_i + P₁₀·r + P₁₁·v_{i+1}.
  const Eigen::Matrix2d& L = interp.lambda_coeff();
  const Eigen::Matrix2d& P = interp.psi_coeff();
  const bool need_Jr = J_qtau_qi || J_qtau_qip1 || J_vtau_qi || J_vtau_qip1;
  MatX J_r_qi, J_r_qip1;
  const VecX r =
      log_between(q_i, q_ip1, need_Jr ? &J_r_qi : nullptr, need_Jr ? &J_r_qip1 : nullptr);

  if (q_tau || J_qtau_qi || J_qtau_vi || J_qtau_qip1 || J_qtau_vip1) {
    const VecX xi = L(0, 1) * v_i + P(0, 0) * r + P(0, 1) * v_ip1;
    const bool need_G = J_qtau_qi || J_qtau_vi || J_qtau_qip1 || J_qtau_vip1;
    MatX G_q, G_xi;
    const VecX q = compose_exp(q_i, xi, J_qtau_qi ? &G_q : nullptr, need_G ? &G_xi : nullptr);
    if (q_tau) *q_tau = q;
    if (J_qtau_qi) *J_qtau_qi = G_q + P(0, 0) * (G_xi * J_r_qi);
    if (J_qtau_vi) *J_qtau_vi = L(0, 1) * G_xi;
    if (J_qtau_qip1) *J_qtau_qip1 = P(0, 0) * (G_xi * J_r_qip1);
    if (J_qtau_vip1) *J_qtau_vip1 = P(0, 1) * G_xi;
  }
  if (v_tau) *v_tau = L(1, 1) * v_i + P(1, 0) * r + P(1, 1) * v_ip1;
  if (J_vtau_qi) *J_vtau_qi = P(1, 0) * J_r_qi;
  if (J_vtau_vi) *J_vtau_vi = L(1, 1) * MatX::Identity(d, d);
  if (J_vtau_qip1) *J_vtau_qip1 = P(1, 0) * J_r_qip1;
  if (J_vtau_vip1) *J_vtau_vip1 = P(1, 1) * MatX::Identity(d, d);
}

}  // namespace rhap::gp
