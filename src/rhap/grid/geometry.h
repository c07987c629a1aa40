#pragma once
// Geometry of a dense D-dimensional voxel grid. Voxel i (an integer index per axis) has its centre
// at origin_m + i ⊙ voxel_size_m, so the continuous index of a point p is (p − origin_m) ⊘ voxel.
// The grid covers the box [origin − voxel/2, origin + (size − 1/2)·voxel]. Linear order: axis 0
// (x) fastest, so a 3-D grid is a C-order array of shape (nz, ny, nx).
#include <cmath>
#include <string>

#include "rhap/core/types.h"

namespace rhap::grid {

template <int D>
struct GridGeometry {
  Veci<D> size = Veci<D>::Zero();             // voxels per axis, each >= 1
  Vec<D> origin_m = Vec<D>::Zero();           // world position of the centre of voxel 0
  Vec<D> voxel_size_m = Vec<D>::Constant(1);  // voxel edge per axis, finite and > 0

  // Builds and validates (throws rhap::Error naming `where` on bad sizes or voxel sizes).
  static GridGeometry make(const Veci<D>& size, const Vec<D>& origin_m, const Vec<D>& voxel_size_m,
                           const std::string& where = "grid geometry");
  // Same with one isotropic voxel size.
  static GridGeometry make(const Veci<D>& size, const Vec<D>& origin_m, double voxel_size_m,
                           const std::string& where = "grid geometry");
  // Throws rhap::Error if any size < 1, the voxel count overflows 64 bits, or any voxel size is
  // non-finite or <= 0.
  void validate(const std::string& where) const;

  int64_t count() const { return size.prod(); }
  int64_t stride(int axis) const {
    int64_t s = 1;
    for (int a = 0; a < axis; ++a) s *= size[a];
    return s;
  }
  int64_t linear(const Veci<D>& idx) const {
    int64_t l = 0;
    for (int a = D - 1; a >= 0; --a) l = l * size[a] + idx[a];
    return l;
  }
  Veci<D> unravel(int64_t l) const {
    Veci<D> idx;
    for (int a = 0; a < D; ++a) {
      idx[a] = l % size[a];
      l /= size[a];
    }
    return idx;
  }
  bool contains_index(const Veci<D>& idx) const {
    return (idx.array() >= 0).all() && (idx.array() < size.array()).all();
  }
  Vec<D> centre_m(const Veci<D>& idx) const {
    return origin_m + idx.template cast<double>().cwiseProduct(voxel_size_m);
  }
  Vec<D> continuous_index(const Vec<D>& p_m) const {
    return (p_m - origin_m).cwiseQuotient(voxel_size_m);
  }
  // Index of the voxel whose cell contains p (round to nearest centre); may be outside the grid.
  Veci<D> index_of(const Vec<D>& p_m) const {
    Veci<D> idx;
    const Vec<D> c = continuous_index(p_m);
    for (int a = 0; a < D; ++a) idx[a] = static_cast<int64_t>(std::floor(c[a] + 0.5));
    return idx;
  }
  Vec<D> min_corner_m() const { return origin_m - 0.5 * voxel_size_m; }
  Vec<D> max_corner_m() const {
    return origin_m +
           (size.template cast<double>() - Vec<D>::Constant(0.5)).cwiseProduct(voxel_size_m);
  }
  // Centre of the first and last voxel: the box inside which interpolation needs no extrapolation.
  Vec<D> first_centre_m() const { return origin_m; }
  Vec<D> last_centre_m() const { return centre_m(size - Veci<D>::Ones()); }
  // p inside the covered box (voxel cells, half-open on the upper side).
  bool contains(const Vec<D>& p_m) const { return contains_index(index_of(p_m)); }

  bool operator==(const GridGeometry& o) const {
    return size == o.size && origin_m == o.origin_m && voxel_size_m == o.voxel_size_m;
  }
};

using GridGeometry2 = GridGeometry<2>;
using GridGeometry3 = GridGeometry<3>;

// "64x64x32 voxels of 0.05 m at (x, y, z)" for messages.
template <int D>
std::string describe(const GridGeometry<D>& g);

}  // namespace rhap::grid
