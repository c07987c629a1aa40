#include "scenes.h"

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/grid/occupancy.h"

namespace rhap::bench {

namespace {
template <int D>
grid::GridGeometry<D> centred_geometry(const Veci<D>& size, double voxel_size_m) {
  const Vec<D> origin = -0.5 * size.template cast<double>() * voxel_size_m;
  return grid::GridGeometry<D>::make(size, origin, voxel_size_m, "benchmark scene");
}
}  // namespace

template <int D>
grid::OccupancyGrid<D> random_scene(const Veci<D>& size, double fraction, uint64_t seed,
                                    double voxel_size_m) {
  grid::OccupancyGrid<D> occ(centred_geometry<D>(size, voxel_size_m), 0);
  Rng rng(seed);
  for (int64_t i = 0; i < occ.count(); ++i) occ[i] = rng.uniform() < fraction ? 1 : 0;
  return occ;
}

template <int D>
grid::OccupancyGrid<D> room_scene(const Veci<D>& size, uint64_t seed, int boxes,
                                  double voxel_size_m) {
  const grid::GridGeometry<D> g = centred_geometry<D>(size, voxel_size_m);
  grid::OccupancyGrid<D> occ(g, 0);
  const Vec<D> lo = g.min_corner_m(), hi = g.max_corner_m();
  const double wall = 0.1;
  for (int a = 0; a < std::min(D, 2); ++a) {  // walls along x and y, full height
    AxisBox<D> w{lo, hi};
    w.max_m[a] = lo[a] + wall;
    grid::mark_box(occ, w);
    w = AxisBox<D>{lo, hi};
    w.min_m[a] = hi[a] - wall;
    grid::mark_box(occ, w);
  }
  for (int a = 0; a < std::min(D, 2); ++a) {
    check(hi[a] - lo[a] > 2.0 * (wall + 1.0), "room_scene",
          "the room needs more than 2.2 m along x and y");
  }
  Rng rng(seed);
  for (int b = 0; b < boxes; ++b) {
    AxisBox<D> box;
    for (int a = 0; a < std::min(D, 2); ++a) {
      const double side = rng.uniform(0.3, 1.0);
      const double c = rng.uniform(lo[a] + wall + side, hi[a] - wall - side);
      box.min_m[a] = c - 0.5 * side;
      box.max_m[a] = c + 0.5 * side;
    }
    if constexpr (D == 3) {
      box.min_m[2] = lo[2];
      box.max_m[2] = std::min(hi[2], lo[2] + rng.uniform(0.4, 1.2));
    }
    grid::mark_box(occ, box);
  }
  return occ;
}

template <int D>
grid::OccupancyGrid<D> named_scene(const std::string& name, const Veci<D>& size, uint64_t seed) {
  if (name == "random5") return random_scene<D>(size, 0.05, seed);
  if (name == "random20") return random_scene<D>(size, 0.20, seed);
  if (name == "room") return room_scene<D>(size, seed);
  throw Error("benchmark scene '" + name + "' is unknown; use random5, random20 or room");
}

template grid::OccupancyGrid<2> random_scene(const Vec2i&, double, uint64_t, double);
template grid::OccupancyGrid<3> random_scene(const Vec3i&, double, uint64_t, double);
template grid::OccupancyGrid<2> room_scene(const Vec2i&, uint64_t, int, double);
template grid::OccupancyGrid<3> room_scene(const Vec3i&, uint64_t, int, double);
template grid::OccupancyGrid<2> named_scene(const std::string&, const Vec2i&, uint64_t);
template grid::OccupancyGrid<3> named_scene(const std::string&, const Vec3i&, uint64_t);

}  // namespace rhap::bench
