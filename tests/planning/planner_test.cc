#include "rhap/planning/planner.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/scene.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/point_robot.h"

namespace rhap::planning {
namespace {

const std::string kScenes = std::string(RHAP_SOURCE_DIR) + "/examples/scenes/";

std::shared_ptr<const distance::TimedField2> field2(const io::Scene& s) {
  return std::make_shared<distance::StaticTimedField<2>>(
      std::make_shared<distance::GridDistanceField2>(
          distance::GridDistanceField2::from_occupancy(io::rasterise2(s))));
}
std::shared_ptr<const distance::TimedField3> field3(const io::Scene& s) {
  return std::make_shared<distance::StaticTimedField<3>>(
      std::make_shared<distance::GridDistanceField3>(
          distance::GridDistanceField3::from_occupancy(io::rasterise3(s))));
}

TEST(Planner, Point2dBoxesIsCollisionFree) {
  const io::Scene s = io::read_scene(kScenes + "point2d_boxes.yaml");
  const Planner<2> planner(std::make_shared<robot::PointRobot>(2, 0.2), field2(s),
                           PlannerParams::point2d_example());
  for (int n : {20, 50, 100}) {
    PlanRequest r{*s.start, *s.goal, {}, {}, *s.total_time_s, n, 0.0};
    const PlanResult res = planner.plan(r);
    EXPECT_EQ(res.status, PlanStatus::kCollisionFree) << n << ": " << res.message;
    EXPECT_LT(res.solve.final_cost, res.solve.initial_cost);
    EXPECT_GT(res.check.min_clearance_m, 0.0);
    // Start and goal are met.
    EXPECT_LT((res.trajectory.q(0) - *s.start).norm(), 1e-3);
    EXPECT_LT((res.trajectory.q(n - 1) - *s.goal).norm(), 1e-3);
  }
}

TEST(Planner, HsrTableReachIsCollisionFreeWithinVelocityLimits) {
  const io::Scene s = io::read_scene(kScenes + "hsr_table_reach.yaml");
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const auto f = field3(s);
  for (const auto& [name, params] : {std::pair{"original", PlannerParams::original_release()},
                                     std::pair{"rhap", PlannerParams::rhap_hsr()}}) {
    const Planner<3> planner(hsr, f, params);
    PlanRequest r{*s.start, *s.goal, {}, {}, 0.0, 20, 0.0};
    r.total_time_s = *s.total_time_s;
    const PlanResult res = planner.plan(r);
    // The release's trajectory is collision-free but too fast between its support states.
    EXPECT_EQ(res.status, std::string(name) == "rhap" ? PlanStatus::kCollisionFree
                                                      : PlanStatus::kOverVelocityLimit)
        << name << ": " << res.message;
    EXPECT_TRUE(res.check.collision_free);
    std::cout << name << ": " << res.message << ", iterations " << res.solve.iterations
              << ", max velocity ratio " << res.check.max_velocity_ratio << ", solve "
              << res.timings.ms("solve") << " ms\n";
    if (std::string(name) == "rhap") {
      // Along the whole continuous trajectory (the dense check's interpolated states); with twice
      // the states within 1 % (1.007, docs/planning.md).
      EXPECT_LE(res.check.max_velocity_ratio, 1.0);
      PlanRequest r40 = r;
      r40.num_states = 40;
      const PlanResult res40 = planner.plan(r40);
      EXPECT_EQ(res40.status, PlanStatus::kCollisionFree) << res40.message;
      EXPECT_LE(res40.check.max_velocity_ratio, 1.01);
    } else {
      EXPECT_GT(res.check.max_velocity_ratio, 2.0);  // the release's overshoot (docs/planning.md)
    }
  }
}

// plan() keeps its solver workspace across calls (per thread): planning again, also after a
// problem of another shape, gives the identical result.
TEST(Planner, RepeatedPlansAreIdentical) {
  const io::Scene s = io::read_scene(kScenes + "hsr_table_reach.yaml");
  const Planner<3> planner(std::make_shared<robot::MobileManipulator>(robot::hsr()), field3(s),
                           PlannerParams::original_release());
  const PlanRequest r{*s.start, *s.goal, {}, {}, *s.total_time_s, 20, 0.0};
  const PlanResult a = planner.plan(r);
  PlanRequest other = r;
  other.num_states = 12;
  planner.plan(other);
  const PlanResult b = planner.plan(r);
  EXPECT_EQ(a.solve.iterations, b.solve.iterations);
  EXPECT_EQ(a.solve.final_cost, b.solve.final_cost);
  EXPECT_EQ(a.check.min_clearance_m, b.check.min_clearance_m);
  for (int k = 0; k < r.num_states; ++k) EXPECT_EQ(a.trajectory.states[k], b.trajectory.states[k]);
}

TEST(Planner, BadRequestsAreRejected) {
  const io::Scene s = io::read_scene(kScenes + "point2d_boxes.yaml");
  const Planner<2> planner(std::make_shared<robot::PointRobot>(2, 0.2), field2(s),
                           PlannerParams::point2d_example());
  PlanRequest ok{*s.start, *s.goal, {}, {}, 10.0, 20, 0.0};
  PlanRequest r = ok;
  r.start_q = VecX::Zero(3);
  EXPECT_THROW(planner.plan(r), Error);
  r = ok;
  r.goal_q[1] = NAN;
  EXPECT_THROW(planner.plan(r), Error);
  r = ok;
  r.total_time_s = 0;
  EXPECT_THROW(planner.plan(r), Error);
  r = ok;
  r.num_states = 1;
  EXPECT_THROW(planner.plan(r), Error);
  // Joint limits.
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const Planner<3> hp(hsr, field3(io::read_scene(kScenes + "hsr_table_reach.yaml")),
                      PlannerParams::original_release());
  PlanRequest h{VecX::Zero(8), VecX::Zero(8), {}, {}, 5.0, 10, 0.0};
  h.goal_q[3] = 2.0;  // arm lift beyond 0.69 m
  try {
    hp.plan(h);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("arm_lift"), std::string::npos) << e.what();
  }
}

TEST(Planner, StartInCollisionIsReported) {
  const io::Scene s = io::read_scene(kScenes + "point2d_boxes.yaml");
  const Planner<2> planner(std::make_shared<robot::PointRobot>(2, 0.2), field2(s),
                           PlannerParams::point2d_example());
  PlanRequest r{(VecX(2) << 1.6, 1.2).finished(), *s.goal, {}, {}, 10.0, 20, 0.0};
  const PlanResult res = planner.plan(r);
  EXPECT_EQ(res.status, PlanStatus::kStartInCollision);
  EXPECT_FALSE(res.collision_free());
}

TEST(Planner, UnreachableGoalIsFlagged) {
  const io::Scene s = io::read_scene(kScenes + "point2d_boxes.yaml");
  const Planner<2> planner(std::make_shared<robot::PointRobot>(2, 0.2), field2(s),
                           PlannerParams::point2d_example());
  // The goal is inside a box: the trajectory must end in collision and say so.
  PlanRequest r{*s.start, (VecX(2) << 3.8, 3.4).finished(), {}, {}, 10.0, 20, 0.0};
  const PlanResult res = planner.plan(r);
  EXPECT_EQ(res.status, PlanStatus::kGoalInCollision) << res.message;
  EXPECT_NE(res.message.find("goal"), std::string::npos);
  EXPECT_FALSE(res.check.collision_free);
  EXPECT_FALSE(res.collision_free());
}

// Nothing anywhere: every configuration is 10 m from an obstacle.
class EmptySpace final : public distance::DistanceField<3> {
 public:
  double distance(const Vec3&, Vec3* J) const override {
    if (J) J->setZero();
    return 10.0;
  }
};

TEST(Planner, TooFastIsNotCollisionFree) {
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const Planner<3> planner(
      hsr, std::make_shared<distance::StaticTimedField<3>>(std::make_shared<EmptySpace>()),
      PlannerParams::rhap_hsr());
  PlanRequest r{VecX::Zero(8), VecX::Zero(8), {}, {}, 20.0, 20, 0.0};
  r.goal_q[0] = 2.0;  // 2 m of base travel
  const PlanResult slow = planner.plan(r);
  EXPECT_EQ(slow.status, PlanStatus::kCollisionFree) << slow.brief();
  EXPECT_TRUE(slow.check.within_velocity_limits());
  r.total_time_s = 1.0;  // 2 m in 1 s: far beyond the HSR's base speed
  const PlanResult fast = planner.plan(r);
  EXPECT_EQ(fast.status, PlanStatus::kOverVelocityLimit) << fast.brief();
  EXPECT_GT(fast.check.max_velocity_ratio, 1.5);
  EXPECT_FALSE(fast.collision_free());
  EXPECT_NE(fast.brief().find("over_velocity_limit"), std::string::npos);
  // 2 m at the base's 0.17 m/s takes at least 11.8 s: the message says so.
  EXPECT_NE(fast.message.find("needs at least 11.7647 s"), std::string::npos) << fast.message;
  EXPECT_NEAR(minimum_duration_s(*hsr, r.start_q, r.goal_q), 2.0 / 0.17, 1e-9);
  // The slowest joint decides: a 3 rad yaw turn at the base's yaw limit.
  VecX turn = VecX::Zero(8);
  turn[2] = 3.0;
  EXPECT_NEAR(minimum_duration_s(*hsr, VecX::Zero(8), turn), 3.0 / hsr->limits().velocity_max[2],
              1e-9);
  EXPECT_EQ(minimum_duration_s(*hsr, r.goal_q, r.goal_q), 0.0);
}

TEST(Planner, TryPlanReturnsAStatusForABadRequest) {
  const io::Scene s = io::read_scene(kScenes + "point2d_boxes.yaml");
  const Planner<2> planner(std::make_shared<robot::PointRobot>(2, 0.2), field2(s),
                           PlannerParams::point2d_example());
  PlanRequest r{*s.start, *s.goal, {}, {}, 10.0, 1, 0.0};
  const PlanResult bad = planner.try_plan(r);
  EXPECT_EQ(bad.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(bad.message.find("at least 2 states"), std::string::npos) << bad.message;
  EXPECT_TRUE(bad.trajectory.states.empty());
  r.num_states = 20;
  EXPECT_EQ(planner.try_plan(r).status, PlanStatus::kCollisionFree);
}

}  // namespace
}  // namespace rhap::planning

namespace rhap::planning {
namespace {

TEST(PlannerParams, PresetsByName) {
  EXPECT_EQ(PlannerParams::preset("original", robot::BaseType::kVector).qc,
            PlannerParams::original_release().qc);
  EXPECT_EQ(PlannerParams::preset("rhap", robot::BaseType::kVector).qc,
            PlannerParams::rhap_hsr().qc);
  // "default" follows the robot: rhap's HSR preset for a mobile base, GPMP2's 2-D example else.
  EXPECT_EQ(PlannerParams::preset("default", robot::BaseType::kPlanarSE2).qc,
            PlannerParams::rhap_hsr().qc);
  EXPECT_EQ(PlannerParams::preset("default", robot::BaseType::kVector).check_inter,
            PlannerParams::point2d_example().check_inter);
  try {
    PlannerParams::preset("fast", robot::BaseType::kVector);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("point2d"), std::string::npos);
  }
}

}  // namespace
}  // namespace rhap::planning
