#pragma once
// One aligned RGB-D observation: an RGB image and a depth image of the same size and intrinsics
// (depth registered to the colour camera), each with its time stamp, and the camera pose in `map`
// when it is known. Depth is metres along the optical axis; NaN or 0 means no return.
#include <optional>
#include <string>

#include "rhap/perception/camera.h"
#include "rhap/perception/image.h"

namespace rhap::perception {

struct RgbdFrame {
  double rgb_stamp_s = 0.0;
  double depth_stamp_s = 0.0;
  RgbImage rgb;
  DepthImage depth_m;
  PinholeIntrinsics intrinsics;
  std::optional<Isometry3> map_T_camera;  // unknown pose: positions and map updates refuse it
  // Renderer-only ground truth (sim/): instance labels per pixel, 0 = none, k = person id k + 1.
  // Empty for real frames; only the `truth` segmentation back-end reads it.
  LabelImage truth_instances;

  double stamp_s() const { return depth_stamp_s; }
};

struct FrameCheck {
  double max_stamp_skew_s = 0.02;  // |rgb − depth| stamps beyond this are not aligned
};

// Throws rhap::Error saying what is wrong: intrinsics invalid, RGB and depth of different sizes
// (or not the intrinsics' size), stamps further apart than max_stamp_skew_s, non-finite stamps,
// negative or infinite depth values, a truth label image of the wrong size.
void validate(const RgbdFrame& frame, const FrameCheck& check = {});

// Number of depth pixels with a return (finite and > 0).
int64_t valid_depth_pixels(const DepthImage& depth_m);

}  // namespace rhap::perception
