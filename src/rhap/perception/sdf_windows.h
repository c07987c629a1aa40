#pragma once
// The exact truncated signed distance field of an occupancy grid and its windowed update (what
// StaticMap's incremental fields run on):
//   sdf(x) = clamp(s·(√d²_occ(x) − √d²_free(x)), −d_max, d_max), d² in voxels², s the voxel size.
// With R = ⌈d_max/s⌉ a value can change only within R voxels of a voxel that changed state, and
// its nearest opposite-state voxel then lies within 2R: the exact EDT of a change box grown by 2R,
// written back on the box grown by R, equals the full recompute there. Changes are boxed per tile
// (tiles coarsened until there are at most 48 boxes), boxes merged while one window costs no more
// than two, and the whole grid is recomputed when the windows would cover more than
// full_fraction of it. The EDT runs in voxel units (exact integers) and is scaled afterwards, so
// windowed and full results are bit-identical.
#include <cstdint>
#include <vector>

#include "rhap/grid/grid.h"

namespace rhap::perception {

// Truncated signed distance of an occupancy grid with cubic (2-D: square) voxels, computed as
// StaticMap does. The full-recompute reference for the incremental fields. Throws rhap::Error on
// non-cubic voxels or truncation_m <= 0 (NaN).
template <int D>
grid::Grid<float, D> truncated_signed_distance(const grid::OccupancyGrid<D>& occupancy,
                                               double truncation_m);

// The same into *sdf (same geometry as occ; allocated when empty), reusing per-thread scratch.
template <int D>
void recompute_truncated_sdf(const grid::OccupancyGrid<D>& occ, double truncation_m,
                             grid::Grid<float, D>* sdf);

struct SdfWindowStats {
  bool full = false;  // recomputed everywhere (the windows would have cost more)
  int64_t windows = 0, window_voxels = 0, written = 0;
};

// Brings *sdf up to date with occ after the voxels at the linear indices `changed` changed state.
template <int D>
SdfWindowStats update_truncated_sdf(const grid::OccupancyGrid<D>& occ,
                                    const std::vector<int64_t>& changed, double truncation_m,
                                    int tile_voxels, double full_fraction,
                                    grid::Grid<float, D>* sdf);

}  // namespace rhap::perception
