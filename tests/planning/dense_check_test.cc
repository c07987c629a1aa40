// The dense check: clearance, first collision and velocity ratio of a straight trajectory that
// crosses a wall, from the start and from later on, against the analytic answer.
#include "rhap/planning/dense_check.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/robot/point_robot.h"

namespace rhap::planning {
namespace {

// Occupied for x > 3 (a wall face at x = 3).
class Wall final : public distance::DistanceField<2> {
 public:
  double distance(const Vec2& p, Vec2* J) const override {
    if (J) *J = Vec2(-1.0, 0.0);
    return 3.0 - p.x();
  }
};

TEST(DenseCheck, FindsTheFirstCollisionAndTheVelocityRatio) {
  robot::PointRobot point(2, 0.5);  // limits: unbounded velocity unless set
  const distance::StaticTimedField<2> field(std::make_shared<Wall>());
  // x from 0 to 4 m in 4 s at 1 m/s: the disc (r 0.5) touches the wall at x = 2.5, t = 2.5 s.
  const Trajectory t = straight_line(Vec2(0, 0), Vec2(4, 0), 0.0, 4.0, 5, robot::BaseType::kVector,
                                     MatX::Identity(2, 2));
  const TrajectoryCheck c = dense_check<2>(point, field, t, 10, 0.0);
  EXPECT_FALSE(c.collision_free);
  EXPECT_NEAR(c.first_collision_time_s, 2.5, 0.1 + 1e-9);
  EXPECT_GE(c.first_collision_time_s, 2.5 - 1e-9);
  EXPECT_NEAR(c.min_clearance_m, 3.0 - 4.0 - 0.5, 1e-9);  // at the end
  EXPECT_EQ(c.checked_states, 41);
  EXPECT_DOUBLE_EQ(c.max_velocity_ratio, 0.0);  // no finite limit
  // Stopping at the first collision checks fewer states.
  const TrajectoryCheck s = dense_check<2>(point, field, t, 10, 0.0, true);
  EXPECT_FALSE(s.collision_free);
  EXPECT_LT(s.checked_states, c.checked_states);
  // Checked from t = 3.5 s on: still in collision, first at 3.5 s.
  const TrajectoryCheck late = dense_check<2>(point, field, t, 10, 3.5);
  EXPECT_NEAR(late.first_collision_time_s, 3.5, 1e-9);
  // A slower trajectory short of the wall is free, with its clearance at the end.
  const Trajectory short_t = straight_line(Vec2(0, 0), Vec2(2, 0), 0.0, 4.0, 5,
                                           robot::BaseType::kVector, MatX::Identity(2, 2));
  const TrajectoryCheck f = dense_check<2>(point, field, short_t, 10, 0.0);
  EXPECT_TRUE(f.collision_free);
  EXPECT_NEAR(f.min_clearance_m, 0.5, 1e-9);
  EXPECT_THROW(dense_check<2>(point, field, short_t, 0, 0.0), Error);
}

}  // namespace
}  // namespace rhap::planning
