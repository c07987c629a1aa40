#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"
#include "rhap/core/rng.h"
#include "rhap/grid/collapse.h"
#include "rhap/grid/connectivity.h"
#include "rhap/grid/occupancy.h"

namespace rhap::grid {
namespace {

GridGeometry3 geom3(int64_t nx, int64_t ny, int64_t nz, double v = 0.1) {
  return GridGeometry3::make(Vec3i(nx, ny, nz), Vec3(-1.0, 2.0, 0.0), v);
}

TEST(GridGeometry, WorldIndexRoundTrip) {
  const GridGeometry3 g =
      GridGeometry3::make(Vec3i(10, 20, 5), Vec3(-1, 2, 0.5), Vec3(0.1, 0.05, 0.2));
  const Vec3i idx(3, 7, 4);
  EXPECT_EQ(g.index_of(g.centre_m(idx)), idx);
  EXPECT_TRUE(g.centre_m(idx).isApprox(Vec3(-0.7, 2.35, 1.3)));
  EXPECT_EQ(g.unravel(g.linear(idx)), idx);
  EXPECT_EQ(g.linear(Vec3i(1, 0, 0)), 1);
  EXPECT_EQ(g.linear(Vec3i(0, 1, 0)), 10);
  EXPECT_EQ(g.linear(Vec3i(0, 0, 1)), 200);
  EXPECT_TRUE(g.min_corner_m().isApprox(Vec3(-1.05, 1.975, 0.4)));
  EXPECT_TRUE(g.max_corner_m().isApprox(Vec3(-0.05, 2.975, 1.4)));
  EXPECT_TRUE(g.contains(Vec3(-1.04, 1.98, 0.41)));
  EXPECT_FALSE(g.contains(Vec3(-1.06, 2.0, 0.5)));
  // A point just below a cell's upper face belongs to it; on the face it belongs to the next.
  EXPECT_EQ(g.index_of(Vec3(-0.951, 2.0, 0.5)).x(), 0);
  EXPECT_EQ(g.index_of(Vec3(-0.949, 2.0, 0.5)).x(), 1);
}

TEST(GridGeometry, RejectsBadSizes) {
  EXPECT_THROW(GridGeometry3::make(Vec3i(0, 1, 1), Vec3::Zero(), 0.1), Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(1, 1, 1), Vec3::Zero(), 0.0), Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(1, 1, 1), Vec3::Zero(), -0.1), Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(1, 1, 1), Vec3::Zero(), std::nan("")), Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(1, 1, 1), Vec3::Zero(), INFINITY), Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(1, 1, 1), Vec3(NAN, 0, 0), 0.1), Error);
  // Voxel counts that wrap to 0 or below in 64 bits (2^32 · 2^32, 2^21 · 2^21 · 2^22).
  EXPECT_THROW(GridGeometry2::make(Vec2i(int64_t{1} << 32, int64_t{1} << 32), Vec2::Zero(), 0.1),
               Error);
  EXPECT_THROW(GridGeometry3::make(Vec3i(int64_t{1} << 21, int64_t{1} << 21, int64_t{1} << 22),
                                   Vec3::Zero(), 0.1),
               Error);
  try {
    GridGeometry2::make(Vec2i(4, -2), Vec2::Zero(), 0.1, "map.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("map.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("axis 1"), std::string::npos);
  }
}

TEST(Grid, RefusesAllocationsOverTheLimit) {
  const uint64_t old = memory_limit_bytes();
  set_memory_limit_bytes(1 << 20);
  EXPECT_THROW(Grid3<float>(geom3(128, 128, 128)), Error);
  EXPECT_NO_THROW(Grid3<float>(geom3(64, 64, 64)));
  set_memory_limit_bytes(old);
  // The default limit (8 GiB) refuses a 4096^3 float grid (256 GiB) before allocating.
  EXPECT_THROW(Grid3<float>(geom3(4096, 4096, 4096)), Error);
}

TEST(Occupancy, BoxMarksCentresInside) {
  OccupancyGrid3 occ(geom3(20, 20, 10), 0);
  // Box covering x in [-0.8, -0.6] (centres -0.8, -0.7, -0.6), y in [2.0, 2.1], z in [0, 0.05].
  const int64_t n = mark_box(occ, Box3{Vec3(-0.8, 2.0, 0.0), Vec3(-0.6, 2.1, 0.05)});
  EXPECT_EQ(n, 3 * 2 * 1);
  EXPECT_EQ(count_occupied(occ), 6);
  EXPECT_EQ(occ.at(Vec3i(2, 0, 0)), 1);
  EXPECT_EQ(occ.at(Vec3i(4, 1, 0)), 1);
  EXPECT_EQ(mark_box(occ, Box3{Vec3(-0.8, 2.0, 0.0), Vec3(-0.6, 2.1, 0.05)}), 0);
  EXPECT_THROW(mark_box(occ, Box3{Vec3(0, 0, 0), Vec3(-1, 0, 0)}), Error);
  // A box entirely outside marks nothing.
  EXPECT_EQ(mark_box(occ, Box3{Vec3(50, 50, 50), Vec3(51, 51, 51)}), 0);
}

