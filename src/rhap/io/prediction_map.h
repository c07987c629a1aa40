#pragma once
// Obstacle maps for the predictors: a 2-D signed distance field in the world (dataset) frame with
// distance::Outside::kFree (nothing is assumed beyond the map's edge: people walk off it), from
//   (a) a ROS map_server YAML (occupied pixels; unknown ones free), or
//   (b) an obstacle image plus a pixel → world homography (ETH/UCY, as ATLAS reads them): a pixel
//   is
//       an obstacle when its value is ≥ half the image's maxval (ATLAS: value 1 of a 0/1 image),
//       its world point is H·[row, column, 1]ᵀ dehomogenised (ETH's order; column-first with
//       `column_first`), and the points are rasterised on a square grid of cell_m covering them
//       and the `cover` box (e.g. the tracks), grown by margin_m.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rhap/distance/grid_field.h"
#include "rhap/grid/grid.h"

namespace rhap::io {

struct ImageMapOptions {
  double cell_m = 0.1;              // grid cell edge of the rasterised map
  double margin_m = 2.0;            // the grid extends this far beyond points and cover box
  bool column_first = false;        // homography takes [column, row, 1] instead of [row, column]
  std::optional<Vec2> cover_min_m;  // a box the grid must also cover (e.g. all track samples)
  std::optional<Vec2> cover_max_m;
  int64_t max_cells = 64LL << 20;  // refuse a grid larger than this (a wrong homography)
};

struct PredictionMap {
  std::shared_ptr<const distance::GridDistanceField2> field;  // signed, Outside::kFree
  grid::OccupancyGrid2 occupancy;                             // what the field was computed from
  std::vector<Vec2> obstacle_points_m;  // image maps: the world points of the obstacle pixels
  std::string source;                   // the file(s) it came from
};

// (a): throws rhap::Error naming the file (see read_ros_map).
PredictionMap load_prediction_map(const std::string& yaml_path);
// (b): throws rhap::Error naming the file on unreadable input, an image without obstacle pixels,
// or a grid that would exceed max_cells.
PredictionMap load_prediction_map(const std::string& image_path, const std::string& homography_path,
                                  const ImageMapOptions& options = {});

}  // namespace rhap::io
