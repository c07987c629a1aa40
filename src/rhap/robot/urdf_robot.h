#pragma once
// Any robot from a URDF kinematic tree plus a YAML list of body spheres per link. Each link's
// frame is F_child = F_parent · O_joint · M(v) with O the joint origin (xyz, rpy) and
//   revolute/continuous: M = Rot(axis, v), ∂p/∂v = ω × (p − o);  prismatic: M = Trans(axis·v),
//   ∂p/∂v = u;  fixed: M = I   (ω, u, o: the joint axis and origin in `map`).
// A joint's value is v = q[i] for an active joint, m·q[i] + c for a mimic of one, and 0 (c)
// otherwise. The root link sits at the identity, or on a planar SE(2) base (x, y, θ) = q[0..2].
//
// Sphere YAML (every key is checked; unknown keys are errors):
//   name: my_robot              # optional, default the URDF robot name
//   workspace_dim: 3            # optional, 2 or 3 (2: spheres must stay in the z = 0 plane;
//                               #  checked at two configurations when loading)
//   base:                       # optional, default a fixed root at the map origin
//     type: planar              # planar (SE(2) base under the root link) | fixed
//     joint_names: [x, y, theta]        # optional, planar only
//     velocity_max: [0.17, 0.17, 0.5]   # optional, planar only; default unbounded
//   joints: [j1, j2]            # optional: the active joints in q order; default every
//                               #  revolute/continuous/prismatic non-mimic joint, depth first
//                               #  from the root, siblings by joint name
//   spheres:                    # required (may be empty)
//     - {link: link_name, centre: [x, y, z], radius: r}   # centre in the link frame, metres
// Or, told apart by its top-level key, cuRobo's collision-sphere format (the optional keys above
// may stand beside it):
//   collision_spheres:
//     link_name:
//       - {center: [x, y, z], radius: r}                   # centre in the link frame, metres
// Limits come from the URDF <limit> tags (continuous joints: unbounded; velocity 0 or missing:
// unbounded).
#include <memory>

#include "rhap/robot/kinematics.h"

namespace rhap::robot {

class UrdfRobot final : public RobotModel {
 public:
  // Reads both files. Throws rhap::Error naming the file and the problem.
  static UrdfRobot load(const std::string& urdf_path, const std::string& spheres_yaml_path);
  // The same from in-memory text; `urdf_where` / `yaml_where` name the sources in errors.
  static UrdfRobot parse(const std::string& urdf_xml, const std::string& spheres_yaml,
                         const std::string& urdf_where = "<urdf string>",
                         const std::string& yaml_where = "<yaml string>");

  std::string name() const override { return name_; }
  int dof() const override { return dof_; }
  BaseType base_type() const override { return base_type_; }
  int workspace_dim() const override { return workspace_dim_; }
  const std::vector<BodySphere>& spheres() const override { return spheres_; }
  const JointLimits& limits() const override { return limits_; }
  std::vector<std::string> joint_names() const override { return joint_names_; }
  void sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                      std::vector<Mat3X>* J_p_q = nullptr) const override;

  // Links in depth-first order from the root (BodySphere::link indexes this list).
  const std::vector<std::string>& link_names() const { return link_names_; }
  // Index of a link by name, or −1.
  int link_index(const std::string& name) const;
  // Link frames in `map` at q, in link_names() order.
  std::vector<Pose3> link_poses(const VecX& q) const;

  enum class JointKind { kRoot, kFixed, kRevolute, kPrismatic };
  struct Link {
    int parent = -1;                    // parent link index (−1 for the root)
    JointKind kind = JointKind::kRoot;  // the joint from the parent
    Pose3 origin = Pose3::Identity();   // joint frame in the parent link frame
    Vec3 axis = Vec3::UnitZ();          // unit joint axis in the joint frame
    int q_index = -1;                   // driving coordinate, or −1 (held at offset)
    double multiplier = 1.0;            // v = multiplier·q[q_index] + offset
    double offset = 0.0;
    std::vector<int> chain;  // this link and its ancestors, link first
  };

 private:
  UrdfRobot() = default;
  void frames(const VecX& q, std::vector<Pose3>* link_frames,
              std::vector<Pose3>* joint_frames) const;

  std::string name_;
  int dof_ = 0;
  BaseType base_type_ = BaseType::kVector;
  int workspace_dim_ = 3;
  int base_dof_ = 0;  // 3 with a planar base, else 0
  std::vector<BodySphere> spheres_;
  JointLimits limits_;
  std::vector<std::string> joint_names_;
  std::vector<std::string> link_names_;
  std::vector<Link> links_;
};

}  // namespace rhap::robot
