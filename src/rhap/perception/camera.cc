#include "rhap/perception/camera.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::perception {

void PinholeIntrinsics::validate(const std::string& where) const {
  check(width > 0 && height > 0, where,
        "image size " + std::to_string(width) + "×" + std::to_string(height) + " must be positive");
  check_positive(fx, where, "fx");
  check_positive(fy, where, "fy");
  check(std::isfinite(cx) && std::isfinite(cy), where, "principal point must be finite");
}

double PinholeIntrinsics::horizontal_fov_rad() const { return 2.0 * std::atan(0.5 * width / fx); }
double PinholeIntrinsics::vertical_fov_rad() const { return 2.0 * std::atan(0.5 * height / fy); }

namespace {
PinholeIntrinsics with_fov(double hfov_deg, double vfov_deg) {
  PinholeIntrinsics K;
  K.fx = 0.5 * K.width / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  K.fy = 0.5 * K.height / std::tan(0.5 * vfov_deg * M_PI / 180.0);
  return K;
}
}  // namespace

PinholeIntrinsics xtion_640x480() { return with_fov(58.0, 45.0); }
PinholeIntrinsics realsense_640x480() { return with_fov(69.0, 42.0); }

Eigen::Matrix3d body_R_optical() {
  Eigen::Matrix3d R;
  // Columns: the optical x, y, z axes expressed in the body frame.
  R << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return R;
}

Isometry3 camera_pose_looking(const Vec3& position_m, double yaw_rad, double tilt_down_rad) {
  check(position_m.allFinite() && std::isfinite(yaw_rad) && std::isfinite(tilt_down_rad),
        "camera_pose_looking", "position, yaw and tilt must be finite");
  const Eigen::Matrix3d map_R_body = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(tilt_down_rad, Eigen::Vector3d::UnitY()))
                                         .toRotationMatrix();
  Isometry3 T = Isometry3::Identity();
  T.linear() = map_R_body * body_R_optical();
  T.translation() = position_m;
  return T;
}

Isometry3 camera_pose_look_at(const Vec3& position_m, const Vec3& target_m) {
  const Vec3 d = target_m - position_m;
  check(d.allFinite() && d.head<2>().norm() > 1e-9, "camera_pose_look_at",
        "the target must differ from the camera position and not lie straight above or below it");
  const double yaw = std::atan2(d.y(), d.x());
  const double tilt = std::atan2(-d.z(), d.head<2>().norm());
  return camera_pose_looking(position_m, yaw, tilt);
}

Isometry3 hsr_head_camera_pose(const VecX& q, const HeadCamera& head) {
  check(q.size() >= 4 && q.head(4).allFinite(), "hsr_head_camera_pose",
        "q must hold at least [x, y, θ, lift] and be finite (got " + std::to_string(q.size()) +
            " entries)");
  const double yaw = q[2];
  const Vec3 p(q[0] + head.forward_m * std::cos(yaw), q[1] + head.forward_m * std::sin(yaw),
               head.height_m + q[3]);
  return camera_pose_looking(p, yaw + head.pan_rad, head.tilt_down_rad);
}

bool project(const PinholeIntrinsics& K, const Vec3& p, Vec2* uv) {
  if (!(p.z() > 0.0)) return false;
  *uv = Vec2(K.fx * p.x() / p.z() + K.cx, K.fy * p.y() / p.z() + K.cy);
  return true;
}

Vec3 back_project(const PinholeIntrinsics& K, double u, double v, double z) {
  return Vec3(z * (u - K.cx) / K.fx, z * (v - K.cy) / K.fy, z);
}

}  // namespace rhap::perception
