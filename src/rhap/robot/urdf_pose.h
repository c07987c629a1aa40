#pragma once
// A urdfdom pose (translation + unit quaternion, w x y z) as an isometry, shared by the URDF robot
// and the sphere fitter. Internal to the robot module: include only from .cc files that already
// depend on urdfdom.
#include <urdf_model/pose.h>

#include <Eigen/Geometry>

#include "rhap/robot/urdf_robot.h"

namespace rhap::robot::detail {

inline Pose3 to_pose(const urdf::Pose& pose) {
  Pose3 T = Pose3::Identity();
  const urdf::Rotation& r = pose.rotation;
  T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  T.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

}  // namespace rhap::robot::detail
