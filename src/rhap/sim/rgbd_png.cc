#include "rhap/sim/rgbd_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// A strip under the depth half: the colour scale in metres (ticks every metre, the range's ends
// labelled) and a black swatch for pixels without a return.
cv::Mat depth_scale_strip(int width_px, int depth_left_px, int depth_width_px, double lo,
                          double hi) {
  const int h = 44, bar_top = 6, bar_h = 12;
  cv::Mat strip(h, width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  const int x0 = depth_left_px + 10, w = std::max(20, depth_width_px - 130);
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
  cv::Mat ramp_bgr;
  cv::applyColorMap(ramp, ramp_bgr, cv::COLORMAP_TURBO);
  for (int i = 0; i < w; ++i) {
    const cv::Vec3b c = ramp_bgr.at<cv::Vec3b>(0, std::clamp(i * 255 / std::max(1, w - 1), 0, 255));
    cv::line(strip, cv::Point(x0 + i, bar_top), cv::Point(x0 + i, bar_top + bar_h - 1),
             cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(strip, cv::Rect(x0, bar_top, w, bar_h), cv::Scalar(80, 80, 80), 1);
  const auto label = [&](double m, bool unit) {
    const int x = x0 + static_cast<int>(std::lround((m - lo) / (hi - lo) * (w - 1)));
    cv::line(strip, cv::Point(x, bar_top + bar_h), cv::Point(x, bar_top + bar_h + 4),
             cv::Scalar(30, 30, 30), 1);
    char b[32];
    std::snprintf(b, sizeof b, unit ? "%.3g m" : "%.3g", m);
    cv::putText(strip, b, cv::Point(x - 6, bar_top + bar_h + 18), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  };
  label(lo, false);
  for (double m = std::floor(lo) + 1; m < hi - 0.25 * (hi - lo) / 8; m += 1.0)
    if (m > lo + 0.25 * (hi - lo) / 8) label(m, false);
  label(hi, true);
  const int sx = x0 + w + 14;
  cv::rectangle(strip, cv::Rect(sx, bar_top, 14, bar_h), cv::Scalar(0, 0, 0), -1);
  cv::putText(strip, "no return", cv::Point(sx + 18, bar_top + bar_h - 1), cv::FONT_HERSHEY_SIMPLEX,
              0.4, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  cv::putText(strip, "depth", cv::Point(std::max(2, depth_left_px - 48), bar_top + bar_h - 1),
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  return strip;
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
  cv::Mat out;
  cv::vconcat(both, depth_scale_strip(both.cols, left.cols, both.cols - left.cols, min_m, max_m),
              out);
  io::write_png(path, out);
}

}  // namespace rhap::sim
