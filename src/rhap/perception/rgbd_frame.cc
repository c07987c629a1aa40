#include "rhap/perception/rgbd_frame.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::perception {

namespace {
std::string size_text(int w, int h) { return std::to_string(w) + "×" + std::to_string(h); }
}  // namespace

void validate(const RgbdFrame& f, const FrameCheck& c) {
  const std::string where = "RGB-D frame at t = " + format_number(f.depth_stamp_s) + " s";
  f.intrinsics.validate(where + ": intrinsics");
  check(std::isfinite(f.rgb_stamp_s) && std::isfinite(f.depth_stamp_s), where,
        "time stamps must be finite");
  check(std::abs(f.rgb_stamp_s - f.depth_stamp_s) <= c.max_stamp_skew_s, where,
        "RGB (" + format_number(f.rgb_stamp_s) + " s) and depth (" +
            format_number(f.depth_stamp_s) + " s) are " +
            format_number(std::abs(f.rgb_stamp_s - f.depth_stamp_s)) + " s apart; at most " +
            format_number(c.max_stamp_skew_s) + " s is allowed");
  const int W = f.intrinsics.width, H = f.intrinsics.height;
  check(f.depth_m.same_size(W, H) && f.depth_m.data.size() == size_t(W) * H, where,
        "depth image is " + size_text(f.depth_m.width, f.depth_m.height) +
            " but the intrinsics say " + size_text(W, H));
  check(f.rgb.same_size(W, H) && f.rgb.data.size() == size_t(W) * H * 3, where,
        "RGB image is " + size_text(f.rgb.width, f.rgb.height) + " but depth is " +
            size_text(W, H) + " (they must be aligned, the same size)");
  if (!f.truth_instances.empty())
    check(f.truth_instances.same_size(W, H), where,
          "truth label image is " + size_text(f.truth_instances.width, f.truth_instances.height) +
              ", the frame " + size_text(W, H));
  for (size_t i = 0; i < f.depth_m.data.size(); ++i) {
    const float d = f.depth_m.data[i];
    if (std::isnan(d) || (d >= 0.0f && std::isfinite(d))) continue;
    check(false, where,
          "depth at pixel (" + std::to_string(i % W) + ", " + std::to_string(i / W) + ") is " +
              format_number(d) + " m; allowed: ≥ 0 m, or NaN/0 for no return");
  }
  if (f.map_T_camera)
    check(f.map_T_camera->matrix().allFinite(), where, "camera pose must be finite");
}

int64_t valid_depth_pixels(const DepthImage& depth) {
  int64_t n = 0;
  for (float d : depth.data) n += (std::isfinite(d) && d > 0.0f);
  return n;
}

}  // namespace rhap::perception
