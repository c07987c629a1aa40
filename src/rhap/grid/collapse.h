#pragma once
// Collapse of a 3-D occupancy grid over a height band to a 2-D floor grid (the predictor's map):
// cell (x, y) is occupied iff some voxel (x, y, z) with centre z in [z_min_m, z_max_m] is.
#include "rhap/grid/grid.h"

namespace rhap::grid {

struct HeightBand {
  double z_min_m = 0.1;  // lowest voxel-centre height that counts (above the floor)
  double z_max_m = 2.0;  // highest voxel-centre height that counts (a person's height)
  template <class V>
  void visit(V& v) {
    v.field("z_min_m", z_min_m, "lowest voxel-centre height that counts");
    v.field("z_max_m", z_max_m, "highest voxel-centre height that counts");
  }
};

// Throws rhap::Error when the band is inverted, non-finite or contains no voxel centre.
OccupancyGrid2 collapse_height_band(const OccupancyGrid3& grid, const HeightBand& band = {});

// The x-y part of a 3-D geometry.
GridGeometry2 floor_geometry(const GridGeometry3& g);

}  // namespace rhap::grid
