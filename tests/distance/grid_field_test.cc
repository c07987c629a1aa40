#include "rhap/distance/grid_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/grid/occupancy.h"
#include "support/numeric.h"

namespace rhap::distance {
namespace {

// A grid holding the affine function a·p + b at its voxel centres: multilinear interpolation
// reproduces it exactly, so value and gradient (metres per metre) are known everywhere inside.
grid::Grid<float, 3> affine_grid(const grid::GridGeometry3& g, const Vec3& a, double b) {
  grid::Grid<float, 3> v(g);
  for (int64_t l = 0; l < v.count(); ++l)
    v[l] = static_cast<float>(a.dot(g.centre_m(g.unravel(l))) + b);
  return v;
}

TEST(GridField, ReproducesAffineFieldWithGradientInMetresPerMetre) {
  // Anisotropic voxels: a gradient not divided by the voxel size would be off by 0.05 / 0.1 / 0.2.
  const auto g =
      grid::GridGeometry3::make(Vec3i(9, 7, 5), Vec3(-0.3, 0.2, 0.1), Vec3(0.05, 0.1, 0.2));
  const Vec3 a(0.5, -0.25, 0.125);
  const GridDistanceField3 field(affine_grid(g, a, 0.75));
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(rng.uniform(-0.3, 0.1), rng.uniform(0.2, 0.8), rng.uniform(0.1, 0.9));
    Vec3 J;
    const double d = field.distance(p, &J);
    // Values are stored as float: agreement to float precision.
    EXPECT_NEAR(d, a.dot(p) + 0.75, 1e-6);
    EXPECT_LT((J - a).norm(), 1e-5) << J.transpose();
  }
}

TEST(GridField, GradientMatchesNumericDerivativeOfInterpolant) {
  Rng rng(11);
  const auto g = grid::GridGeometry3::make(Vec3i(6, 5, 4), Vec3::Zero(), Vec3(0.1, 0.07, 0.05));
  grid::Grid<float, 3> v(g);
  for (int64_t l = 0; l < v.count(); ++l) v[l] = static_cast<float>(rng.uniform(-1, 1));
  const GridDistanceField3 field(v);
  for (int i = 0; i < 200; ++i) {
    // Inside the box and beyond it (the extension), away from cell boundaries' kinks.
    const Vec3 p(rng.uniform(-0.3, 0.8), rng.uniform(-0.3, 0.6), rng.uniform(-0.2, 0.4));
    Vec3 J;
    field.distance(p, &J);
    const Vec3 Jn =
        testing::numeric_gradient<3>([&](const Vec3& x) { return field.distance(x); }, p, 1e-7);
    EXPECT_TRUE(J.isApprox(Jn, 1e-4) || (J - Jn).norm() < 1e-5)
        << J.transpose() << " vs " << Jn.transpose();
  }
}

TEST(GridField, EqualsGridValuesAtVoxelCentres) {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(20, 10), Vec2(1.0, -1.0), 0.05), 0);
  grid::mark_box(occ, Box2{Vec2(1.3, -0.8), Vec2(1.5, -0.6)});
  const GridDistanceField2 field = GridDistanceField2::from_occupancy(occ);
  const auto& g = field.geometry();
  for (int64_t l = 0; l < field.values().count(); ++l) {
    const Vec2 p = g.centre_m(g.unravel(l));
    EXPECT_NEAR(field.distance(p), field.values()[l], 1e-6);
  }
  // The upper face of the box of centres is inside (no out-of-range edge case).
  EXPECT_TRUE(field.in_interpolation_box(g.last_centre_m()));
  EXPECT_NEAR(field.distance(g.last_centre_m()), field.values()[field.values().count() - 1], 1e-6);
}

