#include "rhap/sim/rgbd_png.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rhap/core/error.h"
#include "rhap/io/heatmap.h"

namespace rhap::sim {

namespace {

// A well-mixed 64-bit hash of an instance label (splitmix64's finaliser): its low three bytes
// are the tint.
uint64_t label_colour_hash(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

cv::Mat bgr_of(const perception::RgbImage& rgb) {
  cv::Mat m(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat depth_bgr(const perception::DepthImage& depth, double lo, double hi) {
  cv::Mat g(depth.height, depth.width, CV_8UC1);
  cv::Mat invalid(depth.height, depth.width, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      if (!(std::isfinite(z) && z > 0)) {
        invalid.at<uint8_t>(v, u) = 255;
        g.at<uint8_t>(v, u) = 0;
        continue;
      }
      g.at<uint8_t>(v, u) =
          static_cast<uint8_t>(std::clamp((z - lo) / (hi - lo), 0.0, 1.0) * 255.0 + 0.5);
    }
  cv::Mat colour;
  cv::applyColorMap(g, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), invalid);
  return colour;
}

}  // namespace

void write_rgb_png(const std::string& path, const perception::RgbImage& rgb) {
  check(!rgb.empty(), path, "the RGB image is empty");
  io::write_png(path, bgr_of(rgb));
}

void write_depth_png(const std::string& path, const perception::DepthImage& depth_m, double min_m,
                     double max_m) {
  check(!depth_m.empty(), path, "the depth image is empty");
  check(std::isfinite(min_m) && std::isfinite(max_m) && max_m > min_m, path,
        "the depth range must be finite with max_m > min_m");
  io::write_png(path, depth_bgr(depth_m, min_m, max_m));
}

void write_rgbd_png(const std::string& path, const perception::RgbdFrame& frame, double min_m,
                    double max_m, bool labels) {
  check(!frame.rgb.empty() && frame.depth_m.same_size(frame.rgb.width, frame.rgb.height), path,
        "the frame needs RGB and depth images of the same size");
  check(std::isfinite(min_m) && std::isfinite(max_m) && max_m > min_m, path,
        "the depth range must be finite with max_m > min_m");
  cv::Mat left = bgr_of(frame.rgb);
  if (labels && frame.truth_instances.same_size(frame.rgb.width, frame.rgb.height)) {
    for (int v = 0; v < left.rows; ++v)
      for (int u = 0; u < left.cols; ++u) {
        const uint16_t l = frame.truth_instances.at(u, v);
        if (l == 0) continue;
        const uint64_t h = label_colour_hash(l);
        cv::Vec3b& p = left.at<cv::Vec3b>(v, u);
        for (int c = 0; c < 3; ++c)
          p[c] = static_cast<uint8_t>(0.5 * p[c] + 0.5 * static_cast<double>((h >> (8 * c)) & 255));
      }
  }
  cv::Mat both;
  cv::hconcat(left, depth_bgr(frame.depth_m, min_m, max_m), both);
  io::write_png(path, both);
}

}  // namespace rhap::sim
