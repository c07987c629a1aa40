// rhap::distance EDT against the brute-force oracle (tests/support/brute_force_edt.h), the
// straightforward baseline (bench/baselines) and OpenCV's precise EDT.
#include "rhap/distance/edt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "baselines/edt_baseline.h"
#include "baselines/opencv_edt.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "support/brute_force_edt.h"

namespace rhap::distance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<double> kOccupancies = {0.01, 0.05, 0.2, 0.5, 0.95};

template <int D>
grid::OccupancyGrid<D> random_grid(const Veci<D>& size, const Vec<D>& voxel_m, double p,
                                   uint64_t seed) {
  grid::OccupancyGrid<D> g(grid::GridGeometry<D>::make(size, Vec<D>::Zero(), voxel_m));
  Rng rng(seed);
  for (int64_t i = 0; i < g.count(); ++i) g[i] = rng.bernoulli(p) ? 1 : 0;
  return g;
}

template <int D>
std::string label(const grid::OccupancyGrid<D>& g, double p, EdtTarget t) {
  return grid::describe(g.geometry()) + ", occupancy " + std::to_string(p) +
         (t == EdtTarget::kOccupied ? ", to occupied" : ", to free");
}

// Exact (rel_tol = 0) or relative comparison; infinities must match exactly.
void expect_matches(const std::vector<float>& got, const std::vector<double>& want, double rel_tol,
                    const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  int64_t bad = 0;
  for (size_t i = 0; i < got.size() && bad < 5; ++i) {
    const double g = got[i];
    const double w = want[i];
    const bool ok = std::isinf(w) || std::isinf(g)
                        ? g == w
                        : (rel_tol == 0.0 ? g == w : std::abs(g - w) <= rel_tol * std::abs(w));
    if (!ok) {
      ++bad;
      ADD_FAILURE() << what << ": voxel " << i << " got " << g << " want " << w;
    }
  }
}

template <int D>
std::vector<Veci<D>> test_sizes();
template <>
std::vector<Veci<2>> test_sizes<2>() {
  return {Veci<2>(1, 23),  Veci<2>(23, 1), Veci<2>(1, 1),
          Veci<2>(17, 13), Veci<2>(64, 3), Veci<2>(45, 38)};
}
template <>
std::vector<Veci<3>> test_sizes<3>() {
  return {Veci<3>(17, 5, 9), Veci<3>(33, 31, 7), Veci<3>(1, 1, 20),
          Veci<3>(5, 1, 11), Veci<3>(1, 9, 1),   Veci<3>(40, 3, 2)};
}

template <int D>
void check_against_oracle(const Vec<D>& voxel_m, double rel_tol, bool baseline) {
  uint64_t seed = 7;
  grid::Grid<float, D> out;
  for (const Veci<D>& size : test_sizes<D>()) {
    for (double p : kOccupancies) {
      const grid::OccupancyGrid<D> occ = random_grid<D>(size, voxel_m, p, ++seed);
      for (EdtTarget t : {EdtTarget::kOccupied, EdtTarget::kFree}) {
        if (baseline) {
          bench::baseline_squared_edt(occ, t, &out);
        } else {
          squared_edt(occ, t, &out);
        }
        expect_matches(out.values(), test::brute_force_squared_edt(occ, t), rel_tol,
                       label(occ, p, t));
      }
    }
  }
}

TEST(EdtTest, UnitVoxelsExact2D) { check_against_oracle<2>(Vec<2>::Ones(), 0.0, false); }
TEST(EdtTest, UnitVoxelsExact3D) { check_against_oracle<3>(Vec<3>::Ones(), 0.0, false); }
TEST(EdtTest, AnisotropicVoxels2D) { check_against_oracle<2>(Vec<2>(0.05, 0.2), 1e-6, false); }
TEST(EdtTest, AnisotropicVoxels3D) {
  check_against_oracle<3>(Vec<3>(0.05, 0.1, 0.2), 1e-6, false);
  check_against_oracle<3>(Vec<3>(0.2, 0.05, 0.1), 1e-6, false);
}
TEST(EdtTest, BaselineMatchesOracle) {
  check_against_oracle<2>(Vec<2>::Ones(), 0.0, true);
  check_against_oracle<3>(Vec<3>::Ones(), 0.0, true);
  check_against_oracle<3>(Vec<3>(0.05, 0.1, 0.2), 1e-6, true);
}

