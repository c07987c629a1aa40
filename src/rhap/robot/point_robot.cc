#include "rhap/robot/point_robot.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/robot/kinematics.h"

namespace rhap::robot {

PointRobot::PointRobot(const PointRobotParams& params) : dim_(params.dim) {
  check(dim_ == 2 || dim_ == 3, "PointRobot", "dim must be 2 or 3, got " + std::to_string(dim_));
  check(std::isfinite(params.radius_m) && params.radius_m >= 0.0, "PointRobot",
        "radius_m must be finite and >= 0");
  name_ = params.name.empty() ? (dim_ == 2 ? "point2d" : "point3d") : params.name;
  spheres_ = {BodySphere{0, Vec3::Zero(), params.radius_m}};
  limits_ = complete_limits(params.limits, dim_, "PointRobot " + name_);
}

std::vector<std::string> PointRobot::joint_names() const {
  if (dim_ == 2) return {"x", "y"};
  return {"x", "y", "z"};
}

void PointRobot::sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                                std::vector<Mat3X>* J_p_q) const {
  check_configuration(q, dim_, name_);
  centres->resize(1);
  (*centres)[0] = Vec3::Zero();
  (*centres)[0].head(dim_) = q;
  if (J_p_q) {
    J_p_q->resize(1);
    (*J_p_q)[0] = Mat3X::Zero(3, dim_);
    (*J_p_q)[0].topRows(dim_).setIdentity();
  }
}

}  // namespace rhap::robot
