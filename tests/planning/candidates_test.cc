#include "rhap/planning/candidates.h"

#include <gtest/gtest.h>

#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/robot/mobile_manipulator.h"

namespace rhap::planning {
namespace {

Trajectory line(const Vec2& a, const Vec2& b, int n) {
  VecX qa = robot::hsr_q(a.x(), a.y(), 0.0, robot::hsr_go_arm());
  VecX qb = robot::hsr_q(b.x(), b.y(), 0.0, robot::hsr_go_arm());
  return straight_line(qa, qb, 0.0, (n - 1) * 0.5, n, robot::BaseType::kPlanarSE2,
                       MatX::Identity(8, 8));
}

TEST(Candidates, PassingInitialisationsGoLeftAndRightOfTheObstacleAndKeepTheEnds) {
  const Trajectory init = line(Vec2(-2, 0), Vec2(2, 0), 21);  // 0.4 m/s along x
  MovingObstacle o;  // walks towards the path's middle, meets it at t = 5 s, x = 0
  o.path.t0_s = 0.0;
  o.path.dt_s = 0.5;
  for (int k = 0; k < 20; ++k) o.path.positions_m.push_back(Vec2(2.0 - 0.4 * k * 0.5, 0.0));
  for (int side : {+1, -1}) {
    const auto bent = passing_initialisation(init, o, side, 0.8, 0.25, 0.1);
    ASSERT_TRUE(bent.has_value());
    EXPECT_EQ(bent->states.front(), init.states.front());
    EXPECT_EQ(bent->states.back().head(8), init.states.back().head(8));
    // At the meeting time the path is 0.8 m to the obstacle's left (+y) or right (−y).
    const Vec2 c = o.position_at(5.0);
    EXPECT_NEAR((bent->states[10].head<2>() - c).y(), side * 0.8, 1e-9);
    // Velocities follow the bent positions (central differences).
    EXPECT_NEAR(bent->states[5][9], (bent->states[6][1] - bent->states[4][1]) / 1.0, 1e-9);
  }
  // An obstacle that never comes near the path gives no candidate.
  MovingObstacle far = o;
  for (Vec2& p : far.path.positions_m) p.y() += 3.0;
  EXPECT_FALSE(passing_initialisation(init, far, +1, 0.8, 0.25, 0.1).has_value());
  EXPECT_EQ(o.position_at(-1.0), o.path.positions_m.front());
  EXPECT_EQ(o.position_at(100.0), o.path.positions_m.back());
  EXPECT_NEAR(o.position_at(0.25).x(), 2.0 - 0.1, 1e-12);
}

// A person standing exactly on the straight line, head-on: the candidates that pass them on the
// left and on the right give a collision-free plan; the adopted one passes on a side.
TEST(Candidates, APersonHeadOnIsPassedOnASide) {
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Vec3i(120, 80, 32), Vec3(-3, -2, 0.025), 0.05),
                           0);
  auto stat = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  auto field = std::make_shared<distance::LazyCompositeField>(stat);
  distance::Predictions p;
  p.t0_s = 0.0;
  p.people.push_back({{Vec2(0.0, 0.0)}});
  field->update(p);
  auto robot = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const VecX start = robot::hsr_q(-1.5, 0.0, 0.0, robot::hsr_go_arm());
  const VecX goal = robot::hsr_q(1.5, 0.0, 0.0, robot::hsr_go_arm());
  RecedingHorizonParams params;
  params.candidates = 4;
  RecedingHorizonPlanner rh(robot, params);
  rh.set_goal(goal);
  MovingObstacle person;
  person.path.positions_m = {Vec2(0.0, 0.0)};
  const CycleResult c = rh.cycle(0.0, start, VecX::Zero(8), CycleWorld{field, nullptr, {person}});
  ASSERT_EQ(c.action, CycleAction::kReplanned) << c.message;
  EXPECT_EQ(c.solves, 3);  // the straight line, left, right (no previous plan)
  EXPECT_GE(c.chosen_candidate, 1) << "the straight line through the person was adopted";
  VecX q;
  double max_offset = 0.0;
  for (double t = 0.0; t <= rh.trajectory().time(rh.trajectory().size() - 1); t += 0.1) {
    rh.trajectory().at(t, &q);
    max_offset = std::max(max_offset, std::abs(q[1]));
  }
  EXPECT_GT(max_offset, 0.5);
}

}  // namespace
}  // namespace rhap::planning
