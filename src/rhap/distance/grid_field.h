#pragma once
// A signed distance field stored on a voxel grid, queried by multilinear interpolation between
// voxel centres (bilinear in 2-D, trilinear in 3-D) with the analytic gradient of that
// interpolant in metres per metre (corner differences divided by the voxel size).
//
// Outside the box spanned by the first and last voxel centres the field is extended as
//   d(p) = d(c) − ‖p − c‖,  c = clamp(p) (the nearest point of that box),
//   ∇d(p) = ∇d(c) with the clamped axes zeroed − (p − c)/‖p − c‖,
// so it keeps falling, and its gradient points back inside, the further a query leaves the map:
// the unknown world beyond the map repels instead of being free (never 0 cost with 0 gradient).
// With Outside::kFree (for predicting people, who walk beyond a map's edge) the extension is
//   d(p) = d(c) + ‖p − c‖,  ∇d(p) = ∇d(c) with the clamped axes zeroed + (p − c)/‖p − c‖:
// nothing lies beyond the map, and the field stays continuous at its edge.
// A field without obstacles holds +inf and answers +inf with a zero gradient everywhere; more
// generally a query whose interpolation cell touches an infinite value answers that value.
// A non-finite query point throws rhap::Error.
#include <memory>

#include "rhap/distance/field.h"
#include "rhap/grid/grid.h"

namespace rhap::distance {

// What lies beyond the box of voxel centres (see the file comment).
enum class Outside {
  kRepel,  // d falls with the distance past the edge (planning: unknown space is not free)
  kFree,   // d grows with the distance past the edge (prediction: no obstacles beyond the map)
};

template <int D>
class GridDistanceField final : public DistanceField<D> {
 public:
  // sdf_m: signed distance in metres at every voxel centre (e.g. from signed_distance()).
  explicit GridDistanceField(grid::Grid<float, D> sdf_m, Outside outside = Outside::kRepel);
  // Signed distance field of an occupancy grid (0 free, non-zero occupied).
  static GridDistanceField from_occupancy(const grid::OccupancyGrid<D>& occupancy,
                                          Outside outside = Outside::kRepel);

  double distance(const Vec<D>& p_m, Vec<D>* J_d_p = nullptr) const override;

  // True when p lies in the box between the first and last voxel centres (no extrapolation).
  bool in_interpolation_box(const Vec<D>& p_m) const;
  const grid::Grid<float, D>& values() const { return sdf_m_; }
  // Writable values, for producers that rewrite the field in place (composites).
  grid::Grid<float, D>& mutable_values() { return sdf_m_; }
  const grid::GridGeometry<D>& geometry() const { return sdf_m_.geometry(); }
  Outside outside() const { return outside_; }

 private:
  // Interpolated value and gradient at a continuous index inside [0, size − 1].
  double interpolate(const Vec<D>& c, Vec<D>* J_d_p) const;

  grid::Grid<float, D> sdf_m_;
  Outside outside_ = Outside::kRepel;
};

// Multilinear interpolation of any float grid at a continuous index c inside [0, size − 1] (per
// axis), with the gradient with respect to world position when J_d_p is given.
template <int D>
double interpolate_grid(const grid::Grid<float, D>& values, const Vec<D>& c, Vec<D>* J_d_p);

using GridDistanceField2 = GridDistanceField<2>;
using GridDistanceField3 = GridDistanceField<3>;

}  // namespace rhap::distance
