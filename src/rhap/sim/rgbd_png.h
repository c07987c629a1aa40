#pragma once
// PNG pictures of RGB-D frames, for looking at what the renderer or a camera produced: RGB, depth
// colour-mapped, and both side by side with the person labels tinted.
#include <string>

#include "rhap/perception/rgbd_frame.h"

namespace rhap::sim {

// PNG output (for looking at frames). Throw rhap::Error when the image is empty or the file
// cannot be written.
void write_rgb_png(const std::string& path, const perception::RgbImage& rgb);
// Depth colour-mapped (turbo, near = blue … far = red) over [min_m, max_m]; no return = black.
void write_depth_png(const std::string& path, const perception::DepthImage& depth_m,
                     double min_m = 0.5, double max_m = 8.0);
// RGB | depth side by side, a depth colour scale in metres below; with `labels`, person pixels of
// the RGB half are tinted by instance.
void write_rgbd_png(const std::string& path, const perception::RgbdFrame& frame, double min_m = 0.5,
                    double max_m = 8.0, bool labels = false);

}  // namespace rhap::sim
