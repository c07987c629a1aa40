#pragma once
// Depth image → rays in `map`. Pixel (u, v) with depth z (metres along the optical axis) gives the
// point p_c = z·((u + ½ − cx)/fx, (v + ½ − cy)/fy, 1) in the optical frame and p = map_T_camera·p_c
// in the map; its ray runs from the camera centre o = map_T_camera·0 to p, with range r = ‖p − o‖.
// A ray with r in [min, max] ends in an obstacle point unless p_z < floor height (then it only
// clears free space up to p); a ray with r > max clears up to o + max·(p − o)/r and ends nowhere.
// Every pixel visited lands in exactly one bucket of the report: nothing is dropped silently.
#include <vector>

#include "rhap/core/types.h"
#include "rhap/perception/camera.h"
#include "rhap/perception/image.h"

namespace rhap::perception {

struct DepthCloudParams {
  // Ranges are Euclidean ray lengths from the camera centre, not optical-axis depths. The
  // defaults suit an indoor Xtion-like structured-light camera: rated from 0.8 m (nearer returns
  // are unreliable or absent), and beyond ~4 m its depth step (≈ 2.85e-3·z² m) exceeds one 5 cm
  // voxel. The original release clips rays to 0.8–15 m: DepthCloudParams::original_release().
  double min_range_m = 0.8;      // returns nearer than this are dropped (no clearing either)
  double max_range_m = 4.0;      // returns beyond this clear free space up to this range only
  int stride_px = 1;             // use every stride-th pixel in u and v (1 = every pixel)
  double floor_height_m = 0.05;  // points below this map z are floor: they clear, never occupy

  template <class V>
  void visit(V& v) {
    v.field("min_range_m", min_range_m, "returns nearer than this are dropped");
    v.field("max_range_m", max_range_m, "returns beyond clear free space up to this only");
    v.field("stride_px", stride_px, "every stride-th pixel in u and v");
    v.field("floor_height_m", floor_height_m, "points below this z are floor: clear only");
  }

  static DepthCloudParams original_release();  // 0.8–15 m, floor 0.05 m, every pixel
  // Throws rhap::Error naming the field: ranges non-finite, min < 0, max <= min, stride < 1,
  // floor height non-finite.
  void validate(const std::string& where = "depth cloud params") const;
};

// Where every visited pixel went (the counts add up to `pixels`).
struct DepthCloudReport {
  int64_t pixels = 0;      // pixels visited (after the stride)
  int64_t obstacles = 0;   // obstacle points (rays with a hit)
  int64_t floor = 0;       // points below the floor height: clearing rays without a hit
  int64_t beyond_max = 0;  // returns beyond max range: clearing rays cut at max range
  int64_t no_return = 0;   // NaN or 0 depth (includes person pixels masked to NaN): nothing
  int64_t too_near = 0;    // returns nearer than min range: nothing
};

// The rays of one depth image. Rays in `obstacle_m` end in an occupied point; rays in `clear_m`
// only clear free space up to their end (floor points and max-range cuts).
struct DepthCloud {
  Vec3 origin_m = Vec3::Zero();  // camera centre in the map
  std::vector<Vec3> obstacle_m;  // end points that are obstacles
  std::vector<Vec3> clear_m;     // ends of rays that only clear
  DepthCloudReport report;
};

// Builds the rays into *out (its buffers are reused). Throws rhap::Error when the intrinsics are
// invalid, the depth image is not the intrinsics' size, map_T_camera is not finite, or a depth
// value is negative or infinite (allowed: ≥ 0 m, NaN or 0 = no return).
void depth_to_cloud(const DepthImage& depth_m, const PinholeIntrinsics& K,
                    const Isometry3& map_T_camera, const DepthCloudParams& params, DepthCloud* out);
DepthCloud depth_to_cloud(const DepthImage& depth_m, const PinholeIntrinsics& K,
                          const Isometry3& map_T_camera, const DepthCloudParams& params = {});

}  // namespace rhap::perception
