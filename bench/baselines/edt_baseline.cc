#include "baselines/edt_baseline.h"

#include <cmath>
#include <limits>
#include <vector>

#include "rhap/core/error.h"

namespace rhap::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Textbook 1-D lower envelope: d(q) = min_p w²(q − p)² + f(p), skipping sites with f = +inf.
// Intersection of the parabolas of p < r: s = ((f_r + w²r²) − (f_p + w²p²)) / (2w²(r − p)).
void envelope_1d(const std::vector<double>& f, std::vector<double>& d, double w2,
                 std::vector<int64_t>& v, std::vector<double>& z) {
  const int64_t n = static_cast<int64_t>(f.size());
  int64_t k = -1;
  for (int64_t q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    double s = 0.0;
    while (true) {
      const int64_t p = v[k];
      s = ((f[q] + w2 * double(q) * double(q)) - (f[p] + w2 * double(p) * double(p))) /
          (2.0 * w2 * double(q - p));
      if (s <= z[k]) {
        --k;  // never below 0: z[0] = −inf
      } else {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int64_t q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  k = 0;
  for (int64_t q = 0; q < n; ++q) {
    while (z[k + 1] < double(q)) ++k;
    const double dq = double(q - v[k]);
    d[q] = w2 * dq * dq + f[v[k]];
  }
}

}  // namespace

template <int D>
void baseline_squared_edt(const grid::OccupancyGrid<D>& occupancy, distance::EdtTarget target,
                          grid::Grid<float, D>* out) {
  check(out != nullptr, "baseline_squared_edt", "output grid pointer is null");
  const grid::GridGeometry<D>& geo = occupancy.geometry();
  geo.validate("baseline_squared_edt");
  if (!(out->geometry() == geo)) *out = grid::Grid<float, D>(geo);
  const bool to_occupied = target == distance::EdtTarget::kOccupied;
  for (int64_t i = 0; i < occupancy.count(); ++i) {
    const bool is_target = (occupancy[i] != 0) == to_occupied;
    (*out)[i] = is_target ? 0.0f : std::numeric_limits<float>::infinity();
  }
  for (int a = 0; a < D; ++a) {
    const int64_t n = geo.size[a];
    const int64_t stride = geo.stride(a);
    const double w2 = geo.voxel_size_m[a] * geo.voxel_size_m[a];
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int64_t> v(n);
    // Lines along axis a start at outer·(stride·n) + inner, inner < stride.
    const int64_t n_outer = geo.count() / (stride * n);
    for (int64_t outer = 0; outer < n_outer; ++outer) {
      for (int64_t inner = 0; inner < stride; ++inner) {
        const int64_t start = outer * stride * n + inner;
        for (int64_t q = 0; q < n; ++q) f[q] = (*out)[start + q * stride];
        envelope_1d(f, d, w2, v, z);
        for (int64_t q = 0; q < n; ++q) (*out)[start + q * stride] = static_cast<float>(d[q]);
      }
    }
  }
}

template <int D>
void baseline_signed_distance(const grid::OccupancyGrid<D>& occupancy, grid::Grid<float, D>* out) {
  check(out != nullptr, "baseline_signed_distance", "output grid pointer is null");
  grid::Grid<float, D> to_free;
  baseline_squared_edt(occupancy, distance::EdtTarget::kOccupied, out);
  baseline_squared_edt(occupancy, distance::EdtTarget::kFree, &to_free);
  for (int64_t i = 0; i < out->count(); ++i) {
    (*out)[i] = std::sqrt((*out)[i]) - std::sqrt(to_free[i]);
  }
}

template void baseline_squared_edt<2>(const grid::OccupancyGrid<2>&, distance::EdtTarget,
                                      grid::Grid<float, 2>*);
template void baseline_squared_edt<3>(const grid::OccupancyGrid<3>&, distance::EdtTarget,
                                      grid::Grid<float, 3>*);
template void baseline_signed_distance<2>(const grid::OccupancyGrid<2>&, grid::Grid<float, 2>*);
template void baseline_signed_distance<3>(const grid::OccupancyGrid<3>&, grid::Grid<float, 3>*);

}  // namespace rhap::bench
