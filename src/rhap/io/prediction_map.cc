#include "rhap/io/prediction_map.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/datasets.h"
#include "rhap/io/ros_map.h"

namespace rhap::io {

PredictionMap load_prediction_map(const std::string& yaml_path) {
  RosMap ros = read_ros_map(yaml_path);
  PredictionMap out;
  out.occupancy = std::move(ros.occupancy);
  out.field = std::make_shared<distance::GridDistanceField2>(
      distance::GridDistanceField2::from_occupancy(out.occupancy, distance::Outside::kFree));
  out.source = yaml_path;
  return out;
}

PredictionMap load_prediction_map(const std::string& image_path, const std::string& homography_path,
                                  const ImageMapOptions& o) {
  check(std::isfinite(o.cell_m) && o.cell_m > 0, "ImageMapOptions", "cell_m must be > 0");
  check(std::isfinite(o.margin_m) && o.margin_m >= 0, "ImageMapOptions", "margin_m must be >= 0");
  const GrayImage img = read_gray_image(image_path);
  const Eigen::Matrix3d H = read_homography(homography_path);
  PredictionMap out;
  out.source = image_path + " + " + homography_path;
  const double threshold = 0.5 * img.maxval;
  Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
  for (int64_t r = 0; r < img.height; ++r) {
    for (int64_t c = 0; c < img.width; ++c) {
      if (img.samples[static_cast<size_t>(r * img.width + c)] < threshold) continue;
      const Vec2 uv = o.column_first ? Vec2(c, r) : Vec2(r, c);
      const Vec2 w = apply_homography(H, uv);
      check(w.allFinite(), homography_path,
            "maps pixel (row " + std::to_string(r) + ", column " + std::to_string(c) +
                ") to a non-finite point (the pixel lies on the horizon line)");
      out.obstacle_points_m.push_back(w);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  check(!out.obstacle_points_m.empty(), image_path,
        "has no obstacle pixels (none ≥ half of maxval " + std::to_string(img.maxval) + ")");
  if (o.cover_min_m) lo = lo.cwiseMin(*o.cover_min_m);
  if (o.cover_max_m) hi = hi.cwiseMax(*o.cover_max_m);
  check(lo.allFinite() && hi.allFinite(), "ImageMapOptions", "the cover box must be finite");
  lo -= Vec2::Constant(o.margin_m);
  hi += Vec2::Constant(o.margin_m);
  const Vec2 extent = hi - lo;
  const double nx = std::ceil(extent.x() / o.cell_m) + 1, ny = std::ceil(extent.y() / o.cell_m) + 1;
  check(nx * ny <= static_cast<double>(o.max_cells), out.source,
        "the mapped obstacles and cover box span " + format_number(extent.x()) + " × " +
            format_number(extent.y()) + " m, " + format_number(nx * ny) + " cells of " +
            format_number(o.cell_m) + " m (limit " + std::to_string(o.max_cells) +
            "); check the homography and the pixel order");
  const auto g = grid::GridGeometry2::make(
      Vec2i(static_cast<int64_t>(nx), static_cast<int64_t>(ny)), lo, o.cell_m);
  out.occupancy = grid::OccupancyGrid2(g, 0);
  grid::mark_points(out.occupancy, out.obstacle_points_m);
  out.field = std::make_shared<distance::GridDistanceField2>(
      distance::GridDistanceField2::from_occupancy(out.occupancy, distance::Outside::kFree));
  return out;
}

}  // namespace rhap::io
