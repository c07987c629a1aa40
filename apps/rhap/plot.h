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

// Top-down pictures of predictions: per panel, grey obstacle points, polylines in world metres
// (x right, y up; equal scale), labelled markers (e.g. goals with their posteriors), a title.
struct ScenePolyline {
  std::string name;  // legend entry (the first panel's names are shown)
  std::vector<std::pair<double, double>> points_m;
  int colour = 0;  // index into the palette
  bool dashed = false;
};
struct SceneMarker {
  double x_m = 0, y_m = 0;
  std::string label;
};
struct ScenePanel {
  std::string title;
  std::vector<std::pair<double, double>> obstacles_m;  // drawn as small grey dots
  std::vector<ScenePolyline> lines;
  std::vector<SceneMarker> markers;
};
// Panels in a grid of `columns`, each showing the box around its lines and markers (plus 1 m).
void write_scene_plot(const std::string& path, const std::vector<ScenePanel>& panels,
                      int columns = 3);

}  // namespace rhap::cli
