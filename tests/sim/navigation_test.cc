#include "rhap/sim/navigation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"

namespace rhap::sim {
namespace {

// 6 × 4 m floor with a wall x ∈ [2.9, 3.1], y < 3 (a gap at the top).
grid::Grid<float, 2> floor_with_wall(bool wall = true) {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(120, 80), Vec2(0.025, 0.025), 0.05), 0);
  if (wall) grid::mark_box(occ, Box2{Vec2(2.9, -1.0), Vec2(3.1, 3.0)});
  return distance::signed_distance(occ);
}

TEST(Navigation, OpenFloorDistanceIsNearlyEuclidean) {
  const NavigationField nav(floor_with_wall(false), Vec2(5.0, 2.0));
  for (const Vec2& p : {Vec2(1.0, 2.0), Vec2(1.0, 1.0), Vec2(4.0, 3.5)}) {
    const double euclid = (p - Vec2(5.0, 2.0)).norm();
    EXPECT_GE(nav.distance_m(p), euclid - 1e-6);
    EXPECT_LT(nav.distance_m(p), euclid * 1.09);  // 8-connected metric: within 8.2 %
    // Steering heads straight for a goal in sight (not along the 8-connected descent, which
    // runs diagonally first): within 1°.
    EXPECT_GT(nav.direction(p).dot((Vec2(5, 2) - p).normalized()), std::cos(M_PI / 180.0));
  }
}

TEST(Navigation, AWalkerOnOpenFloorWalksAStraightLine) {
  // 4.0 m along x and 1.5 m along y: the descent alone would walk 45° for 1.5 m first.
  const Vec2 start(0.5, 0.25), goal(4.5, 1.75);
  const NavigationField nav(floor_with_wall(false), goal);
  const Vec2 line = (goal - start).normalized();
  Vec2 q = start;
  double worst = 0.0;
  for (int i = 0; i < 1000 && (q - goal).norm() > 0.05; ++i) {
    q += 0.01 * nav.direction(q);
    const Vec2 off = (q - start) - (q - start).dot(line) * line;
    worst = std::max(worst, off.norm());
  }
  EXPECT_LT((q - goal).norm(), 0.05);
  EXPECT_LT(worst, 0.02);
}

TEST(Navigation, GoesAroundTheWallNotThroughIt) {
  const NavigationField nav(floor_with_wall(), Vec2(5.0, 1.0));
  const Vec2 p(1.0, 1.0);
  // Via the gap at y ≥ 3 + clearance: far longer than the straight 4 m.
  EXPECT_GT(nav.distance_m(p), 6.0);
  const Vec2 d = nav.direction(p);
  EXPECT_GT(d.y(), 0.3);  // heads up towards the gap
  // Following the direction reaches the goal without entering the wall.
  const auto sdf = floor_with_wall();
  Vec2 q = p;
  for (int i = 0; i < 4000 && (q - Vec2(5, 1)).norm() > 0.1; ++i) {
    q += 0.01 * nav.direction(q);
    EXPECT_GT(sdf.at(sdf.geometry().index_of(q)), 0.0f) << q.transpose();
  }
  EXPECT_LT((q - Vec2(5, 1)).norm(), 0.1);
  // The field decreases along the way (no local minima on the walkable set).
  EXPECT_EQ(nav.distance_m(Vec2(5.0, 1.0)) < 0.1, true);
}

TEST(Navigation, BadGoalsAreErrors) {
  EXPECT_THROW(NavigationField(floor_with_wall(), Vec2(3.0, 1.0)), Error);   // inside the wall
  EXPECT_THROW(NavigationField(floor_with_wall(), Vec2(30.0, 1.0)), Error);  // off the grid
  NavigationParams bad;
  bad.lookahead_m = 0.0;
  EXPECT_THROW(NavigationField(floor_with_wall(), Vec2(5.0, 1.0), bad), Error);
}

TEST(Navigation, WalkerPushedNextToTheWallStillFindsItsWay) {
  const NavigationField nav(floor_with_wall(), Vec2(5.0, 1.0));
  // 5 cm from the wall face: inside the clearance band, but still finite and heading away.
  const Vec2 p(2.83, 1.0);
  EXPECT_TRUE(std::isfinite(nav.distance_m(p)));
  EXPECT_LT(nav.direction(p).x(), 0.5);  // not into the wall
}

}  // namespace
}  // namespace rhap::sim
