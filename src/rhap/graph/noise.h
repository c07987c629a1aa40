#pragma once
// Gaussian noise models for whitening residuals. For a raw residual r with covariance Σ the
// whitened residual is e = R·r with RᵀR = Σ⁻¹ (R upper triangular), so ½‖e‖² = ½ rᵀΣ⁻¹r and a
// Jacobian whitens the same way, J_e = R·J_r. Isotropic (Σ = σ²I) and diagonal models keep R
// diagonal and whiten with a scale per row.
#include "rhap/core/types.h"

namespace rhap::graph {

class GaussianNoise {
 public:
  // Σ = σ²·I_dim. Throws rhap::Error unless dim ≥ 1 and σ is finite and > 0.
  static GaussianNoise isotropic(int dim, double sigma);
  // Σ = diag(σ_i²). Throws rhap::Error unless every σ_i is finite and > 0 (and there is one).
  static GaussianNoise diagonal(const VecX& sigmas);
  // Full covariance Σ. Throws rhap::Error unless Σ is square, finite, symmetric (to 1e-9
  // relative) and positive definite.
  static GaussianNoise covariance(const MatX& cov);
  // From an information matrix Ω = Σ⁻¹ (same checks as covariance()).
  static GaussianNoise information(const MatX& info);

  int dim() const { return static_cast<int>(R_.rows()); }
  // The upper-triangular square-root information R, RᵀR = Σ⁻¹.
  const MatX& sqrt_information() const { return R_; }
  // True when R is diagonal (isotropic and diagonal models).
  bool is_diagonal() const { return diagonal_; }

  // R·v (v.size() == dim()).
  VecX whiten(const VecX& v) const;
  // R·M (M.rows() == dim()), e.g. a Jacobian.
  MatX whiten(const MatX& M) const;
  // In-place versions, no allocation (the hot path of factors).
  void whiten_in_place(VecX* v) const;
  void whiten_in_place(MatX* M) const;

 private:
  GaussianNoise() = default;
  MatX R_;           // upper-triangular square-root information
  VecX inv_sigmas_;  // diagonal of R when diagonal_
  bool diagonal_ = false;
};

}  // namespace rhap::graph