TEST(GridField, OutsideTheMapFallsOffAndPointsBackInside) {
  const auto g = grid::GridGeometry3::make(Vec3i(10, 10, 10), Vec3::Zero(), 0.1);
  const GridDistanceField3 field(affine_grid(g, Vec3(0, 0, 0), 2.0));  // 2 m everywhere inside
  Vec3 J;
  // 0.5 m beyond the +x face (last centre at x = 0.9).
  double d = field.distance(Vec3(1.4, 0.5, 0.5), &J);
  EXPECT_NEAR(d, 1.5, 1e-9);
  EXPECT_TRUE(J.isApprox(Vec3(-1, 0, 0)));
  // Beyond a corner: distance to the corner, gradient towards it.
  d = field.distance(Vec3(-0.3, -0.4, 0.5), &J);
  EXPECT_NEAR(d, 2.0 - 0.5, 1e-9);
  EXPECT_TRUE(J.isApprox(Vec3(0.6, 0.8, 0)));
  // Far away: negative (treated as an obstacle), never zero cost with zero gradient.
  d = field.distance(Vec3(0.5, 0.5, 10.0), &J);
  EXPECT_LT(d, 0.0);
  EXPECT_GT(J.norm(), 0.9);
  // Continuous across the boundary.
  EXPECT_NEAR(field.distance(Vec3(0.9 + 1e-9, 0.5, 0.5)), field.distance(Vec3(0.9, 0.5, 0.5)),
              1e-8);
}

TEST(GridField, OutsideFreeGrowsAndPointsAway) {
  const auto g = grid::GridGeometry3::make(Vec3i(10, 10, 10), Vec3::Zero(), 0.1);
  const GridDistanceField3 field(affine_grid(g, Vec3(0, 0, 0), 2.0), Outside::kFree);
  EXPECT_EQ(field.outside(), Outside::kFree);
  Vec3 J;
  double d = field.distance(Vec3(1.4, 0.5, 0.5), &J);
  EXPECT_NEAR(d, 2.5, 1e-9);
  EXPECT_TRUE(J.isApprox(Vec3(1, 0, 0)));
  d = field.distance(Vec3(-0.3, -0.4, 0.5), &J);
  EXPECT_NEAR(d, 2.5, 1e-9);
  EXPECT_TRUE(J.isApprox(Vec3(-0.6, -0.8, 0)));
  // Inside it is the same field as kRepel; continuous across the boundary.
  const GridDistanceField3 repel(affine_grid(g, Vec3(0, 0, 0), 2.0));
  EXPECT_EQ(field.distance(Vec3(0.4, 0.5, 0.6)), repel.distance(Vec3(0.4, 0.5, 0.6)));
  EXPECT_NEAR(field.distance(Vec3(0.9 + 1e-9, 0.5, 0.5)), field.distance(Vec3(0.9, 0.5, 0.5)),
              1e-8);
  // The numeric gradient agrees beyond the edge.
  const Vec3 p(1.3, 1.2, 0.4);
  field.distance(p, &J);
  for (int a = 0; a < 3; ++a) {
    Vec3 dp = Vec3::Zero();
    dp[a] = 1e-6;
    EXPECT_NEAR((field.distance(p + dp) - field.distance(p - dp)) / 2e-6, J[a], 1e-6);
  }
}

TEST(GridField, EmptyMapIsInfinitelyFarWithZeroGradient) {
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Vec3i(4, 4, 4), Vec3::Zero(), 0.1), 0);
  const GridDistanceField3 field = GridDistanceField3::from_occupancy(occ);
  Vec3 J = Vec3::Ones();
  EXPECT_EQ(field.distance(Vec3(0.1, 0.1, 0.1), &J), INFINITY);
  EXPECT_TRUE(J.isZero());
  EXPECT_EQ(field.distance(Vec3(5, 5, 5), &J), INFINITY);
}

TEST(GridField, NonFiniteQueryThrows) {
  const auto g = grid::GridGeometry3::make(Vec3i(4, 4, 4), Vec3::Zero(), 0.1);
  const GridDistanceField3 field(affine_grid(g, Vec3::Zero(), 1.0));
  EXPECT_THROW(field.distance(Vec3(NAN, 0, 0)), Error);
  EXPECT_THROW(field.distance(Vec3(0, INFINITY, 0)), Error);
}

TEST(GridField, SingleVoxelAxisIsHandled) {
  // A 2-D-like 3-D grid (nz = 1): z outside the single slice falls off with |z − z0|.
  const auto g = grid::GridGeometry3::make(Vec3i(5, 5, 1), Vec3::Zero(), 0.1);
  const GridDistanceField3 field(affine_grid(g, Vec3(1, 0, 0), 0.0));
  Vec3 J;
  EXPECT_NEAR(field.distance(Vec3(0.2, 0.2, 0.0), &J), 0.2, 1e-7);
  EXPECT_NEAR(J.x(), 1.0, 1e-6);
  EXPECT_NEAR(field.distance(Vec3(0.2, 0.2, 0.3), &J), 0.2 - 0.3, 1e-7);
  EXPECT_NEAR(J.z(), -1.0, 1e-9);
}