TEST(EdtTest, OpenCvAgreesWithOracle) {
  uint64_t seed = 100;
  grid::Grid<float, 2> out;
  for (double voxel : {1.0, 0.05}) {
    for (double p : kOccupancies) {
      grid::OccupancyGrid2 occ =
          random_grid<2>(Veci<2>(57, 41), Vec<2>::Constant(voxel), p, ++seed);
      occ[100] = 1;  // OpenCV has no +inf: keep at least one occupied voxel
      bench::opencv_squared_edt(occ, &out);
      const std::vector<double> want = test::brute_force_squared_edt(occ, EdtTarget::kOccupied);
      for (size_t i = 0; i < want.size(); ++i) {
        ASSERT_NEAR(out.values()[i], want[i], 1e-3 * want[i] + 1e-9)
            << label(occ, p, EdtTarget::kOccupied) << " voxel " << i;
      }
    }
  }
  const grid::OccupancyGrid2 aniso = random_grid<2>(Veci<2>(8, 8), Vec<2>(0.1, 0.2), 0.2, 1);
  EXPECT_THROW(bench::opencv_squared_edt(aniso, &out), Error);
}

TEST(EdtTest, EmptyTargetIsInfinite) {
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Veci<3>(9, 7, 5), Vec3::Zero(), 0.1));
  grid::Grid3<float> out;
  squared_edt(occ, EdtTarget::kOccupied, &out);
  for (float v : out.values()) ASSERT_EQ(v, kInf);
  squared_edt(occ, EdtTarget::kFree, &out);
  for (float v : out.values()) ASSERT_EQ(v, 0.0f);
  occ.fill(1);
  squared_edt(occ, EdtTarget::kFree, &out);
  for (float v : out.values()) ASSERT_EQ(v, kInf);
  squared_edt(occ, EdtTarget::kOccupied, &out);
  for (float v : out.values()) ASSERT_EQ(v, 0.0f);

  grid::OccupancyGrid2 occ2(grid::GridGeometry2::make(Veci<2>(13, 4), Vec2::Zero(), 1.0));
  const grid::Grid2<float> inf2 = squared_edt(occ2);
  for (float v : inf2.values()) ASSERT_EQ(v, kInf);
}

TEST(EdtTest, SignedDistanceMatchesOracle) {
  uint64_t seed = 300;
  grid::Grid3<float> out3, base3;
  for (const Vec<3>& voxel : {Vec<3>(1, 1, 1), Vec<3>(0.05, 0.1, 0.2)}) {
    for (double p : kOccupancies) {
      const grid::OccupancyGrid3 occ = random_grid<3>(Veci<3>(19, 13, 11), voxel, p, ++seed);
      const std::vector<double> want = test::brute_force_signed_distance(occ);
      signed_distance(occ, &out3);
      expect_matches(out3.values(), want, 1e-6, "sdf " + label(occ, p, EdtTarget::kOccupied));
      bench::baseline_signed_distance(occ, &base3);
      expect_matches(base3.values(), want, 1e-6, "baseline sdf");
      for (int64_t i = 0; i < occ.count(); ++i) {
        ASSERT_EQ(out3[i] > 0, occ[i] == 0) << "sign at voxel " << i;
      }
    }
  }
  for (const Veci<3>& size : test_sizes<3>()) {  // thin grids: lines of one state, length 1
    for (double p : kOccupancies) {
      const grid::OccupancyGrid3 occ = random_grid<3>(size, Vec<3>::Ones(), p, ++seed);
      signed_distance(occ, &out3);
      expect_matches(out3.values(), test::brute_force_signed_distance(occ), 1e-6, "sdf small");
    }
  }
  grid::Grid2<float> out2;
  for (const Veci<2>& size : test_sizes<2>()) {
    for (double p : kOccupancies) {
      const grid::OccupancyGrid2 occ = random_grid<2>(size, Vec<2>::Ones(), p, ++seed);
      signed_distance(occ, &out2);
      expect_matches(out2.values(), test::brute_force_signed_distance(occ), 1e-6, "sdf small 2-D");
    }
  }
  for (double p : kOccupancies) {
    const grid::OccupancyGrid2 occ = random_grid<2>(Veci<2>(37, 29), Vec<2>(0.1, 0.05), p, ++seed);
    signed_distance(occ, &out2);
    expect_matches(out2.values(), test::brute_force_signed_distance(occ), 1e-6, "sdf 2-D");
  }
}

