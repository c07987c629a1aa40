#pragma once
// PNG pictures of 2-D distance fields: free space coloured by distance (turbo colour map, 0 m to
// max_distance_m), obstacles (d <= 0) dark, iso-distance contours, a colour bar with metres and a
// 1 m scale bar. +y points up in the image. Overlays (paths, people, goals) draw on the canvas
// through world_to_pixel().
#include <opencv2/core.hpp>
#include <string>

#include "rhap/grid/grid.h"
#include "rhap/io/image_codec.h"  // write_png

namespace rhap::io {

struct HeatmapOptions {
  double max_distance_m = 0.0;  // colour-scale top; 0 = the largest finite distance in the field
  int min_map_width_px = 640;   // each cell is scaled up by an integer factor to at least this
  double contour_step_m = 0.5;  // iso-distance lines every this many metres; 0 = none
  std::string title;            // drawn at the top when not empty
  // Counts instead of distances (e.g. goal-discovery visits): cells <= 0 are drawn light grey as
  // "none" instead of dark as "obstacle", and the colour bar is labelled with `unit`.
  bool counts = false;
  std::string unit = "m";  // colour-bar unit
};

// The picture and the mapping from world coordinates to its pixels.
struct HeatmapCanvas {
  cv::Mat image;  // BGR, 8-bit
  grid::GridGeometry2 geometry;
  int scale_px = 1;     // pixels per cell
  int map_left_px = 0;  // pixel column of the map's left edge
  int map_top_px = 0;   // pixel row of the map's top edge (the largest y)

  cv::Point world_to_pixel(const Vec2& p_m) const;
  // Pixels per metre along x (cells are drawn square even when voxel sizes differ).
  double pixels_per_metre() const;
};

HeatmapCanvas render_distance_heatmap(const grid::Grid<float, 2>& sdf_m,
                                      const HeatmapOptions& options = {});

// Writes a PNG; throws rhap::Error naming the path if OpenCV cannot write it.

}  // namespace rhap::io
