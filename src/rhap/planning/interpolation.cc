#include "rhap/planning/interpolation.h"

#include <string>

#include "rhap/core/error.h"
#include "rhap/gp/se2.h"

namespace rhap::planning {
namespace {

void check_pair(const VecX& x_i, const VecX& x_ip1, int d) {
  // Runs for every interpolated factor in every LM step: messages only on failure.
  if (x_i.size() != 2 * d || x_ip1.size() != 2 * d) {
    throw Error("interpolate_state: states have sizes " + std::to_string(x_i.size()) + " and " +
                std::to_string(x_ip1.size()) +
                "; the interpolator expects 2·dof = " + std::to_string(2 * d));
  }
  if (!x_i.allFinite() || !x_ip1.allFinite()) {
    throw Error("interpolate_state: states must be finite");
  }
}

// d × 2d block [a·I, b·I].
void scaled_identity_pair(double a, double b, int d, MatX* out) {
  out->setZero(d, 2 * d);
  out->leftCols(d).diagonal().setConstant(a);
  out->rightCols(d).diagonal().setConstant(b);
}

}  // namespace

// The same formulas as gp::linear_interpolate / gp::lie_interpolate (the oracles in the tests),
// written for the structure of their Jacobians: in the Lie form every d×d block is a 3×3 SE(2)
// block plus a multiple of the identity on the joints, so nothing here is a dense product and
// nothing allocates once the outputs have their sizes.
void interpolate_state(robot::BaseType base, const VecX& x_i, const VecX& x_ip1,
                       const gp::GpInterpolator& interp, VecX* q_tau, VecX* v_tau, MatX* J_q_xi,
                       MatX* J_q_xip1, MatX* J_v_xi, MatX* J_v_xip1) {
  const int d = interp.dof();
  check_pair(x_i, x_ip1, d);
  const Eigen::Matrix2d& L = interp.lambda_coeff();
  const Eigen::Matrix2d& P = interp.psi_coeff();
  if (base == robot::BaseType::kVector) {
    // x(τ) = (L ⊗ I)·x_i + (P ⊗ I)·x_{i+1}, row block 0 = q, 1 = q̇.
    if (q_tau) {
      *q_tau = L(0, 0) * x_i.head(d) + L(0, 1) * x_i.tail(d) + P(0, 0) * x_ip1.head(d) +
               P(0, 1) * x_ip1.tail(d);
    }
    if (v_tau) {
      *v_tau = L(1, 0) * x_i.head(d) + L(1, 1) * x_i.tail(d) + P(1, 0) * x_ip1.head(d) +
               P(1, 1) * x_ip1.tail(d);
    }
    if (J_q_xi) scaled_identity_pair(L(0, 0), L(0, 1), d, J_q_xi);
    if (J_q_xip1) scaled_identity_pair(P(0, 0), P(0, 1), d, J_q_xip1);
    if (J_v_xi) scaled_identity_pair(L(1, 0), L(1, 1), d, J_v_xi);
    if (J_v_xip1) scaled_identity_pair(P(1, 0), P(1, 1), d, J_v_xip1);
    return;
  }
  // Lie form (gp/lie_prior.h): r = Log(q_i⁻¹∘q_{i+1}), ξ = L₀₁·v_i + P₀₀·r + P₀₁·v_{i+1},
  // q(τ) = q_i∘Exp(ξ), v(τ) = L₁₁·v_i + P₁₀·r + P₁₁·v_{i+1}. With J_r_qi = diag(A_i, −I),
  // J_r_qip1 = diag(A_j, I), ∂q/∂q_i = diag(C_a, I), ∂q/∂ξ = diag(G, I):
  //   ∂q/∂q_i = diag(C_a + P₀₀·G·A_i, (1 − P₀₀)·I),  ∂q/∂v_i = L₀₁·diag(G, I),
  //   ∂q/∂q_{i+1} = P₀₀·diag(G·A_j, I),              ∂q/∂v_{i+1} = P₀₁·diag(G, I),
  //   ∂v/∂q_i = P₁₀·diag(A_i, −I), ∂v/∂v_i = L₁₁·I, ∂v/∂q_{i+1} = P₁₀·diag(A_j, I), ∂v/∂v_{i+1} =
  //   P₁₁·I.
  if (d < 3) throw Error("interpolate_state: an SE(2) base needs dof >= 3");
  const int n = d - 3;
  const auto qi = x_i.head(d), vi = x_i.tail(d), qj = x_ip1.head(d), vj = x_ip1.tail(d);
  gp::se2::Mat3 J_b_a, J_b_b, J_l_b;
  const bool need_Jr = J_q_xi || J_q_xip1 || J_v_xi || J_v_xip1;
  const Vec3 b = gp::se2::between(qi.head<3>(), qj.head<3>(), need_Jr ? &J_b_a : nullptr,
                                  need_Jr ? &J_b_b : nullptr);
  const Vec3 r3 = gp::se2::log(b, need_Jr ? &J_l_b : nullptr);
  gp::se2::Mat3 A_i, A_j;
  if (need_Jr) {
    A_i = J_l_b * J_b_a;
    A_j = J_l_b * J_b_b;
  }
  // r's joint part is q_j − q_i.
  const auto r_joint = [&](int k) { return qj[3 + k] - qi[3 + k]; };

  if (q_tau || J_q_xi || J_q_xip1) {
    Vec3 xi3;
    for (int c = 0; c < 3; ++c) xi3[c] = L(0, 1) * vi[c] + P(0, 0) * r3[c] + P(0, 1) * vj[c];
    gp::se2::Mat3 J_e_xi, J_c_a, J_c_b;
    const bool need_G = J_q_xi || J_q_xip1;
    const Vec3 E = gp::se2::exp(xi3, need_G ? &J_e_xi : nullptr);
    const Vec3 c3 =
        gp::se2::compose(qi.head<3>(), E, J_q_xi ? &J_c_a : nullptr, need_G ? &J_c_b : nullptr);
    if (q_tau) {
      q_tau->resize(d);
      q_tau->head<3>() = c3;
      for (int k = 0; k < n; ++k) {
        const double xk = L(0, 1) * vi[3 + k] + P(0, 0) * r_joint(k) + P(0, 1) * vj[3 + k];
        (*q_tau)[3 + k] = qi[3 + k] + xk;
      }
    }
    if (need_G) {
      const gp::se2::Mat3 G = J_c_b * J_e_xi;
      if (J_q_xi) {
        J_q_xi->setZero(d, 2 * d);
        J_q_xi->topLeftCorner<3, 3>() = J_c_a + P(0, 0) * (G * A_i);
        J_q_xi->block<3, 3>(0, d) = L(0, 1) * G;
        for (int k = 3; k < d; ++k) {
          (*J_q_xi)(k, k) = 1.0 + P(0, 0) * -1.0;
          (*J_q_xi)(k, d + k) = L(0, 1);
        }
      }
      if (J_q_xip1) {
        J_q_xip1->setZero(d, 2 * d);
        J_q_xip1->topLeftCorner<3, 3>() = P(0, 0) * (G * A_j);
        J_q_xip1->block<3, 3>(0, d) = P(0, 1) * G;
        for (int k = 3; k < d; ++k) {
          (*J_q_xip1)(k, k) = P(0, 0);
          (*J_q_xip1)(k, d + k) = P(0, 1);
        }
      }
    }
  }
  if (v_tau) {
    v_tau->resize(d);
    for (int c = 0; c < 3; ++c) (*v_tau)[c] = L(1, 1) * vi[c] + P(1, 0) * r3[c] + P(1, 1) * vj[c];
    for (int k = 0; k < n; ++k) {
      (*v_tau)[3 + k] = L(1, 1) * vi[3 + k] + P(1, 0) * r_joint(k) + P(1, 1) * vj[3 + k];
    }
  }
  if (J_v_xi) {
    J_v_xi->setZero(d, 2 * d);
    J_v_xi->topLeftCorner<3, 3>() = P(1, 0) * A_i;
    for (int k = 3; k < d; ++k) (*J_v_xi)(k, k) = -P(1, 0);
    J_v_xi->rightCols(d).diagonal().setConstant(L(1, 1));
  }
  if (J_v_xip1) {
    J_v_xip1->setZero(d, 2 * d);
    J_v_xip1->topLeftCorner<3, 3>() = P(1, 0) * A_j;
    for (int k = 3; k < d; ++k) (*J_v_xip1)(k, k) = P(1, 0);
    J_v_xip1->rightCols(d).diagonal().setConstant(P(1, 1));
  }
}

}  // namespace rhap::planning
