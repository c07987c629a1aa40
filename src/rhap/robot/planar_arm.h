#pragma once
// An n-link planar arm of revolute joints about z: a DH arm with a_i = link_lengths_m[i],
// α = d = 0, so link k's frame sits at the end of link k and
//   tip_k(q) = b + Σ_{i≤k} L_i (cos φ_i, sin φ_i, 0),   φ_i = q_0 + … + q_i.
// Workspace is 2-D: every sphere lies in the z = 0 plane (J has a zero z row).
#include "rhap/robot/dh.h"

namespace rhap::robot {

struct PlanarArmParams {
  std::vector<double> link_lengths_m = {0.5, 0.5, 0.5};  // one entry per link (> 0)
  int spheres_per_link = 5;       // spheres evenly along each link, the last at its tip (≥ 1)
  double sphere_radius_m = 0.05;  // radius of every body sphere (≥ 0)
  Vec2 base_xy_m = Vec2::Zero();  // position of joint 0 in `map`
  JointLimits limits;             // empty vectors: unbounded positions and velocities
  std::string name = "planar_arm";

  // The base position (Vec2) and the limits (VecX) are left out: the visitor has no vector kinds.
  template <class V>
  void visit(V& v) {
    v.field("link_lengths_m", link_lengths_m, "one entry per link (> 0)");
    v.field("spheres_per_link", spheres_per_link,
            "spheres evenly along each link, last at its tip");
    v.field("sphere_radius_m", sphere_radius_m, "radius of every body sphere");
    v.field("name", name, "the robot's name");
  }
};

class PlanarArm final : public RobotModel {
 public:
  explicit PlanarArm(const PlanarArmParams& params = {});

  std::string name() const override { return params_.name; }
  int dof() const override { return arm_.dof(); }
  BaseType base_type() const override { return BaseType::kVector; }
  int workspace_dim() const override { return 2; }
  const std::vector<BodySphere>& spheres() const override { return spheres_; }
  const JointLimits& limits() const override { return limits_; }
  std::vector<std::string> joint_names() const override;
  void sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                      std::vector<Mat3X>* J_p_q = nullptr) const override;

  const PlanarArmParams& params() const { return params_; }
  const DhArm& arm() const { return arm_; }
  // Link frames F_0 … F_{n−1} in `map`; F_k's origin is the tip of link k.
  std::vector<Pose3> link_poses(const VecX& q) const;

 private:
  PlanarArmParams params_;
  DhArm arm_;
  Pose3 base_;
  std::vector<BodySphere> spheres_;
  JointLimits limits_;
};

// Preset: n links of 0.5 m, 5 spheres of radius 0.05 m per link (spaced 0.1 m, the last at the
// link's tip), base at the origin, joints unbounded — the link and sphere layout of GPMP2's
// simple 2-D arm examples.
PlanarArm planar_arm(int n_links = 3);

}  // namespace rhap::robot
