#include "rhap/robot/mobile_manipulator.h"

#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::robot {

MobileManipulator::MobileManipulator(const MobileManipulatorParams& params)
    : params_(params), arm_(params.arm) {
  const std::string who = "MobileManipulator " + params_.name;
  arm_offset_ = params_.has_lift ? 4 : 3;
  dof_ = arm_offset_ + arm_.dof();
  check(params_.base_T_torso.matrix().allFinite() && params_.torso_T_arm.matrix().allFinite(), who,
        "base_T_torso and torso_T_arm must be finite");
  for (size_t s = 0; s < params_.spheres.size(); ++s) {
    const BodySphere& b = params_.spheres[s];
    check(b.link >= 0 && b.link < num_links(), who,
          "sphere " + std::to_string(s) + " has link " + std::to_string(b.link) +
              "; links are 0 (base), 1 (torso), 2.." + std::to_string(num_links() - 1) + " (arm)");
    check(b.centre_m.allFinite() && std::isfinite(b.radius_m) && b.radius_m >= 0.0, who,
          "sphere " + std::to_string(s) + " needs a finite centre and a radius >= 0");
  }
  params_.limits = complete_limits(params_.limits, dof_, who);
  if (params_.joint_names.empty()) {
    params_.joint_names = {"x", "y", "theta"};
    if (params_.has_lift) params_.joint_names.push_back("lift");
    for (int i = 0; i < arm_.dof(); ++i) params_.joint_names.push_back("arm" + std::to_string(i));
  }
  check(static_cast<int>(params_.joint_names.size()) == dof_, who,
        "joint_names needs " + std::to_string(dof_) + " entries (or none)");
}

void MobileManipulator::frames(const VecX& q, Pose3* arm_base, std::vector<Pose3>* all) const {
  const Pose3 base = planar_base_pose(q[0], q[1], q[2]);
  Pose3 torso = base * params_.base_T_torso;
  if (params_.has_lift) {
    torso.translation().z() += params_.reverse_lift ? -q[3] : q[3];
  }
  *arm_base = torso * params_.torso_T_arm;
  thread_local std::vector<Pose3> arm_frames;  // scratch reused across calls (no allocation)
  arm_.link_poses(q.segment(arm_offset_, arm_.dof()), *arm_base, &arm_frames);
  all->resize(num_links());
  (*all)[0] = base;
  (*all)[1] = torso;
  for (int k = 0; k < arm_.dof(); ++k) (*all)[2 + k] = arm_frames[k];
}

std::vector<Pose3> MobileManipulator::link_poses(const VecX& q) const {
  check_configuration(q, dof_, params_.name);
  Pose3 arm_base;
  std::vector<Pose3> all;
  frames(q, &arm_base, &all);
  return all;
}

void MobileManipulator::sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                                       std::vector<Mat3X>* J_p_q) const {
  centres_impl(q, centres, J_p_q, [](int, const Vec3&) { return true; });
}

void MobileManipulator::sphere_centres_visit(const VecX& q, std::vector<Vec3>* centres,
                                             std::vector<Mat3X>* J_p_q,
                                             SphereVisitor* visitor) const {
  centres_impl(q, centres, J_p_q, [visitor](int s, const Vec3& p) { return visitor->visit(s, p); });
}

template <typename Want>
void MobileManipulator::centres_impl(const VecX& q, std::vector<Vec3>* centres,
                                     std::vector<Mat3X>* J_p_q, Want&& want) const {
  check_configuration(q, dof_, params_.name);
  Pose3 arm_base;
  // Scratch reused across calls (this runs for every obstacle factor in every LM iteration).
  thread_local std::vector<Pose3> all, arm_frames;
  frames(q, &arm_base, &all);
  arm_frames.assign(all.begin() + 2, all.end());
  const auto& spheres = params_.spheres;
  centres->resize(spheres.size());
  if (J_p_q) J_p_q->resize(spheres.size());
  for (size_t s = 0; s < spheres.size(); ++s) {
    const BodySphere& b = spheres[s];
    const Vec3 p = all[b.link] * b.centre_m;
    (*centres)[s] = p;
    if (!want(static_cast<int>(s), p) || !J_p_q) continue;
    Mat3X& J = (*J_p_q)[s];
    J.setZero(3, dof_);
    J(0, 0) = 1.0;
    J(1, 1) = 1.0;
    J.col(2) = Vec3(-(p.y() - q[1]), p.x() - q[0], 0.0);  // e_z × (p − (x, y, 0))
    if (b.link >= 1 && params_.has_lift) J(2, 3) = params_.reverse_lift ? -1.0 : 1.0;
    if (b.link >= 2) {
      arm_.point_jacobian(arm_base, arm_frames, b.link - 2, p,
                          J.middleCols(arm_offset_, arm_.dof()));
    }
  }
}

