#include "rhap/planning/evasion.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/distance/primitives.h"
#include "rhap/grid/occupancy.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/robot/mobile_manipulator.h"

namespace rhap::planning {
namespace {

// An 8 × 4 m hall. Person A stands on the robot's goal (no collision-free plan to it exists);
// person B walks straight at the robot along y = 0 at 0.7 m/s and through where it stands.
struct Scene {
  std::shared_ptr<robot::MobileManipulator> robot =
      std::make_shared<robot::MobileManipulator>(robot::hsr());
  std::shared_ptr<distance::LazyCompositeField> field;
  VecX start = robot::hsr_q(-1.5, 0.0, 0.0, robot::hsr_go_arm());
  VecX goal = robot::hsr_q(1.5, 1.2, 0.0, robot::hsr_go_arm());
  Vec2 a = Vec2(1.5, 1.2);
  Scene() {
    grid::OccupancyGrid3 occ(
        grid::GridGeometry3::make(Vec3i(160, 80, 32), Vec3(-4, -2, 0.025), 0.05), 0);
    field = std::make_shared<distance::LazyCompositeField>(
        std::make_shared<distance::GridDistanceField3>(
            distance::GridDistanceField3::from_occupancy(occ)));
  }
  static Vec2 b(double t) { return Vec2(3.5 - 0.7 * t, 0.0); }
  // The true future of both people from t over 20 steps of 0.5 s, as the planner's world.
  CycleWorld predict(double t) {
    distance::Predictions p;
    p.t0_s = t;
    p.people.push_back({{a}});
    distance::PersonPrediction pb;
    for (int k = 0; k < 20; ++k) pb.positions_m.push_back(b(t + 0.5 * k));
    p.people.push_back(pb);
    field->update(p);
    CycleWorld world{field, nullptr, {}};
    for (const auto& person : p.people)
      world.moving_obstacles.push_back({{t, 0.5, person.positions_m}, 0.3});
    return world;
  }
  // Closed loop at 5 Hz for 12 s; the robot follows its trajectory exactly. Returns the minimum
  // clearance between the robot's spheres and person B.
  double run(RecedingHorizonParams params, int* evasions, int* stops) {
    RecedingHorizonPlanner rh(robot, params);
    rh.set_goal(goal);
    VecX q = start, v = VecX::Zero(8);
    double min_clearance = INFINITY;
    std::vector<Vec3> centres;
    *stops = 0;
    for (double t = 0.0; t < 12.0; t += 0.2) {
      const CycleResult c = rh.cycle(t, q, v, predict(t));
      *stops += c.action == CycleAction::kStopped;
      for (double tt = t; tt < t + 0.2 - 1e-9; tt += 0.05) {
        if (rh.has_trajectory())
          rh.trajectory().at(tt + 0.05, &q, &v);
        else
          v.setZero();
        robot->sphere_centres(q, &centres);
        for (size_t s = 0; s < centres.size(); ++s)
          min_clearance = std::min(min_clearance,
                                   distance::cylinder_distance(
                                       VerticalCylinder{b(tt + 0.05), 0.3, 2.0, 0.0}, centres[s]) -
                                       robot->spheres()[s].radius_m);
      }
    }
    *evasions = rh.evasions();
    return min_clearance;
  }
};

TEST(Evasion, APersonWalkingStraightAtARobotWithNoPathToItsGoalIsAvoided) {
  Scene scene;
  int evasions = 0, stops = 0;
  const double with = scene.run(RecedingHorizonParams{}, &evasions, &stops);
  EXPECT_GE(evasions, 1);
  EXPECT_GT(with, 0.0) << "the robot was hit while evading";
  // Without evasion the robot holds still in the person's path and is walked into.
  RecedingHorizonParams off;
  off.evasion.enabled = false;
  int evasions_off = 0, stops_off = 0;
  const double without = scene.run(off, &evasions_off, &stops_off);
  EXPECT_EQ(evasions_off, 0);
  EXPECT_GT(stops_off, 0);
  EXPECT_LT(without, 0.0);
}

TEST(Evasion, TargetsAreRankedByTheirWorstClearance) {
  Scene scene;
  scene.predict(0.0);
  const VecX q = robot::hsr_q(0.0, 0.0, 0.0, robot::hsr_go_arm());
  const std::vector<EvasionTarget> t =
      rank_evasion_targets(*scene.robot, *scene.field, 0.0, q, 0.136, EvasionParams{});
  ASSERT_EQ(t.size(), 24u);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_GE(t[i - 1].clearance_m, t[i].clearance_m - 1e-9);
  // Person B walks along y = 0: the best waypoints leave the line sideways; those along it
  // (towards or away from B, who is faster) are the worst.
  EXPECT_GT(std::abs(t.front().q[1]), 0.3);
  EXPECT_LT(t.back().clearance_m, 0.0);
  EXPECT_NEAR(std::abs(t.back().q[1]), 0.0, 1e-9);
  EXPECT_THROW(rank_evasion_targets(*scene.robot, *scene.field, 0.0, q, 0.0, EvasionParams{}),
               Error);
  EvasionParams bad;
  bad.radii_m = {};
  EXPECT_THROW(bad.validate(), Error);
}

}  // namespace
}  // namespace rhap::planning
