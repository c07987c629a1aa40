#include "rhap/io/foxglove_messages.h"

#include <cmath>
#include <cstring>

#include "rhap/core/error.h"
#include "rhap/io/scene.h"

namespace rhap::io::foxglove {
namespace {

json empty() { return json::array(); }

// Every primitive's list empty: the schema lists them all.
json entity_lists() {
  json e = json::object();
  for (const char* k : {"metadata", "arrows", "cubes", "spheres", "cylinders", "lines", "triangles",
                        "texts", "models"})
    e[k] = empty();
  return e;
}

}  // namespace

uint64_t to_nanoseconds(double t_s) {
  check(std::isfinite(t_s) && t_s >= 0.0 && t_s < 1.8e10, "foxglove message",
        "time " + format_number(t_s) + " s must be finite, >= 0 and < 1.8e10 s");
  return static_cast<uint64_t>(std::llround(t_s * 1e9));
}

json timestamp(double t_s) {
  const uint64_t ns = to_nanoseconds(t_s);
  return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}};
}

json vector3(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

json quaternion(const Eigen::Quaterniond& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}

json yaw_quaternion(double yaw_rad) {
  return quaternion(Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
}

json pose(const Vec3& position_m, const Eigen::Quaterniond& orientation) {
  return {{"position", vector3(position_m)}, {"orientation", quaternion(orientation)}};
}

json pose(const Vec3& position_m, double yaw_rad) {
  return {{"position", vector3(position_m)}, {"orientation", yaw_quaternion(yaw_rad)}};
}

json color(const Rgba& c) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}}; }

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) |
                       (uint32_t(uint8_t(bytes[i + 1])) << 8) | uint32_t(uint8_t(bytes[i + 2]));
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63u]);
  }
  const size_t rest = bytes.size() - i;
  if (rest > 0) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (rest == 2) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    out.push_back(kAlphabet[(v >> 18) & 63u]);
    out.push_back(kAlphabet[(v >> 12) & 63u]);
    out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 63u] : '=');
    out.push_back('=');
  }
  return out;
}

json scene_update(double t_s, std::vector<json> entities) {
  json deletions = json::array();
  deletions.push_back({{"timestamp", timestamp(t_s)}, {"type", 1 /* ALL */}, {"id", ""}});
  json list = json::array();
  for (json& e : entities) list.push_back(std::move(e));
  return {{"deletions", deletions}, {"entities", list}};
}

json scene_entity(double t_s, const std::string& frame_id, const std::string& id) {
  json e = entity_lists();
  e["timestamp"] = timestamp(t_s);
  e["frame_id"] = frame_id;
  e["id"] = id;
  e["lifetime"] = {{"sec", 0}, {"nsec", 0}};
  e["frame_locked"] = false;
  return e;
}

json sphere(const Vec3& centre_m, double radius_m, const Rgba& c) {
  return {{"pose", pose(centre_m)},
          {"size", vector3(Vec3::Constant(2.0 * radius_m))},
          {"color", color(c)}};
}

json cube(const Vec3& centre_m, const Vec3& size_m, double yaw_rad, const Rgba& c) {
  return {{"pose", pose(centre_m, yaw_rad)}, {"size", vector3(size_m)}, {"color", color(c)}};
}

