#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "rhap/io/heatmap.h"

namespace rhap::cli {
namespace {

const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188},  {207, 190, 23}};

// Per-series line style, so that overlapping lines stay distinguishable: a dash pattern (on/off
// lengths in pixels; empty = solid), a marker shape, and a width that narrows with the index so a
// later series drawn over an earlier one leaves the earlier one's edges visible.
struct SeriesStyle {
  std::vector<double> dash;
  int marker = 0;  // 0 disc, 1 square, 2 triangle, 3 diamond, 4 plus, 5 cross
  int width = 2;
};
SeriesStyle style_of(size_t k) {
  static const std::vector<std::vector<double>> dashes = {{}, {12, 6}, {3, 5}, {12, 5, 3, 5}};
  SeriesStyle st;
  st.dash = dashes[k % dashes.size()];
  st.marker = static_cast<int>(k % 6);
  st.width = std::max(1, 4 - static_cast<int>(k) / 3);  // 4 4 4 3 3 3 2 2 2 1 …
  return st;
}

// A line with a dash pattern; `phase` carries the pattern's position from segment to segment.
void dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, const SeriesStyle& st,
                 double* phase) {
  if (st.dash.empty()) {
    cv::line(img, a, b, c, st.width, cv::LINE_AA);
    return;
  }
  double period = 0;
  for (double d : st.dash) period += d;
  const cv::Point2d d(b - a);
  const double len = std::hypot(d.x, d.y);
  double t = 0;
  while (t < len) {
    double pos = std::fmod(*phase + t, period);
    size_t i = 0;
    while (pos >= st.dash[i]) pos -= st.dash[i], i = (i + 1) % st.dash.size();
    const double run = std::min(st.dash[i] - pos, len - t);
    if (i % 2 == 0) {
      const cv::Point2d p = cv::Point2d(a) + d * (t / len),
                        q = cv::Point2d(a) + d * ((t + run) / len);
      cv::line(img, cv::Point(cvRound(p.x), cvRound(p.y)), cv::Point(cvRound(q.x), cvRound(q.y)), c,
               st.width, cv::LINE_AA);
    }
    t += std::max(run, 1e-3);
  }
  *phase = std::fmod(*phase + len, period);
}

void draw_marker(cv::Mat& img, cv::Point q, const cv::Scalar& c, int marker) {
  switch (marker) {
    case 0:
      cv::circle(img, q, 4, c, -1, cv::LINE_AA);
      break;
    case 1:
      cv::rectangle(img, q - cv::Point(4, 4), q + cv::Point(4, 4), c, 2, cv::LINE_AA);
      break;
    case 2:
      cv::drawMarker(img, q, c, cv::MARKER_TRIANGLE_UP, 11, 2, cv::LINE_AA);
      break;
    case 3:
      cv::drawMarker(img, q, c, cv::MARKER_DIAMOND, 11, 2, cv::LINE_AA);
      break;
    case 4:
      cv::drawMarker(img, q, c, cv::MARKER_CROSS, 11, 2, cv::LINE_AA);
      break;
    default:
      cv::drawMarker(img, q, c, cv::MARKER_TILTED_CROSS, 10, 2, cv::LINE_AA);
      break;
  }
}

