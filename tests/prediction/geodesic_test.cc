#include "rhap/prediction/geodesic.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"

namespace rhap::prediction {
namespace {

// A wall across x ∈ [1.9, 2.1] from y = −2 up to y = 1 in a 6 × 6 m room (open above the wall).
std::shared_ptr<const distance::DistanceField2> wall_room() {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(120, 120), Vec2(-1.0, -3.0), 0.05), 0);
  grid::mark_box(occ, Box2{Vec2(1.9, -3.0), Vec2(2.1, 1.0)});
  return std::make_shared<distance::GridDistanceField2>(
      distance::GridDistanceField2::from_occupancy(occ, distance::Outside::kFree));
}

TEST(Geodesic, WalksAroundTheWallAndIsTaut) {
  const auto field = wall_room();
  const GoalGeodesics g(field, Vec2(-1.0, -3.0), Vec2(5.0, 3.0));
  const std::vector<Vec2> p = g.path(Vec2(0.0, -1.0), Vec2(4.0, -1.0));
  ASSERT_GE(p.size(), 3u);
  EXPECT_EQ(p.front(), Vec2(0.0, -1.0));
  EXPECT_EQ(p.back(), Vec2(4.0, -1.0));
  // Over the wall's top end (y = 1) with its clearance, and never through the wall.
  double top = -INFINITY;
  for (const Vec2& q : p) top = std::max(top, q.y());
  EXPECT_GT(top, 1.0);
  EXPECT_LT(top, 1.5);
  for (size_t k = 1; k < p.size(); ++k)
    for (double u = 0.0; u <= 1.0; u += 0.01)
      EXPECT_GE(field->distance(p[k - 1] + u * (p[k] - p[k - 1]), nullptr), 0.0);
  // Taut: close to the shortest way round, two straight legs via the corner (2, 1.15).
  const double best =
      (Vec2(2.0, 1.15) - Vec2(0, -1)).norm() + (Vec2(4, -1) - Vec2(2.0, 1.15)).norm();
  EXPECT_LT(GoalGeodesics::length(p), best + 0.3);
}

TEST(Geodesic, InSightOrUnreachableGoalsGetTheStraightSegment) {
  const auto field = wall_room();
  const GoalGeodesics g(field, Vec2(-1.0, -3.0), Vec2(5.0, 3.0));
  EXPECT_EQ(g.path(Vec2(0, 0), Vec2(1, 2)).size(), 2u);
  EXPECT_EQ(g.path(Vec2(0, 0), Vec2(40, 0)).size(), 2u);  // off the grid
  EXPECT_THROW(GoalGeodesics(nullptr, Vec2(0, 0), Vec2(1, 1)), Error);
  EXPECT_THROW(GoalGeodesics(field, Vec2(0, 0), Vec2(0, 1)), Error);
  EXPECT_THROW(g.path(Vec2(NAN, 0), Vec2(1, 1)), Error);
}

}  // namespace
}  // namespace rhap::prediction
