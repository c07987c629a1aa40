// The shared factor property test, stamped over every planning factor: analytic vs numeric
// Jacobians at random states (including states inside the obstacle band, so hinges are active),
// and zero error at the factor's measurement.
#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/distance/grid_field.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/grid/occupancy.h"
#include "rhap/planning/avoidance_factor.h"
#include "rhap/planning/gp_prior_factor.h"
#include "rhap/planning/interpolated_factors.h"
#include "rhap/planning/limit_factor.h"
#include "rhap/planning/obstacle_factor.h"
#include "rhap/planning/prior_factor.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/point_robot.h"
#include "support/factor_check.h"

namespace rhap::planning {
namespace {

using rhap::testing::expect_jacobians_match;

std::shared_ptr<const distance::TimedField3> box_field3() {
  grid::OccupancyGrid3 occ(
      grid::GridGeometry3::make(Vec3i(60, 60, 30), Vec3(-1.5, -1.5, 0.0), 0.05), 0);
  grid::mark_box(occ, Box3{Vec3(0.2, -0.3, 0.0), Vec3(0.6, 0.3, 0.7)});
  auto f = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  return std::make_shared<distance::StaticTimedField<3>>(f);
}

std::shared_ptr<const distance::TimedField2> box_field2() {
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(80, 80), Vec2(0, 0), 0.05), 0);
  grid::mark_box(occ, Box2{Vec2(1.5, 1.5), Vec2(2.5, 2.5)});
  auto f = std::make_shared<distance::GridDistanceField2>(
      distance::GridDistanceField2::from_occupancy(occ));
  return std::make_shared<distance::StaticTimedField<2>>(f);
}

VecX random_hsr_state(Rng& rng) {
  VecX x(16);
  x << rng.uniform(-0.6, 0.2), rng.uniform(-0.5, 0.5), rng.uniform(-3, 3), rng.uniform(0, 0.6),
      rng.uniform(-2, 0), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1), rng.uniform(-1.5, 1.5),
      VecX::NullaryExpr(8, [&](Eigen::Index) { return rng.uniform(-0.5, 0.5); });
  return x;
}

TEST(PlanningFactors, ObstacleFactorJacobiansHsr) {
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  Rng rng(1);
  const ObstacleFactor<3> f(0, hsr, box_field3(), 0.0, ObstacleCostParams{0.5, 0.1});
  int active = 0;
  for (int i = 0; i < 30; ++i) {
    const VecX x = random_hsr_state(rng);
    VecX e;
    std::vector<MatX> J(1);
    f.evaluate({&x}, &e, &J);
    active += (e.array() > 0).count();
    expect_jacobians_match(f, {x}, 1e-6, 1e-4);
  }
  EXPECT_GT(active, 50);  // hinges were active, so the test exercised the gradient path
}

TEST(PlanningFactors, ObstacleFactorZeroFarFromObstacles) {
  auto point = std::make_shared<robot::PointRobot>(2, 0.2);
  const ObstacleFactor<2> f(0, point, box_field2(), 0.0, ObstacleCostParams{0.2, 0.1});
  const VecX x = (VecX(4) << 0.5, 0.5, 0.1, 0.1).finished();
  VecX e;
  f.evaluate({&x}, &e, nullptr);
  EXPECT_EQ(e.norm(), 0.0);
  // Between voxel centres x = 1.40 (d = 0.10) and 1.45 (d = 0.05, next to the box at 1.5):
  // d(1.43) = 0.07, inside the band ε + r = 0.4.
  const VecX inside = (VecX(4) << 1.43, 2.0, 0, 0).finished();
  f.evaluate({&inside}, &e, nullptr);
  EXPECT_NEAR(e[0], (0.4 - 0.07) / 0.1, 1e-5);
  expect_jacobians_match(f, {inside}, 1e-6, 1e-4);
}