std::string tick_label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// A "nice" tick step for a range (1, 2 or 5 × 10^k) giving about `n` ticks.
double nice_step(double range, int n) {
  const double raw = range / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

void draw_panel(cv::Mat& img, const cv::Rect& area, const PlotPanel& p) {
  const int left = 70, right = 15, top = 45, bottom = 50;
  const cv::Rect box(area.x + left, area.y + top, area.width - left - right,
                     area.height - top - bottom);
  double x0 = INFINITY, x1 = -INFINITY, y0 = 0.0, y1 = -INFINITY;
  for (const auto& s : p.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  x0 = std::min(x0, 0.0);
  y1 *= 1.08;
  const auto px = [&](double x, double y) {
    return cv::Point(box.x + static_cast<int>((x - x0) / (x1 - x0) * box.width),
                     box.y + box.height - static_cast<int>((y - y0) / (y1 - y0) * box.height));
  };
  const cv::Scalar ink(40, 40, 40), grid(225, 225, 225);
  const double xs = nice_step(x1 - x0, 6), ys = nice_step(y1 - y0, 6);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9; t += xs) {
    cv::line(img, px(t, y0), px(t, y1), grid, 1);
    const cv::Point q = px(t, y0);
    cv::putText(img, tick_label(t), q + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
                cv::LINE_AA);
  }
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys) {
    cv::line(img, px(x0, t), px(x1, t), grid, 1);
    cv::putText(img, tick_label(t), px(x0, t) + cv::Point(-45, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, box, ink, 1);
  int baseline = 0;
  const cv::Size title = cv::getTextSize(p.title, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline);
  cv::putText(img, p.title, cv::Point(box.x + (box.width - title.width) / 2, area.y + 18),
              cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
  cv::putText(img, p.x_label, cv::Point(box.x + box.width / 2 - 40, box.y + box.height + 40),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  cv::putText(img, p.y_label, cv::Point(area.x + 5, box.y - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink,
              1, cv::LINE_AA);
  for (size_t k = 0; k < p.series.size(); ++k) {
    const auto& s = p.series[k];
    const cv::Scalar c = kColours[k % std::size(kColours)];
    const SeriesStyle st = style_of(k);
    bool have = false;
    cv::Point prev;
    double phase = 0;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        have = false;
        continue;
      }
      const cv::Point q = px(s.x[i], s.y[i]);
      if (have) dashed_line(img, prev, q, c, st, &phase);
      prev = q;
      have = true;
    }
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        draw_marker(img, px(s.x[i], s.y[i]), c, st.marker);
  }
}

}  // namespace

void write_line_plot(const std::string& path, const std::vector<PlotPanel>& panels) {
  const int w = 460, h = 360, legend = 24;
  size_t names = 0;
  for (const auto& p : panels) names = std::max(names, p.series.size());
  const int legend_rows = static_cast<int>((names + 3) / 4);
  cv::Mat img(h + legend * legend_rows + 10,
              w * static_cast<int>(std::max<size_t>(1, panels.size())), CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < panels.size(); ++i)
    draw_panel(img, cv::Rect(static_cast<int>(i) * w, 0, w, h), panels[i]);
  if (!panels.empty()) {
    const auto& series = panels.front().series;
    for (size_t k = 0; k < series.size(); ++k) {
      const int col = static_cast<int>(k % 4), row = static_cast<int>(k / 4);
      const cv::Point at(70 + col * (img.cols - 80) / 4, h + 10 + row * legend);
      const cv::Scalar c = kColours[k % std::size(kColours)];
      const SeriesStyle st = style_of(k);
      double phase = 0;
      dashed_line(img, at, at + cv::Point(30, 0), c, st, &phase);
      draw_marker(img, at + cv::Point(15, 0), c, st.marker);
      cv::putText(img, series[k].name, at + cv::Point(36, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
  }
  io::write_png(path, img);
}

namespace {

void draw_scene(cv::Mat& img, const cv::Rect& area, const ScenePanel& p) {
  const int pad = 10, top = 28;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  const auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto& l : p.lines)
    for (const auto& [x, y] : l.points_m) grow(x, y);
  for (const auto& m : p.markers) grow(m.x_m, m.y_m);
  if (!std::isfinite(x0)) x0 = y0 = 0, x1 = y1 = 1;
  x0 -= 1, y0 -= 1, x1 += 1, y1 += 1;
  const cv::Rect box(area.x + pad, area.y + top, area.width - 2 * pad, area.height - top - pad);
  const double scale = std::min(box.width / (x1 - x0), box.height / (y1 - y0));
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const auto px = [&](double x, double y) {
    return cv::Point(box.x + box.width / 2 + static_cast<int>((x - cx) * scale),
                     box.y + box.height / 2 - static_cast<int>((y - cy) * scale));
  };
  const cv::Scalar ink(40, 40, 40);
  cv::rectangle(img, box, cv::Scalar(200, 200, 200), 1);
  for (const auto& [x, y] : p.obstacles_m) {
    const cv::Point q = px(x, y);
    if (box.contains(q)) cv::circle(img, q, 1, cv::Scalar(170, 170, 170), -1);
  }
  cv::putText(img, p.title, cv::Point(area.x + pad, area.y + 18), cv::FONT_HERSHEY_SIMPLEX, 0.42,
              ink, 1, cv::LINE_AA);
  for (const auto& m : p.markers) {
    const cv::Point q = px(m.x_m, m.y_m);
    cv::drawMarker(img, q, cv::Scalar(40, 40, 200), cv::MARKER_STAR, 12, 1, cv::LINE_AA);
    cv::putText(img, m.label, q + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.38,
                cv::Scalar(40, 40, 200), 1, cv::LINE_AA);
  }
  for (const auto& l : p.lines) {
    const cv::Scalar c = kColours[l.colour % std::size(kColours)];
    for (size_t i = 0; i < l.points_m.size(); ++i) {
      const cv::Point q = px(l.points_m[i].first, l.points_m[i].second);
      if (i > 0 && (!l.dashed || i % 2 == 1))
        cv::line(img, px(l.points_m[i - 1].first, l.points_m[i - 1].second), q, c, 2, cv::LINE_AA);
      cv::circle(img, q, 2, c, -1, cv::LINE_AA);
    }
  }
}

}  // namespace

void write_scene_plot(const std::string& path, const std::vector<ScenePanel>& panels, int columns) {
  const int w = 420, h = 420, legend = 30;
  columns =
      std::max(1, std::min<int>(columns, static_cast<int>(std::max<size_t>(1, panels.size()))));
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  cv::Mat img(std::max(1, rows) * h + legend, columns * w, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < panels.size(); ++i)
    draw_scene(img,
               cv::Rect(static_cast<int>(i % columns) * w, static_cast<int>(i / columns) * h, w, h),
               panels[i]);
  if (!panels.empty()) {
    int x = 10;
    for (const auto& l : panels.front().lines) {
      const cv::Point at(x, img.rows - 12);
      const cv::Scalar c = kColours[l.colour % std::size(kColours)];
      cv::line(img, at, at + cv::Point(22, 0), c, 2, cv::LINE_AA);
      cv::putText(img, l.name, at + cv::Point(28, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
      x += 40 + 9 * static_cast<int>(l.name.size());
    }
  }
  io::write_png(path, img);
}

}  // namespace rhap::cli
