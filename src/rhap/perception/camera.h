#pragma once
// Pinhole camera (no distortion) in the REP-103 optical frame: z forward along the optical axis,
// x right, y down. A point p_c = (x, y, z), z > 0, projects to the pixel centre coordinates
//   u = fx·x/z + cx,  v = fy·y/z + cy,
// and a depth z at pixel (u, v) back-projects to p_c = z·((u − cx)/fx, (v − cy)/fy, 1). Pixel
// (i, j) covers [i, i + 1) × [j, j + 1), so its centre is at (i + 0.5, j + 0.5).
// Extrinsics are map_T_camera (camera optical frame → map): a fixed camera, or the HSR head
// camera computed from the robot's configuration.
#include <Eigen/Geometry>
#include <string>

#include "rhap/core/types.h"

namespace rhap::perception {

using Isometry3 = Eigen::Isometry3d;

struct PinholeIntrinsics {
  int width = 640;    // pixels
  int height = 480;   // pixels
  double fx = 554.3;  // focal lengths in pixels (defaults: 60° horizontal field of view)
  double fy = 554.3;
  double cx = 320.0;  // principal point in pixels
  double cy = 240.0;
  // Throws rhap::Error naming the field: size ≤ 0, focal length ≤ 0 or non-finite values.
  void validate(const std::string& where = "camera intrinsics") const;
  double horizontal_fov_rad() const;
  double vertical_fov_rad() const;
};

// ASUS Xtion Pro Live-like (the HSR head camera) at 640×480: 58° × 45° field of view.
PinholeIntrinsics xtion_640x480();
// Intel RealSense D435-like colour-aligned depth at 640×480: 69° × 42° field of view.
PinholeIntrinsics realsense_640x480();

// Rotation from the optical frame to the REP-103 body frame of the camera (x forward, y left,
// z up): x_body = z_opt, y_body = −x_opt, z_body = −y_opt.
Eigen::Matrix3d body_R_optical();

// A camera at position_m in the map, looking along yaw (about z) and pitched down by
// tilt_down_rad (positive = looking down), roll 0. Returns map_T_camera(optical).
Isometry3 camera_pose_looking(const Vec3& position_m, double yaw_rad, double tilt_down_rad);

// A camera at position_m looking at target_m (the image's "up" is the map's +z).
// Throws rhap::Error if target is at the camera or straight above/below it.
Isometry3 camera_pose_look_at(const Vec3& position_m, const Vec3& target_m);

// Where the HSR's head RGB-D camera sits for a robot configuration q = [x, y, θ, lift, …] (the
// 8-DoF planner coordinates): on the head, 0.12 m in front of the torso axis and
// 0.98 m + lift above the floor (the head rides on the lift in rhap's model), looking along θ + pan
// and tilted down by tilt_down_rad. Throws rhap::Error for a q with fewer than 4 entries.
struct HeadCamera {
  double forward_m = 0.12;     // camera ahead of the base centre
  double height_m = 0.98;      // camera height at lift 0
  double pan_rad = 0.0;        // head pan (left positive)
  double tilt_down_rad = 0.1;  // head tilt, looking down (people at ≥ 2.5 m fully in view)

  template <class V>
  void visit(V& v) {
    v.field("forward_m", forward_m, "camera ahead of the base centre");
    v.field("height_m", height_m, "camera height at lift 0");
    v.field("pan_rad", pan_rad, "head pan (left positive)");
    v.field("tilt_down_rad", tilt_down_rad, "head tilt, looking down");
  }
};
Isometry3 hsr_head_camera_pose(const VecX& q, const HeadCamera& head = {});

// Projection of a point in the camera's optical frame; false when z ≤ 0.
bool project(const PinholeIntrinsics& K, const Vec3& p_camera_m, Vec2* uv_px);
// Back-projection of pixel coordinates (u, v) with depth z (metres along the optical axis).
Vec3 back_project(const PinholeIntrinsics& K, double u_px, double v_px, double z_m);

}  // namespace rhap::perception
