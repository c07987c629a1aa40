#pragma once
// Small PNG line charts (OpenCV drawing): one or more panels side by side, each with axes, ticks,
// a title and one polyline with markers per series, and a shared legend.
#include <string>
#include <vector>

namespace rhap::cli {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // same length; non-finite points are skipped (never joined)
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
};

// Writes the panels to `path` (PNG). Throws rhap::Error when it cannot be written.
void write_line_plot(const std::string& path, const std::vector<PlotPanel>& panels);

}  // namespace rhap::cli
