#include "rhap/graph/noise.h"

#include <Eigen/Cholesky>
#include <cassert>
#include <cmath>
#include <string>

#include "rhap/core/error.h"

namespace rhap::graph {
namespace {

// Throws unless A is square, non-empty, finite, symmetric and positive definite. `what` names
// the matrix in the message.
Eigen::LLT<MatX> checked_llt(const MatX& A, const std::string& where, const std::string& what) {
  check(A.rows() > 0 && A.rows() == A.cols(), where,
        what + " must be square and non-empty, got " + std::to_string(A.rows()) + "x" +
            std::to_string(A.cols()));
  check(A.allFinite(), where, what + " has a non-finite entry");
  const double scale = A.cwiseAbs().maxCoeff();
  check((A - A.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale, where,
        what + " must be symmetric");
  Eigen::LLT<MatX> llt(A);
  bool ok = llt.info() == Eigen::Success;
  if (ok) {
    const MatX L = llt.matrixL();
    for (int i = 0; i < A.rows(); ++i) ok = ok && L(i, i) > 0.0 && std::isfinite(L(i, i));
  }
  check(ok, where, what + " must be positive definite");
  return llt;
}

}  // namespace

GaussianNoise GaussianNoise::isotropic(int dim, double sigma) {
  check(dim >= 1, "GaussianNoise::isotropic", "dim must be >= 1, got " + std::to_string(dim));
  check(std::isfinite(sigma) && sigma > 0.0, "GaussianNoise::isotropic",
        "sigma must be finite and > 0, got " + std::to_string(sigma));
  return diagonal(VecX::Constant(dim, sigma));
}

GaussianNoise GaussianNoise::diagonal(const VecX& sigmas) {
  check(sigmas.size() >= 1, "GaussianNoise::diagonal", "needs at least one sigma");
  for (int i = 0; i < sigmas.size(); ++i) {
    check(std::isfinite(sigmas[i]) && sigmas[i] > 0.0, "GaussianNoise::diagonal",
          "sigma[" + std::to_string(i) + "] must be finite and > 0, got " +
              std::to_string(sigmas[i]));
  }
  GaussianNoise n;
  n.diagonal_ = true;
  n.inv_sigmas_ = sigmas.cwiseInverse();
  n.R_ = n.inv_sigmas_.asDiagonal();
  return n;
}

GaussianNoise GaussianNoise::covariance(const MatX& cov) {
  // Σ = L Lᵀ ⇒ Σ⁻¹ = L⁻ᵀ L⁻¹; factor Σ⁻¹ = UᵀU again to get the upper-triangular R = U.
  const Eigen::LLT<MatX> llt = checked_llt(cov, "GaussianNoise::covariance", "covariance");
  const MatX info = llt.solve(MatX::Identity(cov.rows(), cov.cols()));
  return information(0.5 * (info + info.transpose()));
}

GaussianNoise GaussianNoise::information(const MatX& info) {
  const Eigen::LLT<MatX> llt = checked_llt(info, "GaussianNoise::information", "information");
  GaussianNoise n;
  n.R_ = llt.matrixU();
  // Keep the fast path when the matrix happens to be diagonal.
  const MatX off = n.R_ - MatX(n.R_.diagonal().asDiagonal());
  if (off.cwiseAbs().maxCoeff() == 0.0) {
    n.diagonal_ = true;
    n.inv_sigmas_ = n.R_.diagonal();
  }
  return n;
}

VecX GaussianNoise::whiten(const VecX& v) const {
  VecX out = v;
  whiten_in_place(&out);
  return out;
}

MatX GaussianNoise::whiten(const MatX& M) const {
  MatX out = M;
  whiten_in_place(&out);
  return out;
}

void GaussianNoise::whiten_in_place(VecX* v) const {
  assert(v->size() == dim());
  if (diagonal_) {
    v->array() *= inv_sigmas_.array();
  } else {
    // Row i of R·v only reads v[i..n), which is not yet overwritten when going down the rows.
    const int n = dim();
    for (int i = 0; i < n; ++i) (*v)[i] = R_.row(i).tail(n - i).dot(v->tail(n - i));
  }
}

void GaussianNoise::whiten_in_place(MatX* M) const {
  assert(M->rows() == dim());
  if (diagonal_) {
    M->array().colwise() *= inv_sigmas_.array();
  } else {
    const int n = dim();
    for (int c = 0; c < M->cols(); ++c) {
      for (int i = 0; i < n; ++i) {
        (*M)(i, c) = R_.row(i).tail(n - i).dot(M->col(c).tail(n - i));
      }
    }
  }
}

}  // namespace rhap::graph
