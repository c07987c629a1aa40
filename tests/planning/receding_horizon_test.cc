#include "rhap/planning/receding_horizon.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"
#include "rhap/robot/mobile_manipulator.h"

namespace rhap::planning {
namespace {

// A 6 × 4 × 1.6 m empty floor (walls far away) as a lazy composite with no people yet.
std::shared_ptr<distance::LazyCompositeField> hall() {
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Vec3i(120, 80, 32), Vec3(-3, -2, 0.025), 0.05),
                           0);
  grid::mark_box(occ, Box3{Vec3(-3, -2, 0), Vec3(3, -1.9, 1.6)});
  auto field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  return std::make_shared<distance::LazyCompositeField>(field);
}

struct Fixture {
  std::shared_ptr<robot::MobileManipulator> robot =
      std::make_shared<robot::MobileManipulator>(robot::hsr());
  std::shared_ptr<distance::LazyCompositeField> field = hall();
  VecX start = robot::hsr_q(-1.5, 0.0, 0.0, robot::hsr_go_arm());
  VecX goal = robot::hsr_q(1.5, 0.0, 0.0, robot::hsr_go_arm());
  CycleWorld world() const { return {field, nullptr, {}}; }
};

TEST(RecedingHorizon, PlansThenKeepsThenReachesTheGoal) {
  Fixture f;
  RecedingHorizonPlanner rh(f.robot);
  rh.set_goal(f.goal);
  const VecX zero = VecX::Zero(8);
  CycleResult c = rh.cycle(0.0, f.start, zero, f.world());
  ASSERT_EQ(c.action, CycleAction::kReplanned) << c.message;
  ASSERT_TRUE(rh.has_trajectory());
  EXPECT_NEAR(rh.trajectory().duration_s(), rh.estimate_time_s(f.start), 1e-9);
  // Following the plan exactly, nothing changed: kept.
  VecX q, v;
  rh.trajectory().at(0.5, &q, &v);
  c = rh.cycle(0.5, q, v, f.world());
  EXPECT_EQ(c.action, CycleAction::kKept) << c.message;
  EXPECT_EQ(rh.replans(), 1);
  // At the goal: done, no trajectory.
  c = rh.cycle(1.0, f.goal, zero, f.world());
  EXPECT_EQ(c.action, CycleAction::kGoalReached);
  EXPECT_FALSE(rh.has_trajectory());
}

TEST(RecedingHorizon, APersonOnThePathForcesAReplanThatAvoidsThem) {
  Fixture f;
  RecedingHorizonPlanner rh(f.robot);
  rh.set_goal(f.goal);
  const VecX zero = VecX::Zero(8);
  ASSERT_EQ(rh.cycle(0.0, f.start, zero, f.world()).action, CycleAction::kReplanned);
  // A person appears standing on the straight path.
  distance::Predictions p;
  p.t0_s = 0.5;
  p.people.push_back({{Vec2(0.0, 0.05)}});
  f.field->update(p);
  VecX q, v;
  rh.trajectory().at(0.5, &q, &v);
  const CycleResult c = rh.cycle(0.5, q, v, f.world());
  ASSERT_TRUE(c.action == CycleAction::kReplanned || c.action == CycleAction::kStopped)
      << to_string(c.action);
  if (c.action == CycleAction::kReplanned) {
    // The trajectory handed out is collision-free against the person, densely.
    VecX qq;
    std::vector<Vec3> centres;
    for (double t = 0.5; t <= rh.trajectory().time(rh.trajectory().size() - 1); t += 0.05) {
      rh.trajectory().at(t, &qq);
      f.robot->sphere_centres(qq, &centres);
      for (size_t s = 0; s < centres.size(); ++s)
        EXPECT_GE(f.field->distance(centres[s], t), f.robot->spheres()[s].radius_m - 1e-6);
    }
  } else {
    EXPECT_FALSE(rh.has_trajectory());
  }
}

TEST(RecedingHorizon, StopsWhenNoCollisionFreePlanExistsAndNeverHandsOutACollidingOne) {
  Fixture f;
  RecedingHorizonPlanner rh(f.robot);
  rh.set_goal(f.goal);
  // A person standing on the goal: every plan ends in collision.
  distance::Predictions p;
  p.t0_s = 0.0;
  p.people.push_back({{Vec2(1.5, 0.0)}});
  f.field->update(p);
  const VecX zero = VecX::Zero(8);
  for (int k = 0; k < 6; ++k) {
    const CycleResult c = rh.cycle(0.2 * k, f.start, zero, f.world());
    EXPECT_EQ(c.action, CycleAction::kStopped) << c.message;
    EXPECT_FALSE(rh.has_trajectory());
  }
  // The person leaves: the next cycle (a straight-line restart) plans again.
  p.people.clear();
  f.field->update(p);
  const CycleResult c = rh.cycle(1.2, f.start, zero, f.world());
  EXPECT_TRUE(c.action == CycleAction::kReplanned || c.action == CycleAction::kRecovered);
  EXPECT_TRUE(rh.has_trajectory());
}

TEST(RecedingHorizon, ABudgetMissDiscardsThePlan) {
  Fixture f;
  RecedingHorizonParams params;
  params.cycle_budget_ms = 1e-6;  // nothing can be this fast
  RecedingHorizonPlanner rh(f.robot, params);
  rh.set_goal(f.goal);
  const CycleResult c = rh.cycle(0.0, f.start, VecX::Zero(8), f.world());
  EXPECT_TRUE(c.budget_missed);
  EXPECT_EQ(c.action, CycleAction::kStopped);
  EXPECT_FALSE(rh.has_trajectory());
}

TEST(RecedingHorizon, BadInputIsAnError) {
  Fixture f;
  RecedingHorizonPlanner rh(f.robot);
  EXPECT_THROW(rh.cycle(0.0, f.start, VecX::Zero(8), f.world()), Error);  // no goal yet
  EXPECT_THROW(rh.set_goal(VecX::Zero(3)), Error);
  VecX bad = f.goal;
  bad[4] = 1.0;  // arm_flex above its upper limit 0
  EXPECT_THROW(rh.set_goal(bad), Error);
  rh.set_goal(f.goal);
  VecX nan = f.start;
  nan[0] = NAN;
  EXPECT_THROW(rh.cycle(0.0, nan, VecX::Zero(8), f.world()), Error);
  EXPECT_THROW(rh.cycle(0.0, f.start, VecX::Zero(8), CycleWorld{}), Error);  // no field
  RecedingHorizonParams p;
  p.support_dt_s = 0.0;
  EXPECT_THROW(RecedingHorizonPlanner(f.robot, p), Error);
}

}  // namespace
}  // namespace rhap::planning
