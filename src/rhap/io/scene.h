#pragma once
// Static scenes from YAML: a grid (2-D or 3-D extent and voxel size) and solids — boxes, vertical
// cylinders, wall segments, optionally a ROS map_server map extruded to a height — rasterised into
// an occupancy grid whose signed distance field the planner uses. Scenes may also store named
// robot configurations (start, goal) and the robot they were made for. Keys:
//   name, dimensions (2|3), size [nx, ny(, nz)], voxel_size_m, origin_m [..] (centre of voxel 0),
//   boxes: [{min: [..], max: [..]}], cylinders: [{centre: [x, y], radius_m, height_m, base_z_m}],
//   walls: [{from: [x, y], to: [x, y], thickness_m, height_m}],
//   ros_map: {yaml: path (relative to the scene), height_m}, robot: name, start: [..], goal: [..],
//   total_time_s, states (the planning problem the scene was made for; optional).
// Unknown keys are errors naming the key and the file.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rhap/core/shapes.h"
#include "rhap/grid/grid.h"

namespace rhap::io {

struct WallSegment {
  Vec2 from_m = Vec2::Zero();
  Vec2 to_m = Vec2::Zero();
  double thickness_m = 0.1;
  double height_m = 2.0;
};

struct ExtrudedMap {
  std::string yaml_path;  // resolved against the scene file's folder
  double height_m = 2.0;
};

struct Scene {
  std::string name;
  std::string file;              // where it was read from ("" when built in code)
  int dimensions = 3;            // 2: a floor grid; 3: a voxel grid
  grid::GridGeometry3 geometry;  // for 2-D scenes nz = 1 and z is ignored
  std::vector<Box3> boxes;       // 2-D scenes use the x-y part
  std::vector<VerticalCylinder> cylinders;
  std::vector<WallSegment> walls;
  std::optional<ExtrudedMap> ros_map;
  std::string robot;                // "" when the scene does not say
  std::optional<VecX> start, goal;  // configurations of that robot
  std::optional<double> total_time_s;
  std::optional<int> states;
};

Scene read_scene(const std::string& path);

grid::OccupancyGrid3 rasterise3(const Scene& scene);
grid::OccupancyGrid2 rasterise2(const Scene& scene);

}  // namespace rhap::io