MobileManipulator hsr() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  MobileManipulatorParams p;
  p.name = "hsr";
  p.arm = {DhRow{0.0, -1.57, 0.0, 0.0}, DhRow{0.005, 1.57, 0.345, 0.0}, DhRow{0.0, -1.57, 0.0, 0.0},
           DhRow{0.0, 0.0, 0.0, 0.0}};
  p.base_T_torso = translation(Vec3(0.0, 0.0, 0.34));
  p.torso_T_arm = translation(Vec3(0.141, 0.078, 0.0)) * rot_x(1.57);
  p.has_lift = true;
  p.reverse_lift = false;
  p.spheres = {
      // link 0: base
      {0, Vec3(0.14, 0.0, 0.13), 0.22},
      {0, Vec3(-0.14, 0.0, 0.13), 0.22},
      {0, Vec3(0.0, 0.14, 0.13), 0.22},
      {0, Vec3(0.0, -0.14, 0.13), 0.22},
      {0, Vec3(-0.07, 0.07, 0.35), 0.27},
      {0, Vec3(-0.07, -0.07, 0.35), 0.27},
      {0, Vec3(-0.07, 0.07, 0.62), 0.27},
      {0, Vec3(-0.07, -0.07, 0.62), 0.27},
      // link 1: torso (moves with the lift), head
      {1, Vec3(0.0, 0.0, 0.1), 0.11},
      {1, Vec3(0.0, 0.0, 0.2), 0.11},
      {1, Vec3(0.0, 0.0, 0.3), 0.11},
      {1, Vec3(-0.04, 0.0, 0.53), 0.27},
      // link 2: arm_flex
      {2, Vec3(0.0, 0.0, 0.0), 0.11},
      {2, Vec3(0.0, 0.0, 0.12), 0.11},
      {2, Vec3(0.0, 0.0, 0.22), 0.11},
      // link 3: arm_roll
      {3, Vec3(0.01, 0.0, 0.0), 0.10},
      {3, Vec3(0.01, -0.07, 0.0), 0.10},
      // link 4: wrist_flex — none; link 5: wrist_roll / gripper
      {5, Vec3(-0.01, 0.0, 0.10), 0.09},
      {5, Vec3(0.0, 0.04, 0.15), 0.04},
      {5, Vec3(0.0, -0.04, 0.15), 0.04},
      {5, Vec3(0.0, 0.04, 0.19), 0.04},
      {5, Vec3(0.0, -0.04, 0.19), 0.04},
  };
  VecX lo(8), hi(8), vmax(8);
  lo << -kInf, -kInf, -kInf, 0.0, -2.62, -2.09, -1.92, -1.92;
  hi << kInf, kInf, kInf, 0.69, 0.0, 3.84, 1.22, 3.67;
  vmax << 0.17, 0.17, 0.5, 0.1, 0.3, 1.0, 1.0, 1.0;
  p.limits = JointLimits{lo, hi, vmax};
  p.joint_names = {"odom_x",         "odom_y",         "odom_t",           "arm_lift_joint",
                   "arm_flex_joint", "arm_roll_joint", "wrist_flex_joint", "wrist_roll_joint"};
  return MobileManipulator(p);
}

VecX hsr_neutral_arm() { return (VecX(5) << 0.0, 0.0, 0.0, -1.57, 0.0).finished(); }

VecX hsr_go_arm() { return (VecX(5) << 0.0, 0.0, -1.57, -1.57, 0.0).finished(); }

VecX hsr_q(double x_m, double y_m, double yaw_rad, const VecX& arm) {
  check(arm.size() == 5, "hsr_q",
        "arm needs 5 entries [lift, flex, roll, wrist_flex, wrist_roll], got " +
            std::to_string(arm.size()));
  VecX q(8);
  q << x_m, y_m, yaw_rad, arm;
  return q;
}

}  // namespace rhap::robot
