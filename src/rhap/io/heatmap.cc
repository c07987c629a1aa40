#include "rhap/io/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "rhap/core/error.h"

namespace rhap::io {

cv::Point HeatmapCanvas::world_to_pixel(const Vec2& p_m) const {
  const Vec2 c = geometry.continuous_index(p_m);  // voxel-centre units
  const double col = (c.x() + 0.5) * scale_px;
  const double row = (static_cast<double>(geometry.size.y()) - 0.5 - c.y()) * scale_px;
  return cv::Point(map_left_px + static_cast<int>(std::lround(col)),
                   map_top_px + static_cast<int>(std::lround(row)));
}

double HeatmapCanvas::pixels_per_metre() const { return scale_px / geometry.voxel_size_m.x(); }

namespace {

cv::Vec3b turbo(double u) {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
    cv::Mat colours;
    cv::applyColorMap(ramp, colours, cv::COLORMAP_TURBO);
    return colours;
  }();
  const int i = std::clamp(static_cast<int>(std::lround(u * 255.0)), 0, 255);
  return lut.at<cv::Vec3b>(0, i);
}

std::string metres_label(double v, const std::string& unit = "m") {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.2g %s", v, unit.c_str());
  return buf;
}

}  // namespace

HeatmapCanvas render_distance_heatmap(const grid::Grid<float, 2>& sdf_m,
                                      const HeatmapOptions& options) {
  check(!sdf_m.empty(), "render_distance_heatmap", "the field is empty");
  const grid::GridGeometry2& g = sdf_m.geometry();
  double top = options.max_distance_m;
  if (top <= 0.0) {
    for (float v : sdf_m.values()) {
      if (std::isfinite(v)) top = std::max(top, static_cast<double>(v));
    }
    if (top <= 0.0) top = 1.0;
  }
  HeatmapCanvas canvas;
  canvas.geometry = g;
  const int nx = static_cast<int>(g.size.x()), ny = static_cast<int>(g.size.y());
  canvas.scale_px = std::max(1, (options.min_map_width_px + nx - 1) / nx);
  const int s = canvas.scale_px;
  const int margin = 12, bar_w = 18, legend_w = options.counts ? 130 : 90;
  const int title_h = options.title.empty() ? 0 : 28;
  canvas.map_left_px = margin;
  canvas.map_top_px = margin + title_h;
  const int map_w = nx * s, map_h = ny * s;
  const int width = margin + map_w + margin + bar_w + legend_w;
  const int height = canvas.map_top_px + map_h + 40;
  canvas.image = cv::Mat(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  // Cells.
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const float d = sdf_m.at(Vec2i(x, y));
      cv::Vec3b colour;
      const bool none = options.counts && !(d > 0.0f);
      if (none) {
        colour = cv::Vec3b(235, 235, 235);
      } else if (!std::isfinite(d)) {
        colour = d > 0 ? turbo(1.0) : cv::Vec3b(40, 40, 40);
      } else if (d <= 0.0f) {
        colour = cv::Vec3b(40, 40, 40);
      } else {
        colour = turbo(d / top);
        if (options.contour_step_m > 0.0 && !options.counts) {
          // A contour where the cell and its left/lower neighbour lie on different bands.
          const auto band = [&](float v) { return std::floor(v / options.contour_step_m); };
          const float l = x > 0 ? sdf_m.at(Vec2i(x - 1, y)) : d;
          const float b = y > 0 ? sdf_m.at(Vec2i(x, y - 1)) : d;
          if ((l > 0 && band(l) != band(d)) || (b > 0 && band(b) != band(d))) {
            colour = cv::Vec3b(colour[0] * 0.55, colour[1] * 0.55, colour[2] * 0.55);
          }
        }
      }
      const int row = canvas.map_top_px + (ny - 1 - y) * s;
      const int col = canvas.map_left_px + x * s;
      canvas.image(cv::Rect(col, row, s, s)).setTo(cv::Scalar(colour[0], colour[1], colour[2]));
    }
  }
  cv::rectangle(canvas.image,
                cv::Rect(canvas.map_left_px - 1, canvas.map_top_px - 1, map_w + 2, map_h + 2),
                cv::Scalar(0, 0, 0));

  // Colour bar with ticks.
  const int bar_x = canvas.map_left_px + map_w + margin;
  for (int r = 0; r < map_h; ++r) {
    const cv::Vec3b c = turbo(1.0 - static_cast<double>(r) / std::max(1, map_h - 1));
    cv::line(canvas.image, cv::Point(bar_x, canvas.map_top_px + r),
             cv::Point(bar_x + bar_w - 1, canvas.map_top_px + r), cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(canvas.image, cv::Rect(bar_x, canvas.map_top_px, bar_w, map_h),
                cv::Scalar(0, 0, 0));
  for (int i = 0; i <= 4; ++i) {
    const double v = top * i / 4.0;
    const int r = canvas.map_top_px + static_cast<int>(std::lround((1.0 - i / 4.0) * (map_h - 1)));
    cv::line(canvas.image, cv::Point(bar_x + bar_w, r), cv::Point(bar_x + bar_w + 4, r),
             cv::Scalar(0, 0, 0));
    cv::putText(canvas.image, metres_label(v, options.unit), cv::Point(bar_x + bar_w + 7, r + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(canvas.image, options.counts ? "none" : "obstacle",
              cv::Point(bar_x, canvas.map_top_px + map_h + 16), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(40, 40, 40), 1, cv::LINE_AA);

  // 1 m scale bar under the map (shorter when the map is narrower than 2 m).
  double bar_m = 1.0;
  while (bar_m * canvas.pixels_per_metre() > map_w / 2.0 && bar_m > 0.01) bar_m /= 2.0;
  const int bar_px = static_cast<int>(std::lround(bar_m * canvas.pixels_per_metre()));
  const int y0 = canvas.map_top_px + map_h + 20;
  cv::line(canvas.image, cv::Point(canvas.map_left_px, y0),
           cv::Point(canvas.map_left_px + bar_px, y0), cv::Scalar(0, 0, 0), 3);
  cv::putText(canvas.image, metres_label(bar_m), cv::Point(canvas.map_left_px + bar_px + 6, y0 + 5),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!options.title.empty()) {
    cv::putText(canvas.image, options.title, cv::Point(margin, margin + 16),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return canvas;
}

}  // namespace rhap::io
