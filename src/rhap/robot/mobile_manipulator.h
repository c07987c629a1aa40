#pragma once
// A mobile manipulator (GPMP2 Pose2MobileVetLinArm): q = [x, y, θ | lift | arm θ_0 … θ_{n−1}].
//   link 0 (base)  F_0 = P(x, y, θ) = Pose3((x, y, 0), Rz(θ))
//   link 1 (torso) F_1 = Tz(±lift) · F_0 · base_T_torso         (− when reverse_lift)
//   links 2 … n+1  F_{k+2} = F_1 · torso_T_arm · T_0 ⋯ T_k   (the DH arm of dh.h)
// so ∂p/∂(x, y) = e_x, e_y; ∂p/∂θ = e_z × (p − (x, y, 0)); ∂p/∂lift = ±e_z (links ≥ 1); arm
// columns as in DhArm. Without a lift (has_lift = false) q = [x, y, θ | arm] and F_1 has no Tz.
#include "rhap/robot/dh.h"

namespace rhap::robot {

struct MobileManipulatorParams {
  std::string name = "mobile_manipulator";
  std::vector<DhRow> arm;                  // the DH arm mounted on the torso
  Pose3 base_T_torso = Pose3::Identity();  // torso frame in the base frame at lift 0
  Pose3 torso_T_arm = Pose3::Identity();   // DH arm base frame in the torso frame
  bool has_lift = true;                    // a vertical prismatic lift is q[3]
  bool reverse_lift = false;               // true: the lift moves along −z
  std::vector<BodySphere> spheres;         // link 0 base, 1 torso, 2 + k arm link k
  JointLimits limits;                      // empty vectors: unbounded
  std::vector<std::string> joint_names;    // empty: x, y, theta, lift, arm0, …

  // The kinematics (DH rows, torso and arm poses, body spheres), the limits and the joint names
  // are left out: structured values (rows, Pose3, VecX, name lists) the visitor has no kind for.
  template <class V>
  void visit(V& v) {
    v.field("name", name, "the robot's name");
    v.field("has_lift", has_lift, "a vertical prismatic lift is q[3]");
    v.field("reverse_lift", reverse_lift, "true: the lift moves along −z");
  }
};

class MobileManipulator final : public RobotModel {
 public:
  // Throws rhap::Error on a sphere with an unknown link or negative radius, or bad limits.
  explicit MobileManipulator(const MobileManipulatorParams& params);

  std::string name() const override { return params_.name; }
  int dof() const override { return dof_; }
  BaseType base_type() const override { return BaseType::kPlanarSE2; }
  int workspace_dim() const override { return 3; }
  const std::vector<BodySphere>& spheres() const override { return params_.spheres; }
  const JointLimits& limits() const override { return params_.limits; }
  std::vector<std::string> joint_names() const override { return params_.joint_names; }
  void sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                      std::vector<Mat3X>* J_p_q = nullptr) const override;
  // Jacobians only of the spheres the visitor selects (one forward-kinematics pass).
  void sphere_centres_visit(const VecX& q, std::vector<Vec3>* centres, std::vector<Mat3X>* J_p_q,
                            SphereVisitor* visitor) const override;

  const MobileManipulatorParams& params() const { return params_; }
  int num_links() const { return 2 + arm_.dof(); }
  // Frames F_0 … F_{num_links−1} in `map` at q.
  std::vector<Pose3> link_poses(const VecX& q) const;

 private:
  void frames(const VecX& q, Pose3* arm_base, std::vector<Pose3>* all) const;
  // Centres, and the Jacobian of each sphere for which want(s, p_s) is true.
  template <typename Want>
  void centres_impl(const VecX& q, std::vector<Vec3>* centres, std::vector<Mat3X>* J_p_q,
                    Want&& want) const;

  MobileManipulatorParams params_;
  DhArm arm_;
  int dof_ = 0;
  int arm_offset_ = 0;  // index of θ_0 in q
};

// The Toyota HSR of the authors' release (GenerateHSRArm): 8 DoF
//   q = [x_m, y_m, θ_rad, arm_lift_m, arm_flex, arm_roll, wrist_flex, wrist_roll]
// with the lift as q[3] and a 4-row DH arm [arm_flex, arm_roll, wrist_flex, wrist_roll]:
//   α = [−1.57, 1.57, −1.57, 0], a = [0, 0.005, 0, 0], d = [0, 0.345, 0, 0], θ bias 0;
//   base_T_torso = Tz(0.34), torso_T_arm = ((0.141, 0.078, 0), Rx(1.57)), reverse_lift false.
// Links: 0 base, 1 torso (after the lift), 2 arm_flex, 3 arm_roll, 4 wrist_flex, 5 wrist_roll;
// 22 body spheres (8 base, 4 torso incl. head, 3 + 2 + 0 + 5 arm).
// Velocity limits [0.17, 0.17, 0.5, 0.1, 0.3, 1.0, 1.0, 1.0]. Position limits are the real HSR's
// (lift [0, 0.69] m, flex [−2.62, 0], roll [−2.09, 3.84], wrist flex [−1.92, 1.22], wrist roll
// [−1.92, 3.67] rad; base unbounded); the original planner did NOT enforce position limits (its
// joint-limit factor was off, and its setters swapped lower/upper), only velocity limits.
MobileManipulator hsr();

// Named arm configurations [lift, flex, roll, wrist_flex, wrist_roll] (SetHSRConf.cpp).
VecX hsr_neutral_arm();  // (0, 0, 0, −1.57, 0)
VecX hsr_go_arm();       // (0, 0, −1.57, −1.57, 0): the arm goal for base tasks
// The full 8-DoF q from a base pose and a 5-entry arm configuration.
VecX hsr_q(double x_m, double y_m, double yaw_rad, const VecX& arm);

}  // namespace rhap::robot
