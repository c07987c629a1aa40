#pragma once
// What the synthetic RGB-D renderer (rgbd_renderer.h) sees: solids in the `map` frame, each with a
// material, and an optional floor plane z = floor_z_m. Solids are convex analytic shapes, so a
// ray's first hit is the smallest entry parameter over all solids:
//   oriented box {c, R, h}:      |(Rᵀ(p − c))_i| ≤ h_i,
//   vertical cylinder:           ‖p_xy − c_xy‖ ≤ r, z ∈ [base, base + height],
//   capsule {a, b, r}:           dist(p, segment ab) ≤ r,
//   ellipsoid {c, R, s}:         ‖diag(1/s)·Rᵀ(p − c)‖ ≤ 1.
// People are built from the same solids (person_body.h); their label is the person id + 1.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "rhap/core/shapes.h"
#include "rhap/core/types.h"

namespace rhap::io {
struct Scene;
struct WallSegment;
}  // namespace rhap::io

namespace rhap::sim {

// Reflectance in [0, 1] per channel (sRGB-ish; the renderer does not gamma-correct).
struct Colour {
  float r = 0.5f, g = 0.5f, b = 0.5f;
};
// 0–255 components to a Colour.
Colour rgb255(int r, int g, int b);

struct Material {
  enum class Pattern {
    kPlain,  // uniform albedo
    kTiles,  // square floor tiles in map x-y: per-tile brightness jitter and darker grout lines
    kCloth,  // fabric: smooth value noise (cloth_scale_m) plus fine grain, ± cloth_amplitude
  };
  Colour albedo;
  Pattern pattern = Pattern::kPlain;
  double tile_size_m = 0.5;       // kTiles: tile edge length
  double grout_width_m = 0.008;   // kTiles: width of the lines between tiles
  float tile_jitter = 0.05f;      // kTiles: ± relative brightness change per tile
  float grout_darkening = 0.35f;  // kTiles: grout albedo = (1 − this)·albedo
  double cloth_scale_m = 0.03;    // kCloth: cell size of the smooth noise (map frame)
  float cloth_amplitude = 0.05f;  // kCloth: ± relative brightness change
  // Wrapped (soft) key light: max(0, (n·l + wrap)/(1 + wrap)) instead of max(0, n·l); 0 = plain
  // Lambert. People use 0.5 (skin and cloth scatter light round the terminator), and get the
  // renderer's floor ambient occlusion (darker near the floor).
  float wrap = 0.0f;
};

// Box with centre c, axes the columns of map_R_box, half side lengths half_extents_m.
struct OrientedBox {
  Vec3 centre_m = Vec3::Zero();
  Eigen::Matrix3d map_R_box = Eigen::Matrix3d::Identity();
  Vec3 half_extents_m = Vec3::Zero();
};
// Segment a–b swept by a ball of radius_m (a = b is a sphere).
struct Capsule {
  Vec3 a_m = Vec3::Zero();
  Vec3 b_m = Vec3::Zero();
  double radius_m = 0.0;
};
// Ellipsoid with centre c, principal axes the columns of map_R_axes, semi-axes semi_axes_m.
struct Ellipsoid {
  Vec3 centre_m = Vec3::Zero();
  Eigen::Matrix3d map_R_axes = Eigen::Matrix3d::Identity();
  Vec3 semi_axes_m = Vec3::Zero();
};

using Shape = std::variant<OrientedBox, VerticalCylinder, Capsule, Ellipsoid>;

struct Solid {
  Shape shape;
  Material material;
  uint16_t label = 0;  // truth instance label of its pixels (0 = static scene)
};

// Distance from p to the shape's surface (0 on it): exact for boxes, cylinders and capsules;
// for ellipsoids |‖diag(1/s)Rᵀ(p − c)‖ − 1|·min(s), exact on the surface, first order near it.
double surface_distance(const Shape& shape, const Vec3& p_m);
// Throws rhap::Error (naming `where`) for non-finite values, negative sizes or a non-rotation.
void validate(const Shape& shape, const std::string& where);

struct RenderWorld {
  bool floor = true;  // infinite plane z = floor_z_m (seen from above only)
  double floor_z_m = 0.0;
  Material floor_material;
  std::vector<Solid> solids;

  // Conveniences that append a solid and return it.
  Solid& add_box(const Box3& box, const Material& material);
  // A wall: the segment from→to, thickness_m wide (centred on it), z ∈ [0, height_m].
  Solid& add_wall(const io::WallSegment& wall, const Material& material);
  Solid& add_cylinder(const VerticalCylinder& cylinder, const Material& material);
  // Throws rhap::Error naming the first bad solid.
  void validate() const;
};

// Indoor look for scenes: tiled floor, off-white walls, furniture colours drawn from a small
// palette by index (wood, grey, blue-grey, …), pillars light grey.
struct SceneStyle {
  Material floor{rgb255(178, 168, 150), Material::Pattern::kTiles};
  Material wall{rgb255(222, 218, 206)};
  std::vector<Colour> furniture{rgb255(139, 98, 62),   rgb255(120, 124, 130), rgb255(86, 104, 128),
                                rgb255(168, 140, 104), rgb255(70, 74, 80),    rgb255(150, 60, 50)};
  Material pillar{rgb255(196, 196, 192)};
};

// The scene's boxes, vertical cylinders and walls as solids plus a floor at z = 0. A 2-D scene's
// boxes use their x-y part and are given the height of its walls (or 0.75 m, a table, without).
// A scene's ROS map (ros_map) is not rendered: only its boxes, cylinders and walls are.
RenderWorld render_world_from_scene(const io::Scene& scene, const SceneStyle& style = {});

}  // namespace rhap::sim
