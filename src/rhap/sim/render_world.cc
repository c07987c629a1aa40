#include "rhap/sim/render_world.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "rhap/core/error.h"
#include "rhap/io/scene.h"

namespace rhap::sim {

Colour rgb255(int r, int g, int b) {
  return Colour{static_cast<float>(r) / 255.f, static_cast<float>(g) / 255.f,
                static_cast<float>(b) / 255.f};
}

namespace {

double box_distance(const OrientedBox& box, const Vec3& p) {
  const Vec3 q = (box.map_R_box.transpose() * (p - box.centre_m)).cwiseAbs() - box.half_extents_m;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return std::abs(outside + inside);
}

double cylinder_distance(const VerticalCylinder& c, const Vec3& p) {
  const double dr = (p.head<2>() - c.centre_xy_m).norm() - c.radius_m;
  const double mid = c.base_z_m + 0.5 * c.height_m;
  const double dz = std::abs(p.z() - mid) - 0.5 * c.height_m;
  const double outside = Vec2(std::max(dr, 0.0), std::max(dz, 0.0)).norm();
  const double inside = std::min(std::max(dr, dz), 0.0);
  return std::abs(outside + inside);
}

double capsule_distance(const Capsule& c, const Vec3& p) {
  const Vec3 ab = c.b_m - c.a_m;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - c.a_m).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return std::abs((p - (c.a_m + s * ab)).norm() - c.radius_m);
}

double ellipsoid_distance(const Ellipsoid& e, const Vec3& p) {
  const Vec3 q = (e.map_R_axes.transpose() * (p - e.centre_m)).cwiseQuotient(e.semi_axes_m);
  return std::abs(q.norm() - 1.0) * e.semi_axes_m.minCoeff();
}

void check_rotation(const Eigen::Matrix3d& R, const std::string& where) {
  check(R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
            R.determinant() > 0.0,
        where, "the rotation must be finite and orthonormal with determinant +1");
}

}  // namespace

double surface_distance(const Shape& shape, const Vec3& p) {
  return std::visit(
      [&](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, OrientedBox>) return box_distance(s, p);
        if constexpr (std::is_same_v<T, VerticalCylinder>) return cylinder_distance(s, p);
        if constexpr (std::is_same_v<T, Capsule>) return capsule_distance(s, p);
        if constexpr (std::is_same_v<T, Ellipsoid>) return ellipsoid_distance(s, p);
      },
      shape);
}

void validate(const Shape& shape, const std::string& where) {
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, OrientedBox>) {
          check(s.centre_m.allFinite(), where, "box centre must be finite");
          check(s.half_extents_m.allFinite() && s.half_extents_m.minCoeff() >= 0.0, where,
                "box half extents must be finite and non-negative");
          check_rotation(s.map_R_box, where);
        } else if constexpr (std::is_same_v<T, VerticalCylinder>) {
          check(s.centre_xy_m.allFinite() && std::isfinite(s.base_z_m), where,
                "cylinder centre and base must be finite");
          check_positive(s.radius_m, where, "radius_m");
          check_positive(s.height_m, where, "height_m");
        } else if constexpr (std::is_same_v<T, Capsule>) {
          check(s.a_m.allFinite() && s.b_m.allFinite(), where, "capsule ends must be finite");
          check_positive(s.radius_m, where, "radius_m");
        } else {
          check(s.centre_m.allFinite(), where, "ellipsoid centre must be finite");
          check(s.semi_axes_m.allFinite() && s.semi_axes_m.minCoeff() > 0.0, where,
                "ellipsoid semi-axes must be finite and positive");
          check_rotation(s.map_R_axes, where);
        }
      },
      shape);
}

Solid& RenderWorld::add_box(const Box3& box, const Material& material) {
  OrientedBox b;
  b.centre_m = 0.5 * (box.min_m + box.max_m);
  b.half_extents_m = 0.5 * (box.max_m - box.min_m);
  solids.push_back(Solid{b, material, 0});
  return solids.back();
}

Solid& RenderWorld::add_wall(const io::WallSegment& wall, const Material& material) {
  const Vec2 d = wall.to_m - wall.from_m;
  const double len = d.norm();
  const double yaw = len > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
  OrientedBox b;
  const Vec2 mid = 0.5 * (wall.from_m + wall.to_m);
  b.centre_m = Vec3(mid.x(), mid.y(), 0.5 * wall.height_m);
  // The ends are extended by half the thickness (square where the rasteriser's swept segment
  // is round), so that walls meet without gaps at room corners.
  b.half_extents_m =
      Vec3(0.5 * len + 0.5 * wall.thickness_m, 0.5 * wall.thickness_m, 0.5 * wall.height_m);
  b.map_R_box = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  solids.push_back(Solid{b, material, 0});
  return solids.back();
}

Solid& RenderWorld::add_cylinder(const VerticalCylinder& cylinder, const Material& material) {
  solids.push_back(Solid{cylinder, material, 0});
  return solids.back();
}

void RenderWorld::validate() const {
  check(std::isfinite(floor_z_m), "RenderWorld", "floor_z_m must be finite");
  for (size_t i = 0; i < solids.size(); ++i)
    sim::validate(solids[i].shape, "RenderWorld solid " + std::to_string(i));
}

RenderWorld render_world_from_scene(const io::Scene& scene, const SceneStyle& style) {
  RenderWorld world;
  world.floor_material = style.floor;
  double wall_height = 0.0;
  for (const auto& w : scene.walls) wall_height = std::max(wall_height, w.height_m);
  for (size_t i = 0; i < scene.boxes.size(); ++i) {
    Box3 box = scene.boxes[i];
    if (scene.dimensions == 2) {
      box.min_m.z() = 0.0;
      box.max_m.z() = wall_height > 0.0 ? wall_height : 0.75;
    }
    Material m;
    m.albedo = style.furniture.empty() ? Colour{} : style.furniture[i % style.furniture.size()];
    world.add_box(box, m);
  }
  for (const auto& c : scene.cylinders) world.add_cylinder(c, style.pillar);
  for (const auto& w : scene.walls) world.add_wall(w, style.wall);
  world.validate();
  return world;
}

}  // namespace rhap::sim
