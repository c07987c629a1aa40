#include "bar_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "rhap/io/heatmap.h"

namespace rhap::cli {
namespace {

const cv::Scalar kBarColours[] = {{127, 127, 127}, {14, 127, 255}, {180, 119, 31},
                                  {44, 160, 44},   {40, 39, 214},  {189, 103, 148}};

void draw_chart(cv::Mat& img, const cv::Rect& area, const BarChart& c) {
  const int left = 60, right = 15, top = 40, bottom = 110;
  const cv::Rect box(area.x + left, area.y + top, area.width - left - right,
                     area.height - top - bottom);
  double y1 = 1.0;
  for (const auto& s : c.values)
    for (double v : s)
      if (std::isfinite(v)) y1 = std::max(y1, v);
  y1 *= 1.1;
  const cv::Scalar ink(40, 40, 40), grid(225, 225, 225);
  const auto py = [&](double y) {
    return box.y + box.height - static_cast<int>(y / y1 * box.height);
  };
  const double raw = y1 / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = std::max(1.0, (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : 5) * mag);
  for (double t = 0; t <= y1 + 1e-9; t += step) {
    cv::line(img, {box.x, py(t)}, {box.x + box.width, py(t)}, grid, 1);
    char b[32];
    std::snprintf(b, sizeof b, "%g", t);
    cv::putText(img, b, {box.x - 30, py(t) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
                cv::LINE_AA);
  }
  const size_t G = c.groups.size(), S = c.series.size();
  const double group_w = static_cast<double>(box.width) / std::max<size_t>(G, 1);
  const double bar_w = 0.8 * group_w / std::max<size_t>(S, 1);
  for (size_t g = 0; g < G; ++g) {
    const int gx = box.x + static_cast<int>(g * group_w);
    for (size_t s = 0; s < S && s < c.values.size(); ++s) {
      const double v = g < c.values[s].size() ? c.values[s][g] : NAN;
      if (!std::isfinite(v)) continue;
      const int x0 = gx + static_cast<int>(0.1 * group_w + s * bar_w);
      const int x1 = static_cast<int>(x0 + bar_w) - 2;
      const cv::Scalar col = kBarColours[s % 6];
      if (v > 0) cv::rectangle(img, {x0, py(v)}, {x1, py(0)}, col, cv::FILLED);
      // Zero bars stay visible as a thin line.
      cv::line(img, {x0, py(0)}, {x1, py(0)}, col, 2);
    }
    // The group's name, written downwards at 45° is not available: split at '_' over lines.
    std::string name = c.groups[g];
    int line = 0;
    for (size_t start = 0; start < name.size();) {
      size_t end = name.find('_', start);
      if (end == std::string::npos) end = name.size();
      cv::putText(img, name.substr(start, end - start),
                  {gx + 4, box.y + box.height + 16 + 14 * line++}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  ink, 1, cv::LINE_AA);
      start = end + 1;
    }
  }
  cv::rectangle(img, box, ink, 1);
  cv::putText(img, c.title, {area.x + left, area.y + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1,
              cv::LINE_AA);
  cv::putText(img, c.y_label, {area.x + 5, box.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
              cv::LINE_AA);
  // Legend under the groups.
  int lx = box.x;
  for (size_t s = 0; s < S; ++s) {
    const int ly = area.y + area.height - 18;
    cv::rectangle(img, {lx, ly - 10}, {lx + 12, ly + 2}, kBarColours[s % 6], cv::FILLED);
    cv::putText(img, c.series[s], {lx + 16, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1,
                cv::LINE_AA);
    lx += 30 + 9 * static_cast<int>(c.series[s].size());
  }
}

}  // namespace

void write_bar_charts(const std::string& path, const std::vector<BarChart>& charts) {
  const int w = 560, h = 380;
  cv::Mat img(h, w * std::max<int>(1, static_cast<int>(charts.size())), CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < charts.size(); ++i)
    draw_chart(img, cv::Rect(static_cast<int>(i) * w, 0, w, h), charts[i]);
  io::write_png(path, img);
}

}  // namespace rhap::cli
