#include "rhap/io/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rhap/core/error.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/ros_map.h"
#include "rhap/io/scene_yaml.h"
#include "rhap/io/yaml_util.h"

namespace rhap::io {

Scene read_scene(const std::string& path) {
  return read_scene_node(YamlReader::load_file(path), path);
}

Scene read_scene_node(const YAML::Node& root, const std::string& path) {
  const YamlReader r(path, "");
  r.check_keys(root,
               {"name", "dimensions", "size", "voxel_size_m", "origin_m", "boxes", "cylinders",
                "walls", "ros_map", "robot", "start", "goal", "total_time_s", "states"});
  Scene s;
  s.file = path;
  s.name = root["name"] ? r.text(root, "name") : std::filesystem::path(path).stem().string();
  s.dimensions = static_cast<int>(r.integer(root, "dimensions"));
  if (s.dimensions != 2 && s.dimensions != 3) r.fail("dimensions", "must be 2 or 3");
  const int D = s.dimensions;
  const VecX size = r.vector(root, "size", D);
  const VecX origin = r.vector(root, "origin_m", D);
  const double voxel = r.number(root, "voxel_size_m");
  Vec3i sz(1, 1, 1);
  Vec3 org = Vec3::Zero();
  for (int a = 0; a < D; ++a) {
    if (size[a] != std::floor(size[a]) || size[a] < 1)
      r.fail("size", "entries must be integers >= 1");
    sz[a] = static_cast<int64_t>(size[a]);
    org[a] = origin[a];
  }
  s.geometry = grid::GridGeometry3::make(sz, org, voxel, path);

  const auto each = [&](const char* key, auto&& f) {
    const YAML::Node list = root[key];
    if (!list) return;
    if (!list.IsSequence()) r.fail(key, "expected a list");
    for (size_t i = 0; i < list.size(); ++i)
      f(list[i], r.child(std::string(key) + "[" + std::to_string(i) + "]"));
  };
  each("boxes", [&](const YAML::Node& n, const YamlReader& c) {
    c.check_keys(n, {"min", "max"});
    Box3 b{Vec3::Zero(), Vec3::Zero()};
    const VecX lo = c.vector(n, "min", D), hi = c.vector(n, "max", D);
    b.min_m.head(D) = lo;
    b.max_m.head(D) = hi;
    if (D == 2) {
      b.min_m.z() = -1e9;
      b.max_m.z() = 1e9;
    }
    if (!(b.min_m.array() <= b.max_m.array()).all()) c.fail("", "min must be <= max on every axis");
    s.boxes.push_back(b);
  });
  each("cylinders", [&](const YAML::Node& n, const YamlReader& c) {
    c.check_keys(n, {"centre", "radius_m", "height_m", "base_z_m"});
    VerticalCylinder cyl;
    cyl.centre_xy_m = c.fixed<2>(n, "centre");
    cyl.radius_m = c.number(n, "radius_m");
    cyl.height_m = c.number_or(n, "height_m", 2.0);
    cyl.base_z_m = c.number_or(n, "base_z_m", 0.0);
    if (cyl.radius_m <= 0 || cyl.height_m <= 0) c.fail("", "radius_m and height_m must be > 0");
    s.cylinders.push_back(cyl);
  });
  each("walls", [&](const YAML::Node& n, const YamlReader& c) {
    c.check_keys(n, {"from", "to", "thickness_m", "height_m"});
    WallSegment w;
    w.from_m = c.fixed<2>(n, "from");
    w.to_m = c.fixed<2>(n, "to");
    w.thickness_m = c.number_or(n, "thickness_m", 0.1);
    w.height_m = c.number_or(n, "height_m", 2.0);
    if (w.thickness_m <= 0 || w.height_m <= 0) c.fail("", "thickness_m and height_m must be > 0");
    s.walls.push_back(w);
  });
  if (const YAML::Node m = root["ros_map"]) {
    const YamlReader c = r.child("ros_map");
    c.check_keys(m, {"yaml", "height_m"});
    ExtrudedMap e;
    e.yaml_path = c.text(m, "yaml");
    if (std::filesystem::path(e.yaml_path).is_relative()) {
      e.yaml_path = (std::filesystem::path(path).parent_path() / e.yaml_path).string();
    }
    e.height_m = c.number_or(m, "height_m", 2.0);
    s.ros_map = e;
  }
  if (root["robot"]) s.robot = r.text(root, "robot");
  if (root["start"]) s.start = r.vector(root, "start");
  if (root["goal"]) s.goal = r.vector(root, "goal");
  if (root["total_time_s"]) {
    s.total_time_s = r.number(root, "total_time_s");
    if (*s.total_time_s <= 0) r.fail("total_time_s", "must be > 0");
  }
  if (root["states"]) {
    s.states = static_cast<int>(r.integer(root, "states"));
    if (*s.states < 2) r.fail("states", "must be >= 2");
  }
  return s;
}

namespace {

// Marks voxels whose (x, y) centre lies within thickness/2 of the segment and z in [0, height].
void mark_wall(grid::OccupancyGrid3& occ, const WallSegment& w) {
  const grid::GridGeometry3& g = occ.geometry();
  const Vec2 ab = w.to_m - w.from_m;
  const double len2 = ab.squaredNorm();
  const double half = 0.5 * w.thickness_m;
  for (int64_t l = 0; l < occ.count(); ++l) {
    const Vec3 p = g.centre_m(g.unravel(l));
    if (g.size.z() > 1 && (p.z() < 0.0 || p.z() > w.height_m)) continue;
    const double t = len2 > 0 ? std::clamp((p.head<2>() - w.from_m).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((p.head<2>() - (w.from_m + t * ab)).norm() <= half) occ[l] = 1;
  }
}

}  // namespace

grid::OccupancyGrid3 rasterise3(const Scene& scene) {
  grid::OccupancyGrid3 occ(scene.geometry, 0);
  const bool flat = scene.geometry.size.z() == 1;
  for (Box3 b : scene.boxes) {
    if (flat) {
      b.min_m.z() = -1e9;
      b.max_m.z() = 1e9;
    }
    grid::mark_box(occ, b);
  }
  for (VerticalCylinder c : scene.cylinders) {
    if (flat) {
      c.base_z_m = -1e9;
      c.height_m = 2e9;
    }
    grid::mark_cylinder(occ, c);
  }
  for (const WallSegment& w : scene.walls) mark_wall(occ, w);
  if (scene.ros_map) {
    const RosMap map = read_ros_map(scene.ros_map->yaml_path);
    const grid::GridGeometry2& mg = map.occupancy.geometry();
    const grid::GridGeometry3& g = scene.geometry;
    for (int64_t l = 0; l < occ.count(); ++l) {
      const Vec3 p = g.centre_m(g.unravel(l));
      if (!flat && (p.z() < 0.0 || p.z() > scene.ros_map->height_m)) continue;
      const Vec2i idx = mg.index_of(p.head<2>());
      if (mg.contains_index(idx) && map.occupancy.at(idx)) occ[l] = 1;
    }
  }
  return occ;
}

grid::OccupancyGrid2 rasterise2(const Scene& scene) {
  const grid::OccupancyGrid3 occ = rasterise3(scene);
  const grid::GridGeometry3& g = scene.geometry;
  grid::OccupancyGrid2 out(grid::GridGeometry2::make(g.size.head<2>(), g.origin_m.head<2>(),
                                                     g.voxel_size_m.head<2>(), scene.file),
                           0);
  const int64_t plane = g.size.x() * g.size.y();
  for (int64_t z = 0; z < g.size.z(); ++z) {
    for (int64_t i = 0; i < plane; ++i) out[i] |= occ[z * plane + i] != 0;
  }
  return out;
}

}  // namespace rhap::io
