#pragma once
// Central-difference Jacobian of a vector function: the oracle for the gp module's analytic
// Jacobians (local to tests/gp/).
#include <functional>
#include <limits>

#include "rhap/core/types.h"

namespace rhap::gp::testing {

// ∂f/∂x at x by central differences with step h (columns = coordinates of x).
inline MatX numeric_jacobian(const std::function<VecX(const VecX&)>& f, const VecX& x,
                             double h = 1e-6) {
  const VecX f0 = f(x);
  MatX J(f0.size(), x.size());
  for (int a = 0; a < x.size(); ++a) {
    VecX xp = x, xm = x;
    xp[a] += h;
    xm[a] -= h;
    J.col(a) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

// Largest absolute entry of A − B; +inf when the shapes differ.
inline double max_abs_diff(const MatX& A, const MatX& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols()) return std::numeric_limits<double>::infinity();
  if (A.size() == 0) return 0.0;
  return (A - B).cwiseAbs().maxCoeff();
}

}  // namespace rhap::gp::testing
