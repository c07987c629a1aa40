#include "rhap/perception/assignment.h"

#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::perception {

std::vector<int> assign_min_cost(const MatX& cost, double gate) {
  const int n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  check(!cost.hasNaN(), "assign_min_cost", "the cost matrix holds NaN");
  std::vector<int> result(n, -1);
  if (n == 0 || m == 0) return result;
  // Square problem of size N = n + m: row i may take a real column j (cost c_ij when allowed)
  // or its own dummy column m + i (cost `big`); dummy rows n + j take column j or any dummy at 0.
  // Forbidden pairs cost more than leaving both unassigned, so they are never chosen.
  double max_allowed = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (cost(i, j) <= gate && std::isfinite(cost(i, j)))
        max_allowed = std::max(max_allowed, std::abs(cost(i, j)));
  const double big = 2.0 * max_allowed + 1.0;  // > any allowed pair, < any forbidden one
  const double forbidden = 4.0 * big * (n + m);
  const int N = n + m;
  auto c = [&](int i, int j) -> double {
    if (i < n && j < m) {
      const double v = cost(i, j);
      return (v <= gate && std::isfinite(v)) ? v : forbidden;
    }
    if (i < n) return j - m == i ? big : forbidden;  // row i's own dummy column
    if (j < m) return j == i - n ? big : forbidden;  // column j's own dummy row
    return 0.0;                                      // dummy row with dummy column
  };
  // Potentials u (rows), v (columns), 1-based with column 0 as the virtual start.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(N + 1, 0.0), v(N + 1, 0.0);
  std::vector<int> p(N + 1, 0), way(N + 1, 0);
  for (int i = 1; i <= N; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(N + 1, inf);
    std::vector<char> used(N + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= N; ++j) {
        if (used[j]) continue;
        const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (int j = 0; j <= N; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= m; ++j) {
    const int i = p[j] - 1;
    if (i >= 0 && i < n && c(i, j - 1) < forbidden) result[i] = j - 1;
  }
  return result;
}

}  // namespace rhap::perception
