#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher 2012, separable lower envelope of
// parabolas). d²(x) = min over target voxels y of Σ_a (w_a·(x_a − y_a))², with w_a the voxel size
// on axis a, computed one axis at a time: f_a(q) = min_p (w_a²(q − p)² + f_{a−1}(p)).
// Parallel over independent lines with OpenMP; the result does not depend on the thread count.
#include "rhap/grid/grid.h"

namespace rhap::distance {

// Which voxels distances are measured to.
enum class EdtTarget {
  kOccupied,  // distance to the nearest occupied voxel (0 on occupied voxels)
  kFree,      // distance to the nearest free voxel (0 on free voxels)
};

// Squared distance in m² from every voxel centre to the nearest target voxel centre; +inf when
// there is no target voxel. With unit voxels the values are exact integers (up to 2^24).
// `out` is resized to the input geometry when it differs (so it can be reused across calls).
template <int D>
void squared_edt(const grid::OccupancyGrid<D>& occupancy, EdtTarget target,
                 grid::Grid<float, D>* out);

template <int D>
grid::Grid<float, D> squared_edt(const grid::OccupancyGrid<D>& occupancy,
                                 EdtTarget target = EdtTarget::kOccupied);

// Signed distance in metres between voxel centres, as GPMP2 and GPU-Voxels define it:
// sdf = √d²_to_occupied − √d²_to_free, so it is > 0 in free space (distance to the nearest
// occupied centre) and < 0 inside obstacles (minus the distance to the nearest free centre).
// +inf everywhere when nothing is occupied, −inf everywhere when everything is.
template <int D>
void signed_distance(const grid::OccupancyGrid<D>& occupancy, grid::Grid<float, D>* out);

template <int D>
grid::Grid<float, D> signed_distance(const grid::OccupancyGrid<D>& occupancy);

}  // namespace rhap::distance
