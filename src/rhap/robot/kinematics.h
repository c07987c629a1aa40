#pragma once
// Small rigid-body helpers shared by the robot models. A frame is an Eigen::Isometry3d that maps
// coordinates in the frame to `map`. The position Jacobian of a point p fixed in a frame moved by
//   a revolute joint (unit axis ω through o):  ∂p/∂q = ω × (p − o);
//   a prismatic joint (unit axis u):           ∂p/∂q = u.
#include <Eigen/Geometry>
#include <string>

#include "rhap/core/types.h"
#include "rhap/robot/robot_model.h"

namespace rhap::robot {

using Pose3 = Eigen::Isometry3d;

// Rotation about x / z by angle_rad, and a pure translation.
Pose3 rot_x(double angle_rad);
Pose3 rot_z(double angle_rad);
Pose3 translation(const Vec3& t_m);

// The pose (x_m, y_m, 0) with yaw θ about z: GPMP2's Pose2 → Pose3 lift of a planar base.
Pose3 planar_base_pose(double x_m, double y_m, double yaw_rad);

// Throws rhap::Error("<who>: ...") unless q has `dof` entries, all finite.
void check_configuration(const VecX& q, int dof, const std::string& who);

// Limits of `dof` joints: all unbounded (±inf positions, +inf velocities).
JointLimits unbounded_limits(int dof);

// Throws rhap::Error naming `who` unless the limits have `dof` entries each, lower ≤ upper,
// no NaN, and velocity_max > 0. Empty vectors are replaced by unbounded ones first.
JointLimits complete_limits(JointLimits limits, int dof, const std::string& who);

}  // namespace rhap::robot
