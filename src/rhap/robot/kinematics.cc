#include "rhap/robot/kinematics.h"

#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::robot {

Pose3 rot_x(double angle_rad) {
  Pose3 T = Pose3::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, Vec3::UnitX()).toRotationMatrix();
  return T;
}

Pose3 rot_z(double angle_rad) {
  Pose3 T = Pose3::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, Vec3::UnitZ()).toRotationMatrix();
  return T;
}

Pose3 translation(const Vec3& t_m) {
  Pose3 T = Pose3::Identity();
  T.translation() = t_m;
  return T;
}

Pose3 planar_base_pose(double x_m, double y_m, double yaw_rad) {
  Pose3 T = rot_z(yaw_rad);
  T.translation() = Vec3(x_m, y_m, 0.0);
  return T;
}

void check_configuration(const VecX& q, int dof, const std::string& who) {
  if (q.size() != dof) {
    throw Error(who + ": configuration has " + std::to_string(q.size()) + " entries, expected " +
                std::to_string(dof));
  }
  for (int i = 0; i < dof; ++i) {
    if (!std::isfinite(q[i])) {
      throw Error(who + ": configuration entry " + std::to_string(i) + " is not finite");
    }
  }
}

JointLimits unbounded_limits(int dof) {
  const double inf = std::numeric_limits<double>::infinity();
  return JointLimits{VecX::Constant(dof, -inf), VecX::Constant(dof, inf), VecX::Constant(dof, inf)};
}

JointLimits complete_limits(JointLimits limits, int dof, const std::string& who) {
  const JointLimits open = unbounded_limits(dof);
  if (limits.lower.size() == 0) limits.lower = open.lower;
  if (limits.upper.size() == 0) limits.upper = open.upper;
  if (limits.velocity_max.size() == 0) limits.velocity_max = open.velocity_max;
  check(
      limits.lower.size() == dof && limits.upper.size() == dof && limits.velocity_max.size() == dof,
      who, "joint limits need " + std::to_string(dof) + " entries each (or none)");
  for (int i = 0; i < dof; ++i) {
    check(!std::isnan(limits.lower[i]) && !std::isnan(limits.upper[i]) &&
              limits.lower[i] <= limits.upper[i],
          who, "joint " + std::to_string(i) + " needs lower <= upper (no NaN)");
    check(limits.velocity_max[i] > 0.0, who,
          "joint " + std::to_string(i) + " needs velocity_max > 0 (+inf when unbounded)");
  }
  return limits;
}

}  // namespace rhap::robot