TEST(Occupancy, CylinderMatchesPointTest) {
  OccupancyGrid3 occ(geom3(30, 30, 30), 0);
  VerticalCylinder c;
  c.centre_xy_m = Vec2(0.4, 3.5);
  c.radius_m = 0.55;
  c.height_m = 1.2;
  c.base_z_m = 0.3;
  mark_cylinder(occ, c);
  const GridGeometry3& g = occ.geometry();
  for (int64_t l = 0; l < occ.count(); ++l) {
    const Vec3 p = g.centre_m(g.unravel(l));
    const bool inside = (p.head<2>() - c.centre_xy_m).norm() <= c.radius_m && p.z() >= 0.3 - 1e-9 &&
                        p.z() <= 1.5 + 1e-9;
    ASSERT_EQ(occ[l] != 0, inside) << l;
  }
}

TEST(Occupancy, PointsAreAllAccountedFor) {
  OccupancyGrid2 occ(GridGeometry2::make(Vec2i(10, 10), Vec2::Zero(), 0.1), 0);
  const std::vector<Vec2> pts = {Vec2(0.0, 0.0), Vec2(0.44, 0.51), Vec2(5, 5), Vec2(NAN, 0),
                                 Vec2(-0.051, 0)};
  const PointInsertReport r = mark_points(occ, pts);
  EXPECT_EQ(r.inserted, 2);
  EXPECT_EQ(r.outside, 2);
  EXPECT_EQ(r.non_finite, 1);
  EXPECT_EQ(occ.at(Vec2i(0, 0)), 1);
  EXPECT_EQ(occ.at(Vec2i(4, 5)), 1);
}

// Brute-force oracle for the component filter: flood fill by repeated relaxation of labels.
TEST(Connectivity, RemovesComponentsSmallerThanFiveWith26Neighbours) {
  OccupancyGrid3 occ(geom3(8, 8, 8), 0);
  // A diagonal chain of 5 voxels (26-connected only): kept.
  for (int i = 0; i < 5; ++i) occ.at(Vec3i(i, i, i)) = 1;
  // A 4-voxel line: removed.
  for (int i = 0; i < 4; ++i) occ.at(Vec3i(i, 7, 0)) = 1;
  // Two isolated voxels: removed.
  occ.at(Vec3i(7, 0, 7)) = 1;
  occ.at(Vec3i(7, 0, 5)) = 1;
  const ComponentFilterReport r = remove_small_components(occ);
  EXPECT_EQ(r.components, 4);
  EXPECT_EQ(r.removed_components, 3);
  EXPECT_EQ(r.removed_voxels, 6);
  EXPECT_EQ(count_occupied(occ), 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(occ.at(Vec3i(i, i, i)), 1);
}

TEST(Connectivity, MatchesLabelPropagationOracle) {
  Rng rng(7);
  OccupancyGrid3 occ(geom3(12, 11, 9), 0);
  for (int64_t i = 0; i < occ.count(); ++i) occ[i] = rng.uniform() < 0.12;
  // Oracle: label = min linear index over the component, by relaxation to a fixed point.
  const GridGeometry3& g = occ.geometry();
  std::vector<int64_t> label(occ.count(), -1);
  for (int64_t i = 0; i < occ.count(); ++i)
    if (occ[i]) label[i] = i;
  for (bool changed = true; changed;) {
    changed = false;
    for (int64_t i = 0; i < occ.count(); ++i) {
      if (!occ[i]) continue;
      const Vec3i p = g.unravel(i);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Vec3i q = p + Vec3i(dx, dy, dz);
            if (!g.contains_index(q) || !occ[g.linear(q)]) continue;
            if (label[g.linear(q)] < label[i]) {
              label[i] = label[g.linear(q)];
              changed = true;
            }
          }
    }
  }
  std::map<int64_t, int64_t> sizes;
  for (int64_t i = 0; i < occ.count(); ++i)
    if (occ[i]) ++sizes[label[i]];
  OccupancyGrid3 filtered = occ;
  const ComponentFilterReport r = remove_small_components(filtered);
  EXPECT_EQ(r.components, static_cast<int64_t>(sizes.size()));
  for (int64_t i = 0; i < occ.count(); ++i) {
    const bool keep = occ[i] && sizes[label[i]] >= 5;
    ASSERT_EQ(filtered[i] != 0, keep) << i;
  }
}

TEST(Collapse, BandSelectsVoxelCentres) {
  OccupancyGrid3 occ(geom3(4, 3, 10), 0);  // z centres 0.0 … 0.9
  occ.at(Vec3i(0, 0, 0)) = 1;              // the floor (z = 0): outside the band
  occ.at(Vec3i(1, 0, 3)) = 1;              // z = 0.3: inside
  occ.at(Vec3i(2, 2, 9)) = 1;              // z = 0.9: outside
  const OccupancyGrid2 floor = collapse_height_band(occ, HeightBand{0.1, 0.8});
  EXPECT_EQ(floor.size(), Vec2i(4, 3));
  EXPECT_TRUE(floor.geometry().origin_m.isApprox(Vec2(-1.0, 2.0)));
  EXPECT_EQ(count_occupied(floor), 1);
  EXPECT_EQ(floor.at(Vec2i(1, 0)), 1);
  EXPECT_THROW(collapse_height_band(occ, HeightBand{0.31, 0.39}), Error);
  EXPECT_THROW(collapse_height_band(occ, HeightBand{0.5, 0.1}), Error);
}

}  // namespace
}  // namespace rhap::grid
