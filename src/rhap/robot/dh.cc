#include "rhap/robot/dh.h"

#include <cassert>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::robot {

Pose3 dh_transform(const DhRow& row, double theta_rad) {
  const double th = theta_rad + row.theta_bias_rad;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = std::cos(row.alpha_rad), sa = std::sin(row.alpha_rad);
  Pose3 T = Pose3::Identity();
  // Rz(θ)·Tz(d)·Tx(a)·Rx(α) multiplied out.
  T.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  T.translation() << row.a_m * ct, row.a_m * st, row.d_m;
  return T;
}

DhArm::DhArm(std::vector<DhRow> rows) : rows_(std::move(rows)) {
  for (size_t i = 0; i < rows_.size(); ++i) {
    const DhRow& r = rows_[i];
    check(std::isfinite(r.a_m) && std::isfinite(r.alpha_rad) && std::isfinite(r.d_m) &&
              std::isfinite(r.theta_bias_rad),
          "DhArm", "row " + std::to_string(i) + " has a non-finite entry");
    cos_alpha_.push_back(std::cos(r.alpha_rad));
    sin_alpha_.push_back(std::sin(r.alpha_rad));
  }
}

Pose3 DhArm::transform(size_t i, double theta_rad) const {
  const DhRow& row = rows_[i];
  const double th = theta_rad + row.theta_bias_rad;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = cos_alpha_[i], sa = sin_alpha_[i];
  Pose3 T = Pose3::Identity();
  T.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  T.translation() << row.a_m * ct, row.a_m * st, row.d_m;
  return T;
}

void DhArm::link_poses(const VecX& theta, const Pose3& base, std::vector<Pose3>* frames) const {
  assert(theta.size() == dof());
  frames->resize(rows_.size());
  Pose3 F = base;
  for (size_t i = 0; i < rows_.size(); ++i) {
    F = F * transform(i, theta[i]);
    (*frames)[i] = F;
  }
}

void DhArm::point_jacobian(const Pose3& base, const std::vector<Pose3>& frames, int k,
                           const Vec3& p, Eigen::Ref<Mat3X> J_p_theta) const {
  assert(J_p_theta.cols() == dof() && k >= 0 && k < dof() && frames.size() == rows_.size());
  J_p_theta.setZero();
  for (int i = 0; i <= k; ++i) {
    const Pose3& prev = i == 0 ? base : frames[i - 1];
    const Vec3 z = prev.linear().col(2);
    J_p_theta.col(i) = z.cross(p - prev.translation());
  }
}

}  // namespace rhap::robot
