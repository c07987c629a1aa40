#include "rhap/perception/depth_cloud.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::perception {

DepthCloudParams DepthCloudParams::original_release() {
  DepthCloudParams p;
  p.min_range_m = 0.8;
  p.max_range_m = 15.0;
  return p;
}

void DepthCloudParams::validate(const std::string& where) const {
  check_non_negative(min_range_m, where, "min_range_m");
  check_positive(max_range_m, where, "max_range_m");
  check(max_range_m > min_range_m, where,
        "max_range_m = " + format_number(max_range_m) +
            " must exceed min_range_m = " + format_number(min_range_m));
  check(stride_px >= 1, where,
        "stride_px = " + std::to_string(stride_px) + " must be >= 1 (1 = every pixel)");
  check(std::isfinite(floor_height_m), where, "floor_height_m must be finite");
}

void depth_to_cloud(const DepthImage& depth_m, const PinholeIntrinsics& K,
                    const Isometry3& map_T_camera, const DepthCloudParams& params,
                    DepthCloud* out) {
  const std::string where = "depth_to_cloud";
  check(out != nullptr, where, "output cloud pointer is null");
  K.validate(where + ": intrinsics");
  params.validate(where + ": params");
  check(depth_m.same_size(K.width, K.height) &&
            depth_m.data.size() == static_cast<size_t>(K.width) * K.height,
        where,
        "depth image is " + std::to_string(depth_m.width) + "×" + std::to_string(depth_m.height) +
            " but the intrinsics say " + std::to_string(K.width) + "×" + std::to_string(K.height));
  check(map_T_camera.matrix().allFinite(), where, "map_T_camera must be finite");

  out->obstacle_m.clear();
  out->clear_m.clear();
  out->report = DepthCloudReport{};
  DepthCloudReport& rep = out->report;
  const Eigen::Matrix3d R = map_T_camera.linear();
  const Vec3 o = map_T_camera.translation();
  out->origin_m = o;
  const double min2 = params.min_range_m * params.min_range_m;
  const double max2 = params.max_range_m * params.max_range_m;
  const int s = params.stride_px;
  for (int v = 0; v < K.height; v += s) {
    // Ray direction per unit depth: R·((u + ½ − cx)/fx, (v + ½ − cy)/fy, 1).
    const double yn = (v + 0.5 - K.cy) / K.fy;
    const Vec3 row_dir = R * Vec3(0.0, yn, 1.0);
    const Vec3 col_dir = R.col(0) / K.fx;
    for (int u = 0; u < K.width; u += s) {
      ++rep.pixels;
      const float z = depth_m.at(u, v);
      if (std::isnan(z) || z == 0.0f) {
        ++rep.no_return;
        continue;
      }
      if (!(z > 0.0f) || !std::isfinite(z)) {
        throw Error(where + ": depth at pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                    ") is " + format_number(z) +
                    " m; allowed: a finite depth >= 0 m, or NaN/0 for no return");
      }
      const Vec3 ray = (row_dir + (u + 0.5 - K.cx) * col_dir) * static_cast<double>(z);
      const double r2 = ray.squaredNorm();
      if (r2 < min2) {
        ++rep.too_near;
        continue;
      }
      if (r2 > max2) {
        ++rep.beyond_max;
        out->clear_m.push_back(o + ray * (params.max_range_m / std::sqrt(r2)));
        continue;
      }
      const Vec3 p = o + ray;
      if (p.z() < params.floor_height_m) {
        ++rep.floor;
        out->clear_m.push_back(p);
      } else {
        ++rep.obstacles;
        out->obstacle_m.push_back(p);
      }
    }
  }
}

DepthCloud depth_to_cloud(const DepthImage& depth_m, const PinholeIntrinsics& K,
                          const Isometry3& map_T_camera, const DepthCloudParams& params) {
  DepthCloud out;
  depth_to_cloud(depth_m, K, map_T_camera, params, &out);
  return out;
}

}  // namespace rhap::perception