// The field as specified in grid_field.h, built from interpolate_grid() alone (the oracle of
// GridDistanceField::distance's fast inside-the-box path): clamp to the box of voxel centres,
// interpolate there, extend by ∓‖p − c‖ outside.
template <int D>
double reference_distance(const grid::Grid<float, D>& v, Outside outside, const Vec<D>& p,
                          Vec<D>* J) {
  const grid::GridGeometry<D>& g = v.geometry();
  const Vec<D> c = g.continuous_index(p);
  Vec<D> cc = c;
  bool clamped[D];
  bool out = false;
  for (int a = 0; a < D; ++a) {
    cc[a] = std::clamp(c[a], 0.0, static_cast<double>(g.size[a] - 1));
    clamped[a] = cc[a] != c[a];
    out |= clamped[a];
  }
  double d = interpolate_grid(v, cc, J);
  if (!std::isfinite(d) || !out) return d;
  const Vec<D> delta = p - (g.origin_m + cc.cwiseProduct(g.voxel_size_m));
  const double beyond = delta.norm();
  const double sign = outside == Outside::kFree ? 1.0 : -1.0;
  d += sign * beyond;
  if (J) {
    for (int a = 0; a < D; ++a) {
      if (clamped[a]) (*J)[a] = 0.0;
    }
    if (beyond > 0.0) *J += sign * delta / beyond;
  }
  return d;
}

template <int D>
void expect_matches_reference(const grid::GridGeometry<D>& g, uint64_t seed) {
  Rng rng(seed);
  grid::Grid<float, D> v(g);
  for (int64_t l = 0; l < v.count(); ++l) {
    // Mostly random values; a few +inf cells (no obstacle) to exercise the infinite answer.
    v[l] = rng.uniform(0, 1) < 0.03 ? INFINITY : static_cast<float>(rng.uniform(-1, 2));
  }
  const Vec<D> lo = g.origin_m - 0.5 * g.voxel_size_m.cwiseProduct(g.size.template cast<double>());
  const Vec<D> hi = g.last_centre_m() + 0.5 * (g.last_centre_m() - g.origin_m);
  for (const Outside mode : {Outside::kRepel, Outside::kFree}) {
    const GridDistanceField<D> field(v, mode);
    for (int i = 0; i < 3000; ++i) {
      Vec<D> p;
      for (int a = 0; a < D; ++a) p[a] = rng.uniform(lo[a] - 0.2, hi[a] + 0.2);
      if (i % 10 == 0) p = g.centre_m(g.unravel(i % g.count()));  // exactly on a voxel centre
      if (i % 10 == 1) p = g.last_centre_m();                     // the last centre itself
      if (i % 10 == 2) p = g.origin_m;                            // the first centre
      Vec<D> J, Jr;
      const double d = field.distance(p, &J);
      const double dr = reference_distance(v, mode, p, &Jr);
      const double d0 = field.distance(p);
      ASSERT_EQ(std::isinf(d), std::isinf(dr)) << p.transpose();
      // The fast path performs the same operations in the same order: equal bits.
      EXPECT_EQ(d, dr) << p.transpose();
      EXPECT_EQ(d0, dr) << p.transpose();
      EXPECT_EQ(J, Jr) << p.transpose() << " | " << J.transpose() << " vs " << Jr.transpose();
    }
  }
}

TEST(GridField, FastPathEqualsInterpolateGridInsideAndOutside) {
  expect_matches_reference<3>(
      grid::GridGeometry3::make(Vec3i(9, 7, 5), Vec3(-0.3, 0.2, 0.1), Vec3(0.05, 0.1, 0.2)), 5);
  expect_matches_reference<3>(grid::GridGeometry3::make(Vec3i(6, 5, 1), Vec3::Zero(), 0.1), 6);
  expect_matches_reference<3>(grid::GridGeometry3::make(Vec3i(2, 2, 2), Vec3(1, 2, 3), 0.5), 7);
  expect_matches_reference<2>(grid::GridGeometry2::make(Vec2i(11, 8), Vec2(-1, 0.5), 0.05), 8);
  expect_matches_reference<2>(grid::GridGeometry2::make(Vec2i(1, 8), Vec2::Zero(), 0.1), 9);
}

}  // namespace
}  // namespace rhap::distance
