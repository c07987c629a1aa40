#pragma once
// Foxglove messages as JSON (message encoding "json"; foxglove_schemas.h has their schemas).
// Conventions: times are seconds on rhap's clock, written as {sec, nsec} (≥ 0); positions in
// metres in a named frame ("map" for the world); bytes fields are base64; colours are RGBA in
// [0, 1]. Every field the schema lists is written (empty arrays where rhap has nothing), so each
// message is complete for any reader.
#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/grid/grid.h"

namespace rhap::io {
struct Scene;
}

namespace rhap::io::foxglove {

using json = nlohmann::json;

struct Rgba {
  double r = 1.0, g = 1.0, b = 1.0, a = 1.0;
};

// Nanoseconds of t_s, rounded; rhap::Error for a negative or non-finite time.
uint64_t to_nanoseconds(double t_s);
json timestamp(double t_s);  // {sec, nsec}
json vector3(const Vec3& v);
json quaternion(const Eigen::Quaterniond& q);
json yaw_quaternion(double yaw_rad);  // a rotation about z
json pose(const Vec3& position_m, const Eigen::Quaterniond& orientation);
json pose(const Vec3& position_m, double yaw_rad = 0.0);
json color(const Rgba& c);
std::string base64(std::string_view bytes);

// foxglove.SceneUpdate: first deletes every entity older than t_s on its topic (so the entities
// given replace what the topic showed), then adds them.
json scene_update(double t_s, std::vector<json> entities);
// foxglove.SceneEntity with no primitives yet (lifetime 0: until replaced).
json scene_entity(double t_s, const std::string& frame_id, const std::string& id);
// Primitives, to push into an entity's "spheres", "cubes", "cylinders", "lines".
json sphere(const Vec3& centre_m, double radius_m, const Rgba& c);
json cube(const Vec3& centre_m, const Vec3& size_m, double yaw_rad, const Rgba& c);
json cylinder(const Vec3& centre_m, double radius_m, double height_m, const Rgba& c);
json line_strip(const std::vector<Vec3>& points_m, double thickness_m, const Rgba& c);
// The scene's boxes, cylinders and walls as one entity "scene" (an extruded ROS map is left
// out: the map Grid shows it).
json scene_solids(double t_s, const Scene& scene, const std::string& frame_id);

// foxglove.Grid of a 2-D field at height z_m, every `stride`-th cell per axis (cell size
// stride·voxel), one FLOAT32 field `field_name`; non-finite values are written as `clamp_m`.
json grid(double t_s, const std::string& frame_id, const grid::Grid<float, 2>& values, double z_m,
          const std::string& field_name, int stride = 1, float clamp_m = 10.0f);
// foxglove.PosesInFrame.
json poses_in_frame(double t_s, const std::string& frame_id, std::vector<json> poses);
// One foxglove.FrameTransform (parent_T_child) and foxglove.FrameTransforms of several.
json frame_transform(double t_s, const std::string& parent, const std::string& child,
                     const Eigen::Isometry3d& parent_T_child);
json frame_transforms(std::vector<json> transforms);
// foxglove.RawImage: encoding e.g. "rgb8" (3 bytes per pixel) or "32FC1" (a float per pixel,
// little-endian); data holds height rows of step bytes.
json raw_image(double t_s, const std::string& frame_id, int width, int height,
               const std::string& encoding, int step, std::string_view data);

enum class LogLevel { kDebug = 1, kInfo = 2, kWarning = 3, kError = 4 };
// foxglove.Log: name is who logged (e.g. "rhap.plan"); file and line are left empty (0).
json log(double t_s, LogLevel level, const std::string& name, const std::string& message);

}  // namespace rhap::io::foxglove
