#include "rhap/grid/collapse.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::grid {

GridGeometry2 floor_geometry(const GridGeometry3& g) {
  return GridGeometry2::make(g.size.head<2>(), g.origin_m.head<2>(), g.voxel_size_m.head<2>(),
                             "floor geometry");
}

OccupancyGrid2 collapse_height_band(const OccupancyGrid3& grid, const HeightBand& band) {
  check(std::isfinite(band.z_min_m) && std::isfinite(band.z_max_m) && band.z_min_m <= band.z_max_m,
        "collapse_height_band", "the band needs finite z_min_m <= z_max_m");
  const GridGeometry3& g = grid.geometry();
  const int64_t z0 = std::max<int64_t>(
      0,
      static_cast<int64_t>(std::ceil((band.z_min_m - g.origin_m.z()) / g.voxel_size_m.z() - 1e-9)));
  const int64_t z1 = std::min<int64_t>(
      g.size.z() - 1, static_cast<int64_t>(
                          std::floor((band.z_max_m - g.origin_m.z()) / g.voxel_size_m.z() + 1e-9)));
  if (z0 > z1) {
    std::ostringstream os;
    os << "collapse_height_band: band [" << band.z_min_m << ", " << band.z_max_m
       << "] m contains no voxel centre of the grid (z centres from " << g.origin_m.z() << " to "
       << g.last_centre_m().z() << " m)";
    throw Error(os.str());
  }
  OccupancyGrid2 out(floor_geometry(g), 0);
  const int64_t plane = g.size.x() * g.size.y();
  for (int64_t z = z0; z <= z1; ++z) {
    const uint8_t* slice = grid.data() + z * plane;
    uint8_t* dst = out.data();
    for (int64_t i = 0; i < plane; ++i) dst[i] |= static_cast<uint8_t>(slice[i] != 0);
  }
  return out;
}

}  // namespace rhap::grid
