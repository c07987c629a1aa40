#include "rhap/prediction/free_space.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"

namespace rhap::prediction {
namespace {

// A 0.2 m thick wall across x = 2 from y = −1 to y = 1.
distance::GridDistanceField2 wall() {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(120, 80), Vec2(-1.0, -2.0), 0.05), 0);
  grid::mark_box(occ, Box2{Vec2(1.9, -1.0), Vec2(2.1, 1.0)});
  return distance::GridDistanceField2::from_occupancy(occ, distance::Outside::kFree);
}

std::vector<Vec2> line(const Vec2& from, const Vec2& step, int n) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) p.push_back(from + k * step);
  return p;
}

TEST(FreeSpace, APathThroughAWallStopsOrSlidesAtItsSurface) {
  const auto field = wall();
  std::vector<Vec2> head_on = line(Vec2(0, 0), Vec2(0.6, 0.0), 10);  // jumps over the wall
  EXPECT_GT(keep_in_free_space(head_on, &field), 0);
  for (const Vec2& p : head_on) {
    EXPECT_GE(field.distance(p, nullptr), -1e-9) << p.transpose();
    EXPECT_LT(p.x(), 1.95);
  }
  std::vector<Vec2> slanted = line(Vec2(0, 0.2), Vec2(0.5, 0.25), 12);
  keep_in_free_space(slanted, &field);
  for (const Vec2& p : slanted) EXPECT_GE(field.distance(p, nullptr), -1e-9);
  EXPECT_GT(slanted.back().y(), 1.0);  // slid along the wall and round its end
}

TEST(FreeSpace, FreePathsAndMissingFieldsAreUntouched) {
  const auto field = wall();
  std::vector<Vec2> free = line(Vec2(0, 1.5), Vec2(0.5, 0.0), 10);  // passes above the wall
  const std::vector<Vec2> copy = free;
  EXPECT_EQ(keep_in_free_space(free, &field), 0);
  for (size_t k = 0; k < free.size(); ++k) EXPECT_LT((free[k] - copy[k]).norm(), 1e-9);
  std::vector<Vec2> through = line(Vec2(0, 0), Vec2(0.6, 0.0), 10);
  EXPECT_EQ(keep_in_free_space(through, nullptr), 0);
}

TEST(FreeSpace, APathStartingInsideMayLeaveButNotGoDeeper) {
  const auto field = wall();
  std::vector<Vec2> out = line(Vec2(1.95, 0), Vec2(-0.2, 0.0), 5);
  keep_in_free_space(out, &field);
  EXPECT_LT(out.back().x(), 1.2);
  std::vector<Vec2> deeper = line(Vec2(1.92, 0), Vec2(0.04, 0.0), 4);
  keep_in_free_space(deeper, &field);
  for (const Vec2& p : deeper) EXPECT_LE(p.x(), 1.93);
}

TEST(FreeSpace, SampledPathInterpolatesAndClamps) {
  SampledPath p{1.0, 0.5, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)}};
  EXPECT_EQ(p.at(0.0), Vec2(0, 0));
  EXPECT_LT((p.at(1.25) - Vec2(0.5, 0)).norm(), 1e-12);
  EXPECT_LT((p.at(1.75) - Vec2(1, 0.5)).norm(), 1e-12);
  EXPECT_EQ(p.at(9.0), Vec2(1, 1));
  EXPECT_THROW(SampledPath{}.at(0.0), Error);
}

}  // namespace
}  // namespace rhap::prediction
