#pragma once
// Straightforward exact EDT the benchmarks compare rhap::distance against: one textbook
// Felzenszwalb–Huttenlocher lower-envelope pass per axis (axis 0 included, starting from f = 0 on
// target voxels and +inf elsewhere), f_a(q) = min_p (w_a²(q − p)² + f_{a−1}(p)), each line gathered
// with its stride into a buffer and scattered back; no tiling, no threads.
#include "rhap/distance/edt.h"
#include "rhap/grid/grid.h"

namespace rhap::bench {

// Squared distance in m² to the nearest target voxel centre (+inf when there is none); `out` is
// re-created with the input geometry when it differs.
template <int D>
void baseline_squared_edt(const grid::OccupancyGrid<D>& occupancy, distance::EdtTarget target,
                          grid::Grid<float, D>* out);

// sdf = √d²_to_occupied − √d²_to_free from two baseline EDTs (same convention as
// rhap::distance::signed_distance).
template <int D>
void baseline_signed_distance(const grid::OccupancyGrid<D>& occupancy, grid::Grid<float, D>* out);

}  // namespace rhap::bench
