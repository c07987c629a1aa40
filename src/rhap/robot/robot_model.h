#pragma once
// A robot for planning: a configuration q ∈ R^dof and a set of body spheres, each fixed in one
// link frame. Forward kinematics gives every sphere centre in `map`, p_s(q) = T_link(s)(q)·c_s,
// with its Jacobian J_s = ∂p_s/∂q (3 × dof). Obstacle factors need nothing else.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::robot {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct BodySphere {
  int link = 0;                  // index of the link frame the sphere is fixed in
  Vec3 centre_m = Vec3::Zero();  // centre in that link frame
  double radius_m = 0.0;
};

// How the first coordinates of q are to be read. kPlanarSE2: q[0..2] = (x_m, y_m, yaw_rad) of a
// mobile base on SE(2) (the GP prior then uses the Lie-group form); kVector: plain joints.
enum class BaseType { kVector, kPlanarSE2 };

struct JointLimits {
  VecX lower;         // position lower bounds (−inf where unbounded)
  VecX upper;         // position upper bounds (+inf where unbounded)
  VecX velocity_max;  // |q̇| bounds (+inf where unbounded)
};

// Asked about each sphere centre p_s during forward kinematics (RobotModel::sphere_centres_visit):
// returns whether that sphere's Jacobian is wanted (e.g. only spheres inside a hinge band).
class SphereVisitor {
 public:
  virtual ~SphereVisitor() = default;
  virtual bool visit(int sphere, const Vec3& p_m) = 0;
};

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  virtual std::string name() const = 0;
  virtual int dof() const = 0;
  virtual BaseType base_type() const = 0;
  // 2 for robots that live in the plane (their spheres have z = 0 and are checked against 2-D
  // fields), 3 otherwise.
  virtual int workspace_dim() const = 0;
  virtual const std::vector<BodySphere>& spheres() const = 0;
  virtual const JointLimits& limits() const = 0;
  virtual std::vector<std::string> joint_names() const = 0;

  // Centres of all spheres in `map` at q (resized to spheres().size()); when J_p_q is given,
  // (*J_p_q)[s] = ∂p_s/∂q (3 × dof). Throws rhap::Error when q has the wrong size or is not finite.
  virtual void sphere_centres(const VecX& q, std::vector<Vec3>* centres,
                              std::vector<Mat3X>* J_p_q = nullptr) const = 0;

  // Centres as sphere_centres(), each passed to visitor->visit(s, p_s) in sphere order; only when
  // that returns true is (*J_p_q)[s] = ∂p_s/∂q computed (J_p_q is resized to spheres().size();
  // entries of unselected spheres are unspecified). The same centres and Jacobians as
  // sphere_centres(). This default computes every Jacobian; models override it to skip them.
  virtual void sphere_centres_visit(const VecX& q, std::vector<Vec3>* centres,
                                    std::vector<Mat3X>* J_p_q, SphereVisitor* visitor) const {
    sphere_centres(q, centres, J_p_q);
    for (size_t s = 0; s < centres->size(); ++s) visitor->visit(static_cast<int>(s), (*centres)[s]);
  }
};

}  // namespace rhap::robot
