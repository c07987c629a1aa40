#pragma once
// The constant-velocity ("white noise on acceleration") GP prior of GPMP2 (reference
// original-release.md §2.1–2.2). State x = [q; v] ∈ R^{2d} (all positions, then all velocities);
// Qc is the d×d power-spectral density (square, symmetric positive definite).
//   Φ(τ) = [[I, τI], [0, I]],   Q(τ) = [[τ³/3·Qc, τ²/2·Qc], [τ²/2·Qc, τ·Qc]],
//   Q⁻¹(τ) = [[12τ⁻³·Qc⁻¹, −6τ⁻²·Qc⁻¹], [−6τ⁻²·Qc⁻¹, 4τ⁻¹·Qc⁻¹]].
// Every function throws rhap::Error on a non-finite or out-of-range time, a bad dof or a Qc that
// is not square SPD; the message names the function and what is allowed.
#include "rhap/core/types.h"

namespace rhap::gp {

// Throws rhap::Error (naming `where`) unless Qc is non-empty, square, finite, symmetric (to a
// relative 1e-9) and positive definite.
void check_qc(const MatX& Qc, const char* where);

// Φ(τ) (2·dof × 2·dof). Any finite τ is allowed (Φ(−τ) = Φ(τ)⁻¹); dof >= 1.
MatX phi(double tau_s, int dof);

// Q(τ), the process covariance accumulated over τ: ∫₀^τ Φ(s)·[0; I]·Qc·[0, I]·Φ(s)ᵀ ds.
// τ finite and > 0.
MatX q_matrix(double tau_s, const MatX& Qc);

// Q(τ)⁻¹ in closed form (above). τ finite and > 0.
MatX q_inverse(double tau_s, const MatX& Qc);

// Upper-triangular R with RᵀR = Q(Δt)⁻¹ (the whitening matrix: cost ½‖R·e‖² = ½eᵀQ⁻¹e).
// Computed without forming Q or Q⁻¹: R = U ⊗ S with U = [[√12·Δt^−3/2, −√3·Δt^−1/2],
// [0, Δt^−1/2]] (the upper Cholesky factor of the scalar Q⁻¹) and S upper with SᵀS = Qc⁻¹ (from the
// reversed Cholesky factorisation of Qc). Δt finite and > 0.
MatX sqrt_information(double dt_s, const MatX& Qc);

// GP interpolation (GPMP2 GPutils.h): x(τ) = Λ(τ)·x_i + Ψ(τ)·x_{i+1} for 0 <= τ <= Δt, with
//   Λ(τ) = Φ(τ) − Q(τ)·Φ(Δt−τ)ᵀ·Q(Δt)⁻¹·Φ(Δt),   Ψ(τ) = Q(τ)·Φ(Δt−τ)ᵀ·Q(Δt)⁻¹.
// Qc cancels (both are Kronecker products (2×2) ⊗ I_d), and the 2×2 blocks are the cubic Hermite
// basis in s = τ/Δt, which is how they are evaluated: Λ(0) = I, Ψ(0) = 0, Λ(Δt) = 0, Ψ(Δt) = I
// hold exactly. Qc is still validated. Δt finite and > 0; τ finite in [0, Δt].
MatX lambda_matrix(double tau_s, double dt_s, const MatX& Qc);
MatX psi_matrix(double tau_s, double dt_s, const MatX& Qc);

// Λ(τ), Ψ(τ) precomputed for one (τ, Δt, Qc): planning evaluates many interpolated states at the
// same τ. lambda_coeff()/psi_coeff() are the 2×2 matrices with Λ = lambda_coeff ⊗ I_dof, e.g.
// position row: q(τ) = Λ₀₀·q_i + Λ₀₁·v_i + Ψ₀₀·q_{i+1} + Ψ₀₁·v_{i+1}.
class GpInterpolator {
 public:
  // Same checks as lambda_matrix.
  GpInterpolator(double tau_s, double dt_s, const MatX& Qc);

  double tau_s() const { return tau_s_; }
  double dt_s() const { return dt_s_; }
  int dof() const { return dof_; }
  const MatX& lambda() const { return lambda_; }  // 2·dof × 2·dof
  const MatX& psi() const { return psi_; }        // 2·dof × 2·dof
  const Eigen::Matrix2d& lambda_coeff() const { return lambda_coeff_; }
  const Eigen::Matrix2d& psi_coeff() const { return psi_coeff_; }

 private:
  double tau_s_;
  double dt_s_;
  int dof_;
  Eigen::Matrix2d lambda_coeff_;
  Eigen::Matrix2d psi_coeff_;
  MatX lambda_;
  MatX psi_;
};

// Linear GP prior residual (GPMP2 GaussianProcessPriorLinear): e = Φ(Δt)·x_i − x_{i+1}
// = [q_i + Δt·v_i − q_{i+1}; v_i − v_{i+1}], covariance Q(Δt). J_e_xi = Φ(Δt), J_e_xip1 = −I.
// x_i, x_ip1: equal even sizes 2·dof (dof >= 1), finite; Δt finite and > 0.
VecX linear_prior_error(const VecX& x_i, const VecX& x_ip1, double dt_s, MatX* J_e_xi = nullptr,
                        MatX* J_e_xip1 = nullptr);

// Linear interpolation x(τ) = Λ·x_i + Ψ·x_{i+1}; J_xtau_xi = Λ, J_xtau_xip1 = Ψ.
// x_i, x_ip1 of size 2·interp.dof().
VecX linear_interpolate(const VecX& x_i, const VecX& x_ip1, const GpInterpolator& interp,
                        MatX* J_xtau_xi = nullptr, MatX* J_xtau_xip1 = nullptr);

}  // namespace rhap::gp
