#include "rhap/gp/constant_velocity.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "rhap/core/error.h"

namespace rhap::gp {
namespace {

// A ⊗ I_d for a 2×2 A.
MatX kron_identity(const Eigen::Matrix2d& A, int d) {
  MatX K = MatX::Zero(2 * d, 2 * d);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) K.block(r * d, c * d, d, d).diagonal().setConstant(A(r, c));
  }
  return K;
}

// A ⊗ B for a 2×2 A.
MatX kron(const Eigen::Matrix2d& A, const MatX& B) {
  const int d = static_cast<int>(B.rows());
  MatX K(2 * d, 2 * d);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) K.block(r * d, c * d, d, d) = A(r, c) * B;
  }
  return K;
}

// The checks below run on the solver's hot path: messages are only built on failure.
void check_positive_time(double t_s, const char* where, const char* name) {
  if (!(std::isfinite(t_s) && t_s > 0.0)) {
    throw Error(std::string(where) + ": " + name + " = " + std::to_string(t_s) +
                " s; must be finite and > 0");
  }
}

// Checks (τ, Δt) for interpolation and returns the 2×2 coefficient matrices of Λ and Ψ: the cubic
// Hermite basis h00 = 2s³−3s²+1, h10 = s³−2s²+s, h01 = −2s³+3s², h11 = s³−s² in s = τ/Δt, with
// position rows (h00, Δt·h10 | h01, Δt·h11) and velocity rows their τ-derivatives.
void interpolation_coeffs(double tau_s, double dt_s, const char* where, Eigen::Matrix2d* L,
                          Eigen::Matrix2d* P) {
  check_positive_time(dt_s, where, "dt_s");
  if (!(std::isfinite(tau_s) && tau_s >= 0.0 && tau_s <= dt_s)) {
    throw Error(std::string(where) + ": tau_s = " + std::to_string(tau_s) +
                " s; must be finite and in [0, dt_s = " + std::to_string(dt_s) + "]");
  }
  const double s = tau_s / dt_s, s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  *L << h00, dt_s * h10, d00 / dt_s, d10;
  *P << h01, dt_s * h11, d01 / dt_s, d11;
}

MatX qc_inverse(const MatX& Qc) {
  const Eigen::LLT<MatX> llt(Qc);
  return llt.solve(MatX::Identity(Qc.rows(), Qc.cols()));
}

void check_state_pair(const VecX& x_i, const VecX& x_ip1, const char* where) {
  const std::string w = where;
  if (!(x_i.size() >= 2 && x_i.size() % 2 == 0)) {
    throw Error(w + ": x_i has size " + std::to_string(x_i.size()) +
                "; must be 2·dof with dof >= 1");
  }
  if (x_ip1.size() != x_i.size()) {
    throw Error(w + ": x_ip1 has size " + std::to_string(x_ip1.size()) +
                "; must equal the size of x_i (" + std::to_string(x_i.size()) + ")");
  }
  if (!(x_i.allFinite() && x_ip1.allFinite())) throw Error(w + ": states must be finite");
}

}  // namespace

