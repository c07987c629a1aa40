#pragma once
// Central-difference derivatives: the oracle for every analytic gradient and Jacobian in rhap.
#include <functional>

#include "rhap/core/types.h"

namespace rhap::testing {

// ∇f(x) by central differences with step h.
template <int D>
Vec<D> numeric_gradient(const std::function<double(const Vec<D>&)>& f, const Vec<D>& x,
                        double h = 1e-6) {
  Vec<D> g;
  for (int a = 0; a < D; ++a) {
    Vec<D> xp = x, xm = x;
    xp[a] += h;
    xm[a] -= h;
    g[a] = (f(xp) - f(xm)) / (2 * h);
  }
  return g;
}

}  // namespace rhap::testing
