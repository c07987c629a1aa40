#pragma once
// Dense check of a trajectory: at t = t_from, t_from + Δt/m, … and the last state (q(t), q̇(t) by
// GP interpolation, trajectory.h), every sphere's clearance d(p_s(q(t)), t) − r_s against a timed
// field and every joint's |q̇_j(t)| / v_max,j. The planner checks its result with it from the
// start, the receding horizon its current trajectory from the present on.
#include <cmath>

#include "rhap/distance/field.h"
#include "rhap/planning/trajectory.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

// Dense check of a trajectory against the field and the robot's velocity limits.
struct TrajectoryCheck {
  bool collision_free = true;
  double min_clearance_m = INFINITY;  // min over checked states and spheres of d − r
  double first_collision_time_s = NAN;
  double max_velocity_ratio = 0.0;  // max over checked states and joints of |q̇| / limit
  int checked_states = 0;
  // Above 1 + this, the velocity limit counts as exceeded: the limit hinges act at the support
  // states, and between them the GP's interpolated velocity may overshoot by about a percent
  // (1.007 for the HSR's table reach with 40 states, docs/planning.md).
  static constexpr double kVelocityTolerance = 0.02;
  bool within_velocity_limits() const { return max_velocity_ratio <= 1.0 + kVelocityTolerance; }
};

template <int D>
TrajectoryCheck dense_check(const robot::RobotModel& robot, const distance::TimedField<D>& field,
                            const Trajectory& trajectory, int per_interval, double from_s,
                            bool stop_at_collision = false);

}  // namespace rhap::planning