TEST(PlanningFactors, GpPriorJacobiansAndZeroAtConstantVelocity) {
  const MatX Qc = 0.1 * MatX::Identity(8, 8);
  Rng rng(2);
  for (auto base : {robot::BaseType::kVector, robot::BaseType::kPlanarSE2}) {
    const GpPriorFactor f(0, 1, base, 0.5, Qc);
    for (int i = 0; i < 20; ++i) {
      expect_jacobians_match(f, {random_hsr_state(rng), random_hsr_state(rng)}, 1e-6, 1e-4);
    }
  }
  // Constant velocity along x with zero yaw: zero error in both forms.
  VecX a = VecX::Zero(16), b = VecX::Zero(16);
  a[8] = b[8] = 0.2;
  b[0] = 0.1;
  for (auto base : {robot::BaseType::kVector, robot::BaseType::kPlanarSE2}) {
    VecX e;
    GpPriorFactor(0, 1, base, 0.5, Qc).evaluate({&a, &b}, &e, nullptr);
    EXPECT_LT(e.norm(), 1e-9);
  }
}

TEST(PlanningFactors, PriorAndLimitFactors) {
  Rng rng(3);
  const VecX q = random_hsr_state(rng).head(8), v = VecX::Constant(8, 0.1);
  const StatePriorFactor prior(0, q, v, 1e-2, 1e-2, 2);
  VecX x(16);
  x << q, v;
  VecX e;
  prior.evaluate({&x}, &e, nullptr);
  EXPECT_LT(e.norm(), 1e-12);
  x[2] += 2 * M_PI;  // yaw is wrapped
  prior.evaluate({&x}, &e, nullptr);
  EXPECT_LT(e.norm(), 1e-9);
  expect_jacobians_match(prior, {random_hsr_state(rng)});
  const VecX vmax = (VecX(8) << 0.17, 0.17, 0.5, 0.1, 0.3, 1, 1, 1).finished();
  const LimitFactor vel(0, LimitFactor::Part::kVelocity, -vmax, vmax, 1e-3, 1e-3);
  for (int i = 0; i < 10; ++i) {
    VecX s = random_hsr_state(rng);
    s.tail(8) *= 2.0;  // some beyond the limits
    expect_jacobians_match(vel, {s}, 1e-7, 1e-4);
  }
  VecX slow = VecX::Zero(16);
  vel.evaluate({&slow}, &e, nullptr);
  EXPECT_EQ(e.norm(), 0.0);
}

TEST(PlanningFactors, InterpolatedFactors) {
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const MatX Qc = 0.1 * MatX::Identity(8, 8);
  Rng rng(4);
  const gp::GpInterpolator ip(0.2, 0.5, Qc);
  const InterpolatedObstacleFactor<3> obs(0, 1, hsr, box_field3(), 0.0, ip,
                                          ObstacleCostParams{0.5, 0.1});
  const InterpolatedVelocityLimitFactor vel(0, 1, robot::BaseType::kPlanarSE2, ip,
                                            hsr->limits().velocity_max, 1e-3, 1e-3);
  for (int i = 0; i < 15; ++i) {
    const VecX a = random_hsr_state(rng), b = random_hsr_state(rng);
    expect_jacobians_match(obs, {a, b}, 1e-6, 1e-4);
    expect_jacobians_match(vel, {a, b}, 1e-7, 1e-4);
  }
}

TEST(PlanningFactors, AvoidanceFactor) {
  auto point = std::make_shared<robot::PointRobot>(2, 0.3);
  auto other = std::make_shared<MovingPoint<2>>(std::vector<double>{0.0, 2.0},
                                                std::vector<Vec2>{Vec2(0, 0), Vec2(2, 0)});
  EXPECT_TRUE(other->at(1.0).isApprox(Vec2(1, 0)));
  EXPECT_TRUE(other->at(-5).isApprox(Vec2(0, 0)));
  const AvoidanceFactor<2> f(0, point, other, 1.0, 0.5, 0.1);
  VecX x = (VecX(4) << 1.3, 0.4, 0, 0).finished();  // 0.5 m from the point: inside ε + r = 0.8
  VecX e;
  f.evaluate({&x}, &e, nullptr);
  EXPECT_NEAR(e[0], (0.8 - 0.5) / 0.1, 1e-12);
  expect_jacobians_match(f, {x});
  x << 3, 3, 0, 0;
  f.evaluate({&x}, &e, nullptr);
  EXPECT_EQ(e[0], 0.0);
  EXPECT_THROW(MovingPoint<2>({1.0, 0.5}, {Vec2(0, 0), Vec2(1, 1)}), Error);
}

}  // namespace
}  // namespace rhap::planning
