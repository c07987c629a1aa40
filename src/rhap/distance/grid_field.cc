#include "rhap/distance/grid_field.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

#include "rhap/distance/edt.h"

namespace rhap::distance {

template <int D>
double interpolate_grid(const grid::Grid<float, D>& values, const Vec<D>& c, Vec<D>* J_d_p) {
  const grid::GridGeometry<D>& g = values.geometry();
  int64_t base = 0;
  double t[D];
  int64_t step[D];
  for (int a = D - 1; a >= 0; --a) {
    // Lower corner index i0 in [0, size − 2] so that c = i0 + t with t in [0, 1]; an axis with a
    // single voxel has no neighbour (step 0).
    const int64_t n = g.size[a];
    int64_t i0 = n >= 2 ? static_cast<int64_t>(std::floor(c[a])) : 0;
    if (i0 > n - 2) i0 = n >= 2 ? n - 2 : 0;
    if (i0 < 0) i0 = 0;
    t[a] = n >= 2 ? c[a] - static_cast<double>(i0) : 0.0;
    step[a] = n >= 2 ? g.stride(a) : 0;
    base = base * n + i0;
  }
  double value = 0.0;
  double grad[D] = {};
  for (int corner = 0; corner < (1 << D); ++corner) {
    int64_t l = base;
    double w = 1.0;
    double dw[D];
    for (int a = 0; a < D; ++a) dw[a] = 1.0;
    for (int a = 0; a < D; ++a) {
      const bool hi = (corner >> a) & 1;
      l += hi ? step[a] : 0;
      const double wa = hi ? t[a] : 1.0 - t[a];
      w *= wa;
      for (int b = 0; b < D; ++b) dw[b] *= (b == a) ? (hi ? 1.0 : -1.0) : wa;
    }
    const double v = values[l];
    if (!std::isfinite(v)) {  // a cell touching an infinite value (no obstacle) answers it
      if (J_d_p) J_d_p->setZero();
      return v;
    }
    value += w * v;
    for (int a = 0; a < D; ++a) grad[a] += dw[a] * v;
  }
  if (J_d_p) {
    for (int a = 0; a < D; ++a) {
      (*J_d_p)[a] = step[a] != 0 ? grad[a] / g.voxel_size_m[a] : 0.0;
    }
  }
  return value;
}

namespace {

// The multilinear interpolant of interpolate_grid() at a continuous index c strictly known to lie
// in [0, size − 1] on every axis, with every size ≥ 2 (the planner's common case): the same
// products and sums in the same order (so the same bits), without the per-axis clamping and
// single-voxel branches, strides accumulated once, and no gradient work unless kGradient.
template <int D, bool kGradient>
double interpolate_inside(const float* values, const Veci<D>& size, const Vec<D>& voxel_m,
                          const double (&c)[D], Vec<D>* J_d_p) {
  int64_t base = 0;
  int64_t stride = 1;
  double t[D];
  int64_t step[D];
  for (int a = 0; a < D; ++a) {
    int64_t i0 = static_cast<int64_t>(c[a]);  // c ≥ 0: truncation is floor
    if (i0 > size[a] - 2) i0 = size[a] - 2;
    t[a] = c[a] - static_cast<double>(i0);
    step[a] = stride;
    base += i0 * stride;
    stride *= size[a];
  }
  double value = 0.0;
  double grad[D] = {};
  for (int corner = 0; corner < (1 << D); ++corner) {
    int64_t l = base;
    double w = 1.0;
    double dw[D];
    for (int a = 0; a < D; ++a) dw[a] = 1.0;
    for (int a = 0; a < D; ++a) {
      const bool hi = (corner >> a) & 1;
      l += hi ? step[a] : 0;
      const double wa = hi ? t[a] : 1.0 - t[a];
      w *= wa;
      if constexpr (kGradient) {
        for (int b = 0; b < D; ++b) dw[b] *= (b == a) ? (hi ? 1.0 : -1.0) : wa;
      }
    }
    const double v = values[l];
    if (!std::isfinite(v)) {  // a cell touching an infinite value (no obstacle) answers it
      if constexpr (kGradient) J_d_p->setZero();
      return v;
    }
    value += w * v;
    if constexpr (kGradient) {
      for (int a = 0; a < D; ++a) grad[a] += dw[a] * v;
    }
  }
  if constexpr (kGradient) {
    for (int a = 0; a < D; ++a) (*J_d_p)[a] = grad[a] / voxel_m[a];
  }
  return value;
}

}  // namespace

template <int D>
GridDistanceField<D>::GridDistanceField(grid::Grid<float, D> sdf_m, Outside outside)
    : sdf_m_(std::move(sdf_m)), outside_(outside) {}

template <int D>
GridDistanceField<D> GridDistanceField<D>::from_occupancy(const grid::OccupancyGrid<D>& occ,
                                                          Outside outside) {
  return GridDistanceField(signed_distance(occ), outside);
}

template <int D>
bool GridDistanceField<D>::in_interpolation_box(const Vec<D>& p_m) const {
  const Vec<D> c = geometry().continuous_index(p_m);
  const Vec<D> hi = (geometry().size - Veci<D>::Ones()).template cast<double>();
  // A tolerance of 1e-9 voxels absorbs rounding of world coordinates at the last centre.
  return (c.array() >= -1e-9).all() && (c.array() <= hi.array() + 1e-9).all();
}

template <int D>
double GridDistanceField<D>::distance(const Vec<D>& p_m, Vec<D>* J_d_p) const {
  const grid::GridGeometry<D>& g = geometry();
  // Fast path: inside the box of voxel centres (no extension), every axis with ≥ 2 voxels. A
  // non-finite p fails the comparisons and takes the checked path below.
  {
    double c[D];
    bool inside = true;
    for (int a = 0; a < D; ++a) {
      c[a] = (p_m[a] - g.origin_m[a]) / g.voxel_size_m[a];  // = continuous_index(p)
      inside &= c[a] >= 0.0 && c[a] <= static_cast<double>(g.size[a] - 1) && g.size[a] >= 2;
    }
    if (inside) {
      return J_d_p
                 ? interpolate_inside<D, true>(sdf_m_.data(), g.size, g.voxel_size_m, c, J_d_p)
                 : interpolate_inside<D, false>(sdf_m_.data(), g.size, g.voxel_size_m, c, nullptr);
    }
  }
  if (!p_m.allFinite()) throw Error("GridDistanceField::distance: query point is not finite");
  const Vec<D> c = g.continuous_index(p_m);
  Vec<D> cc = c;
  bool clamped[D];
  bool outside = false;
  for (int a = 0; a < D; ++a) {
    const double hi = static_cast<double>(g.size[a] - 1);
    cc[a] = std::clamp(c[a], 0.0, hi);
    clamped[a] = cc[a] != c[a];
    outside |= clamped[a];
  }
  double d = interpolate_grid(sdf_m_, cc, J_d_p);
  if (!std::isfinite(d)) {
    if (J_d_p) J_d_p->setZero();
    return d;
  }
  if (!outside) return d;
  // Extension beyond the box of voxel centres: fall off (kRepel) or grow (kFree) with the
  // distance past the boundary.
  const Vec<D> q_m = g.origin_m + cc.cwiseProduct(g.voxel_size_m);
  const Vec<D> delta = p_m - q_m;
  const double beyond = delta.norm();
  const double sign = outside_ == Outside::kFree ? 1.0 : -1.0;
  d += sign * beyond;
  if (J_d_p) {
    for (int a = 0; a < D; ++a) {
      if (clamped[a]) (*J_d_p)[a] = 0.0;
    }
    if (beyond > 0.0) *J_d_p += sign * delta / beyond;
  }
  return d;
}

template class GridDistanceField<2>;
template class GridDistanceField<3>;
template double interpolate_grid(const grid::Grid<float, 2>&, const Vec2&, Vec2*);
template double interpolate_grid(const grid::Grid<float, 3>&, const Vec3&, Vec3*);

}  // namespace rhap::distance
