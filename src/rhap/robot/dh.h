#pragma once
// A serial arm of revolute joints in standard Denavit–Hartenberg form (GPMP2 Arm):
//   T_i(θ_i) = Rz(θ_i + θbias_i) · Tz(d_i) · Tx(a_i) · Rx(α_i),   F_k = B · T_0 · T_1 ⋯ T_k
// where B is the arm's base frame in `map`. Joint i turns about the z axis of F_{i−1} (F_{−1} = B),
// so a point p fixed in link k has ∂p/∂θ_i = z_{i−1} × (p − o_{i−1}) for i ≤ k and 0 for i > k.
#include <vector>

#include "rhap/robot/kinematics.h"

namespace rhap::robot {

struct DhRow {
  double a_m = 0.0;             // link length: translation along the new x axis
  double alpha_rad = 0.0;       // link twist: rotation about the new x axis
  double d_m = 0.0;             // link offset: translation along the old z axis
  double theta_bias_rad = 0.0;  // added to the joint angle before Rz
};

// T_i for one row at joint angle theta_rad.
Pose3 dh_transform(const DhRow& row, double theta_rad);

class DhArm {
 public:
  DhArm() = default;
  // Throws rhap::Error when a row has a non-finite entry.
  explicit DhArm(std::vector<DhRow> rows);

  int dof() const { return static_cast<int>(rows_.size()); }
  const std::vector<DhRow>& rows() const { return rows_; }

  // Link frames F_0 … F_{n−1} in `map` for joint angles theta (size dof, not checked here) and
  // base frame B.
  void link_poses(const VecX& theta, const Pose3& base, std::vector<Pose3>* frames) const;

  // ∂p/∂θ (3 × dof) of the point p (in `map`) fixed in link k, given B and the frames from
  // link_poses. Columns i > k are zero.
  void point_jacobian(const Pose3& base, const std::vector<Pose3>& frames, int k, const Vec3& p,
                      Eigen::Ref<Mat3X> J_p_theta) const;

 private:
  // T_i(θ) of row i with the constant cos α_i, sin α_i computed once (the same values as
  // dh_transform()).
  Pose3 transform(size_t i, double theta_rad) const;

  std::vector<DhRow> rows_;
  std::vector<double> cos_alpha_, sin_alpha_;
};

}  // namespace rhap::robot
