// Builds against the installed rhap and computes one signed distance field.
#include <cstdio>

#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"

int main() {
  using namespace rhap;
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(8, 8), Vec2::Zero(), 0.1));
  occ.at(Vec2i(4, 4)) = 1;
  const auto sdf = distance::signed_distance(occ);
  const float d = sdf.at(Vec2i(4, 7));
  std::printf("rhap consumer: sdf at 3 voxels from the obstacle = %.3f m\n", d);
  return (d > 0.299f && d < 0.301f) ? 0 : 1;
}