TEST(EdtTest, SignedDistanceSingleVoxelAndBox) {
  const double voxel = 0.1;
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Veci<3>(21, 21, 21), Vec3::Zero(), voxel));
  EXPECT_EQ(signed_distance(occ)[0], kInf);  // nothing occupied
  const Veci<3> c(10, 10, 10);
  occ.at(c) = 1;
  grid::Grid3<float> sdf = signed_distance(occ);
  EXPECT_FLOAT_EQ(sdf.at(c), -voxel);  // the nearest free centre is one voxel away
  EXPECT_FLOAT_EQ(sdf.at(Veci<3>(13, 14, 10)), 5 * voxel);
  EXPECT_FLOAT_EQ(sdf.at(Veci<3>(0, 0, 0)), std::sqrt(300.0) * voxel);

  occ.fill(0);
  for (int64_t z = 5; z <= 15; ++z)
    for (int64_t y = 5; y <= 15; ++y)
      for (int64_t x = 5; x <= 15; ++x) occ.at(Veci<3>(x, y, z)) = 1;
  signed_distance(occ, &sdf);
  EXPECT_FLOAT_EQ(sdf.at(c), -6 * voxel);  // centre of the 11³ box: 6 voxels to the face
  EXPECT_FLOAT_EQ(sdf.at(Veci<3>(5, 10, 10)), -voxel);
  EXPECT_FLOAT_EQ(sdf.at(Veci<3>(4, 10, 10)), voxel);
  EXPECT_FLOAT_EQ(sdf.at(Veci<3>(2, 2, 10)), std::sqrt(18.0) * voxel);

  occ.fill(1);
  signed_distance(occ, &sdf);
  for (float v : sdf.values()) ASSERT_EQ(v, -kInf);
}

template <int D>
void expect_bitwise_equal(const grid::Grid<float, D>& a, const grid::Grid<float, D>& b,
                          const std::string& what) {
  ASSERT_EQ(a.count(), b.count()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.count()), 0) << what;
}

TEST(EdtTest, ThreadCountIndependent) {
  const grid::OccupancyGrid3 occ3 =
      random_grid<3>(Veci<3>(70, 45, 38), Vec<3>(0.05, 0.1, 0.2), 0.05, 11);
  // 6 slices: one thread runs slice by slice, two threads the tile/row split.
  const grid::OccupancyGrid3 thin3 = random_grid<3>(Veci<3>(53, 40, 6), Vec<3>::Ones(), 0.2, 12);
  const grid::OccupancyGrid2 occ2 = random_grid<2>(Veci<2>(301, 203), Vec<2>(0.05, 0.07), 0.05, 13);
  grid::Grid3<float> a3, b3, c3, d3, e3, f3;
  grid::Grid2<float> a2, b2, c2, d2;
  {
    ScopedThreads one(1);
    squared_edt(occ3, EdtTarget::kOccupied, &a3);
    signed_distance(occ3, &c3);
    squared_edt(thin3, EdtTarget::kFree, &e3);
    squared_edt(occ2, EdtTarget::kOccupied, &a2);
    signed_distance(occ2, &c2);
  }
  {
    ScopedThreads two(2);
    squared_edt(occ3, EdtTarget::kOccupied, &b3);
    signed_distance(occ3, &d3);
    squared_edt(thin3, EdtTarget::kFree, &f3);
    squared_edt(occ2, EdtTarget::kOccupied, &b2);
    signed_distance(occ2, &d2);
  }
  expect_bitwise_equal(a3, b3, "3-D squared");
  expect_bitwise_equal(c3, d3, "3-D signed");
  expect_bitwise_equal(e3, f3, "3-D thin squared");
  expect_bitwise_equal(a2, b2, "2-D squared");
  expect_bitwise_equal(c2, d2, "2-D signed");
}

TEST(EdtTest, OutputIsResizedOnlyWhenGeometryDiffers) {
  const grid::OccupancyGrid3 big = random_grid<3>(Veci<3>(30, 20, 10), Vec<3>::Ones(), 0.1, 21);
  const grid::OccupancyGrid3 small =
      random_grid<3>(Veci<3>(7, 9, 11), Vec<3>(0.1, 0.1, 0.2), 0.1, 22);
  grid::Grid3<float> out;
  squared_edt(big, EdtTarget::kOccupied, &out);
  const float* data = out.data();
  squared_edt(big, EdtTarget::kFree, &out);
  EXPECT_EQ(out.data(), data);  // same geometry: reused in place
  squared_edt(small, EdtTarget::kOccupied, &out);
  EXPECT_EQ(out.geometry(), small.geometry());
  expect_matches(out.values(), test::brute_force_squared_edt(small, EdtTarget::kOccupied), 1e-6,
                 "after resize");
  signed_distance(big, &out);
  EXPECT_EQ(out.geometry(), big.geometry());
  expect_matches(out.values(), test::brute_force_signed_distance(big), 1e-6, "sdf after resize");
}

TEST(EdtTest, RejectsEmptyGrid) {
  const grid::OccupancyGrid2 empty;
  grid::Grid2<float> out;
  EXPECT_THROW(squared_edt(empty, EdtTarget::kOccupied, &out), Error);
  EXPECT_THROW(signed_distance(empty, &out), Error);
}

}  // namespace
}  // namespace rhap::distance