void check_qc(const MatX& Qc, const char* where) {
  check(Qc.rows() >= 1 && Qc.rows() == Qc.cols(), where,
        "Qc is " + std::to_string(Qc.rows()) + "×" + std::to_string(Qc.cols()) +
            "; must be square d×d with d >= 1");
  check(Qc.allFinite(), where, "Qc must be finite");
  const double scale = Qc.cwiseAbs().maxCoeff();
  check((Qc - Qc.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale, where, "Qc must be symmetric");
  const Eigen::LLT<MatX> llt(Qc);
  check(scale > 0.0 && llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 0.0,
        where, "Qc must be positive definite");
}

MatX phi(double tau_s, int dof) {
  if (!std::isfinite(tau_s)) throw Error("gp::phi: tau_s must be finite");
  if (dof < 1) throw Error("gp::phi: dof = " + std::to_string(dof) + "; must be >= 1");
  MatX P = MatX::Identity(2 * dof, 2 * dof);
  P.topRightCorner(dof, dof).diagonal().setConstant(tau_s);
  return P;
}

MatX q_matrix(double tau_s, const MatX& Qc) {
  check_positive_time(tau_s, "gp::q_matrix", "tau_s");
  check_qc(Qc, "gp::q_matrix");
  const double t = tau_s;
  Eigen::Matrix2d A;
  A << t * t * t / 3.0, t * t / 2.0, t * t / 2.0, t;
  return kron(A, Qc);
}

MatX q_inverse(double tau_s, const MatX& Qc) {
  check_positive_time(tau_s, "gp::q_inverse", "tau_s");
  check_qc(Qc, "gp::q_inverse");
  const double t = tau_s;
  Eigen::Matrix2d A;
  A << 12.0 / (t * t * t), -6.0 / (t * t), -6.0 / (t * t), 4.0 / t;
  return kron(A, qc_inverse(Qc));
}

MatX sqrt_information(double dt_s, const MatX& Qc) {
  check_positive_time(dt_s, "gp::sqrt_information", "dt_s");
  check_qc(Qc, "gp::sqrt_information");
  const int d = static_cast<int>(Qc.rows());
  // Reversed Cholesky: P·Qc·P = L·Lᵀ (P the exchange matrix) gives S = P·L⁻¹·P, upper triangular,
  // with SᵀS = P·(P·Qc·P)⁻¹·P = Qc⁻¹.
  const MatX Qr = Qc.reverse();  // P·Qc·P
  const Eigen::LLT<MatX> llt(Qr);
  const MatX Linv = llt.matrixL().solve(MatX::Identity(d, d));
  const MatX S = Linv.reverse();
  const double t = dt_s, rt = std::sqrt(t);
  Eigen::Matrix2d U;
  U << std::sqrt(12.0) / (t * rt), -std::sqrt(3.0) / rt, 0.0, 1.0 / rt;
  return kron(U, S);
}

MatX lambda_matrix(double tau_s, double dt_s, const MatX& Qc) {
  Eigen::Matrix2d L, P;
  interpolation_coeffs(tau_s, dt_s, "gp::lambda_matrix", &L, &P);
  check_qc(Qc, "gp::lambda_matrix");
  return kron_identity(L, static_cast<int>(Qc.rows()));
}

MatX psi_matrix(double tau_s, double dt_s, const MatX& Qc) {
  Eigen::Matrix2d L, P;
  interpolation_coeffs(tau_s, dt_s, "gp::psi_matrix", &L, &P);
  check_qc(Qc, "gp::psi_matrix");
  return kron_identity(P, static_cast<int>(Qc.rows()));
}

GpInterpolator::GpInterpolator(double tau_s, double dt_s, const MatX& Qc)
    : tau_s_(tau_s), dt_s_(dt_s), dof_(static_cast<int>(Qc.rows())) {
  interpolation_coeffs(tau_s, dt_s, "gp::GpInterpolator", &lambda_coeff_, &psi_coeff_);
  check_qc(Qc, "gp::GpInterpolator");
  lambda_ = kron_identity(lambda_coeff_, dof_);
  psi_ = kron_identity(psi_coeff_, dof_);
}

VecX linear_prior_error(const VecX& x_i, const VecX& x_ip1, double dt_s, MatX* J_e_xi,
                        MatX* J_e_xip1) {
  check_state_pair(x_i, x_ip1, "gp::linear_prior_error");
  check_positive_time(dt_s, "gp::linear_prior_error", "dt_s");
  const int d = static_cast<int>(x_i.size() / 2);
  VecX e = x_i - x_ip1;
  e.head(d) += dt_s * x_i.tail(d);
  if (J_e_xi) *J_e_xi = phi(dt_s, d);
  if (J_e_xip1) *J_e_xip1 = -MatX::Identity(2 * d, 2 * d);
  return e;
}

VecX linear_interpolate(const VecX& x_i, const VecX& x_ip1, const GpInterpolator& interp,
                        MatX* J_xtau_xi, MatX* J_xtau_xip1) {
  check_state_pair(x_i, x_ip1, "gp::linear_interpolate");
  if (x_i.size() != 2 * interp.dof()) {
    throw Error("gp::linear_interpolate: states have size " + std::to_string(x_i.size()) +
                "; the interpolator expects 2·dof = " + std::to_string(2 * interp.dof()));
  }
  const int d = interp.dof();
  const Eigen::Matrix2d& L = interp.lambda_coeff();
  const Eigen::Matrix2d& P = interp.psi_coeff();
  VecX x(2 * d);
  for (int r = 0; r < 2; ++r) {
    x.segment(r * d, d) = L(r, 0) * x_i.head(d) + L(r, 1) * x_i.tail(d) + P(r, 0) * x_ip1.head(d) +
                          P(r, 1) * x_ip1.tail(d);
  }
  if (J_xtau_xi) *J_xtau_xi = interp.lambda();
  if (J_xtau_xip1) *J_xtau_xip1 = interp.psi();
  return x;
}

}  // namespace rhap::gp