json cylinder(const Vec3& centre_m, double radius_m, double height_m, const Rgba& c) {
  return {{"pose", pose(centre_m)},
          {"size", vector3(Vec3(2.0 * radius_m, 2.0 * radius_m, height_m))},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", color(c)}};
}

json line_strip(const std::vector<Vec3>& points_m, double thickness_m, const Rgba& c) {
  json points = json::array();
  for (const Vec3& p : points_m) points.push_back(vector3(p));
  return {{"type", 0 /* LINE_STRIP */}, {"pose", pose(Vec3::Zero())}, {"thickness", thickness_m},
          {"scale_invariant", false},   {"points", points},           {"color", color(c)},
          {"colors", empty()},          {"indices", empty()}};
}

json scene_solids(double t_s, const Scene& scene, const std::string& frame_id) {
  json e = scene_entity(t_s, frame_id, "scene");
  const Rgba grey{0.62, 0.62, 0.66, 1.0};
  const bool flat = scene.dimensions == 2;  // 2-D scenes: solids drawn 5 cm high
  const double flat_h = 0.05;
  for (const Box3& b : scene.boxes) {
    Vec3 lo = b.min_m, hi = b.max_m;
    if (flat) lo.z() = 0.0, hi.z() = flat_h;
    e["cubes"].push_back(cube(0.5 * (lo + hi), hi - lo, 0.0, grey));
  }
  for (const VerticalCylinder& c : scene.cylinders) {
    const double h = flat ? flat_h : c.height_m, z0 = flat ? 0.0 : c.base_z_m;
    e["cylinders"].push_back(
        cylinder(Vec3(c.centre_xy_m.x(), c.centre_xy_m.y(), z0 + 0.5 * h), c.radius_m, h, grey));
  }
  for (const WallSegment& w : scene.walls) {
    const Vec2 d = w.to_m - w.from_m, mid = 0.5 * (w.from_m + w.to_m);
    const double h = flat ? flat_h : w.height_m;
    e["cubes"].push_back(cube(Vec3(mid.x(), mid.y(), 0.5 * h),
                              Vec3(d.norm() + w.thickness_m, w.thickness_m, h),
                              std::atan2(d.y(), d.x()), grey));
  }
  return e;
}

json grid(double t_s, const std::string& frame_id, const grid::Grid<float, 2>& values, double z_m,
          const std::string& field_name, int stride, float clamp_m) {
  check(stride >= 1, "foxglove grid", "stride must be >= 1");
  check(!values.empty(), "foxglove grid", "the grid is empty");
  const auto& g = values.geometry();
  const int64_t nx = (g.size.x() + stride - 1) / stride, ny = (g.size.y() + stride - 1) / stride;
  std::string data;
  data.reserve(static_cast<size_t>(nx * ny * 4));
  for (int64_t y = 0; y < ny; ++y)
    for (int64_t x = 0; x < nx; ++x) {
      float v = values.at(Vec2i(x * stride, y * stride));
      if (!std::isfinite(v)) v = clamp_m;
      uint32_t bits;
      std::memcpy(&bits, &v, 4);
      for (int i = 0; i < 4; ++i) data.push_back(static_cast<char>((bits >> (8 * i)) & 0xFFu));
    }
  const Vec2 cell = g.voxel_size_m * stride;
  // The pose is the grid's corner: half a (sampled) cell before the first sample's centre.
  const Vec2 corner = g.origin_m - 0.5 * cell;
  json fields = json::array();
  fields.push_back({{"name", field_name}, {"offset", 0}, {"type", 7 /* FLOAT32 */}});
  return {{"timestamp", timestamp(t_s)},
          {"frame_id", frame_id},
          {"pose", pose(Vec3(corner.x(), corner.y(), z_m))},
          {"column_count", nx},
          {"cell_size", {{"x", cell.x()}, {"y", cell.y()}}},
          {"row_stride", nx * 4},
          {"cell_stride", 4},
          {"fields", fields},
          {"data", base64(data)}};
}

json poses_in_frame(double t_s, const std::string& frame_id, std::vector<json> poses) {
  json list = json::array();
  for (json& p : poses) list.push_back(std::move(p));
  return {{"timestamp", timestamp(t_s)}, {"frame_id", frame_id}, {"poses", list}};
}

json frame_transform(double t_s, const std::string& parent, const std::string& child,
                     const Eigen::Isometry3d& parent_T_child) {
  return {{"timestamp", timestamp(t_s)},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", vector3(parent_T_child.translation())},
          {"rotation", quaternion(Eigen::Quaterniond(parent_T_child.rotation()))}};
}

json frame_transforms(std::vector<json> transforms) {
  json list = json::array();
  for (json& t : transforms) list.push_back(std::move(t));
  return {{"transforms", list}};
}

json raw_image(double t_s, const std::string& frame_id, int width, int height,
               const std::string& encoding, int step, std::string_view data) {
  check(width >= 0 && height >= 0 && step >= 0 &&
            data.size() == static_cast<size_t>(height) * static_cast<size_t>(step),
        "foxglove raw image",
        "data holds " + std::to_string(data.size()) + " bytes; height " + std::to_string(height) +
            " × step " + std::to_string(step) + " expected");
  return {{"timestamp", timestamp(t_s)},
          {"frame_id", frame_id},
          {"width", width},
          {"height", height},
          {"encoding", encoding},
          {"step", step},
          {"data", base64(data)}};
}

json log(double t_s, LogLevel level, const std::string& name, const std::string& message) {
  return {{"timestamp", timestamp(t_s)},
          {"level", static_cast<int>(level)},
          {"message", message},
          {"name", name},
          {"file", ""},
          {"line", 0}};
}

}  // namespace rhap::io::foxglove
