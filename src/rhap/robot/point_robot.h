#pragma once
// A point / disc robot (GPMP2 PointRobot): q = position, one body sphere of radius r centred at
//   2-D (dof 2, workspace 2): p(q) = (q0, q1, 0),   J = [I₂; 0]
//   3-D (dof 3, workspace 3): p(q) = (q0, q1, q2),  J = I₃
// The prediction module plans people as a 2-D point robot on the 2-D EDT.
#include "rhap/robot/robot_model.h"

namespace rhap::robot {

struct PointRobotParams {
  int dim = 2;            // 2 (planar) or 3; dof = workspace_dim = dim
  double radius_m = 0.3;  // radius of the single body sphere (≥ 0)
  JointLimits limits;     // empty vectors: unbounded positions and velocities
  std::string name = "";  // empty: "point2d" / "point3d"

  // The limits are left out: vectors of the robot's dof (VecX), which the visitor has no kind for.
  template <class V>
  void visit(V& v) {
    v.field("dim", dim, "2 (planar) or 3; dof = workspace dim = dim");
    v.field("radius_m", radius_m, "radius of the single body sphere");
    v.field("name", name, "empty: point2d / point3d");
  }
};

class PointRobot final : public RobotModel {
 public:
  explicit PointRobot(const PointRobotParams& params = {});
  PointRobot(int dim, double radius_m) : PointRobot(PointRobotParams{dim, radius_m, {}, ""}) {}

  std::string name() const override { return name_; }
  int dof() const override { return dim_; }
  BaseType base_type() const override { return BaseType::kVector; }
  int workspace_dim() const override { return dim_; }
  const std::vector<BodySphere>& spheres() const override { return spheres_; }
  const JointLimits& limits() const override { return limits_; }
  std::vector<std::string> joint_names() const override;
  void sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                      std::vector<Mat3X>* J_p_q = nullptr) const override;

 private:
  int dim_;
  std::string name_;
  std::vector<BodySphere> spheres_;
  JointLimits limits_;
};

}  // namespace rhap::robot
