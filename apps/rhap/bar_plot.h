#pragma once
// Grouped bar charts as one PNG (OpenCV drawing): one panel per chart, side by side; groups along
// x (e.g. scenarios), one bar per series in each group (e.g. methods), a shared legend.
#include <string>
#include <vector>

namespace rhap::cli {

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> groups, series;
  std::vector<std::vector<double>> values;  // [series][group]; non-finite: no bar
};

// Writes the charts to `path` (PNG). Throws rhap::Error when it cannot be written.
void write_bar_charts(const std::string& path, const std::vector<BarChart>& charts);

}  // namespace rhap::cli
