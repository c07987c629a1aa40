#pragma once
// Seeded benchmark and test scenes: random occupancy at a given fraction, and a room (walls,
// floor-standing boxes and a table) like the paper's real-robot map. Shared by bench/, the tests
// and `rhap bench distance`, so every comparison runs on identical inputs.
#include <cstdint>
#include <string>

#include "rhap/grid/grid.h"

namespace rhap::bench {

// Each voxel occupied independently with probability `fraction`.
template <int D>
grid::OccupancyGrid<D> random_scene(const Veci<D>& size, double fraction, uint64_t seed,
                                    double voxel_size_m = 0.05);

// A walled room with seeded boxes: 0.1 m walls on the border, `boxes` boxes of 0.3–1.0 m standing
// on the floor (up to 1.2 m tall in 3-D). The first voxel centre is at −size/2·voxel (map centred).
template <int D>
grid::OccupancyGrid<D> room_scene(const Veci<D>& size, uint64_t seed, int boxes = 12,
                                  double voxel_size_m = 0.05);

// "random5", "random20" or "room" by name (throws rhap::Error for others).
template <int D>
grid::OccupancyGrid<D> named_scene(const std::string& name, const Veci<D>& size, uint64_t seed);

}  // namespace rhap::bench
