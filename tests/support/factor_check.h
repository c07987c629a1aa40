#pragma once
// The one property check every factor in rhap passes: its analytic Jacobians agree with central
// differences, ∂e/∂x_j[c] ≈ (e(x_j + h·u_c) − e(x_j − h·u_c)) / 2h, entry by entry within
// tol·max(1, |numeric|); the residual has length dim() and is the same with and without
// Jacobians requested. Usable from any gtest (failures are ADD_FAILURE with the factor and key).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/graph/factor.h"

namespace rhap::testing {

namespace factor_check_detail {
inline VecX eval(const graph::Factor& f, const std::vector<VecX>& x, std::vector<MatX>* J) {
  std::vector<const VecX*> ptrs;
  for (const VecX& v : x) ptrs.push_back(&v);
  VecX e;
  f.evaluate(ptrs, &e, J);
  return e;
}
}  // namespace factor_check_detail

// ∂e/∂x[j] for every argument j by central differences with step `step`.
inline std::vector<MatX> numeric_jacobians(const graph::Factor& f, const std::vector<VecX>& x,
                                           double step = 1e-6) {
  std::vector<MatX> J(x.size());
  for (size_t j = 0; j < x.size(); ++j) {
    J[j].resize(f.dim(), x[j].size());
    for (int c = 0; c < x[j].size(); ++c) {
      std::vector<VecX> xp = x, xm = x;
      xp[j][c] += step;
      xm[j][c] -= step;
      const VecX ep = factor_check_detail::eval(f, xp, nullptr);
      const VecX em = factor_check_detail::eval(f, xm, nullptr);
      J[j].col(c) = (ep - em) / (2.0 * step);
    }
  }
  return J;
}

// The analytic Jacobians of f at x (x[j] is variable keys()[j]).
inline std::vector<MatX> analytic_jacobians(const graph::Factor& f, const std::vector<VecX>& x) {
  std::vector<MatX> J(f.keys().size());
  factor_check_detail::eval(f, x, &J);
  return J;
}

// Adds a gtest failure (naming the factor, the key and the worst entries) unless the analytic
// Jacobians of f at x match numeric ones within tol·max(1, |numeric|) per entry.
inline void expect_jacobians_match(const graph::Factor& f, const std::vector<VecX>& x,
                                   double step = 1e-6, double tol = 1e-5) {
  const std::string who = "factor '" + f.name() + "'";
  if (x.size() != f.keys().size()) {
    ADD_FAILURE() << who << ": got " << x.size() << " arguments for " << f.keys().size() << " keys";
    return;
  }
  std::vector<MatX> Ja(f.keys().size());
  const VecX e_with = factor_check_detail::eval(f, x, &Ja);
  const VecX e_without = factor_check_detail::eval(f, x, nullptr);
  if (e_with.size() != f.dim() || e_without.size() != f.dim()) {
    ADD_FAILURE() << who << ": residual length " << e_with.size() << " / " << e_without.size()
                  << " (with / without Jacobians), dim() is " << f.dim();
    return;
  }
  if (!e_with.allFinite()) {
    ADD_FAILURE() << who << ": residual is not finite: " << e_with.transpose();
    return;
  }
  if ((e_with - e_without).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + e_with.cwiseAbs().maxCoeff())) {
    ADD_FAILURE() << who << ": residual differs with and without Jacobians:\n"
                  << e_with.transpose() << "\n"
                  << e_without.transpose();
  }
  const std::vector<MatX> Jn = numeric_jacobians(f, x, step);
  for (size_t j = 0; j < x.size(); ++j) {
    const int key = f.keys()[j];
    if (Ja[j].rows() != f.dim() || Ja[j].cols() != x[j].size()) {
      ADD_FAILURE() << who << " key " << key << " (argument " << j << "): Jacobian is "
                    << Ja[j].rows() << "x" << Ja[j].cols() << ", expected " << f.dim() << "x"
                    << x[j].size();
      continue;
    }
    int bad = 0;
    double worst = 0.0;
    int wr = 0, wc = 0;
    for (int r = 0; r < Ja[j].rows(); ++r) {
      for (int c = 0; c < Ja[j].cols(); ++c) {
        const double a = Ja[j](r, c), n = Jn[j](r, c);
        const double excess = std::abs(a - n) / (tol * std::max(1.0, std::abs(n)));
        if (!(excess <= 1.0)) {
          ++bad;
          if (!(excess <= worst)) {
            worst = excess;
            wr = r;
            wc = c;
          }
        }
      }
    }
    if (bad > 0) {
      std::ostringstream os;
      os << who << " key " << key << " (argument " << j << "): " << bad
         << " Jacobian entries differ from central differences (step " << step << ", tol " << tol
         << "); worst at (" << wr << ", " << wc << "): analytic " << Ja[j](wr, wc) << ", numeric "
         << Jn[j](wr, wc) << "\nanalytic:\n"
         << Ja[j] << "\nnumeric:\n"
         << Jn[j];
      ADD_FAILURE() << os.str();
    }
  }
}

}  // namespace rhap::testing
