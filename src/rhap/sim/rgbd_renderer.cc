#include "rhap/sim/rgbd_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::sim {

using perception::Isometry3;
using perception::PinholeIntrinsics;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kFloor = -1;
constexpr int kNone = -2;

// ---------------------------------------------------------------- counter-based noise
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// Hash of (frame seed, pixel, stream); frame_key = mix(seed ^ constant), computed once per frame.
inline uint64_t key(uint64_t frame_key, uint64_t pixel, uint64_t stream) {
  return mix(frame_key ^ (pixel * 16 + stream));
}
double uniform01(uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; }
// Near-normal for the depth noise: the sum of twelve 16-bit uniforms minus 6 (Irwin–Hall n = 12:
// unit variance, |x| ≤ 6), from three chained hashes; several times cheaper than Box–Muller.
double normal12(uint64_t h) {
  uint64_t sum = 0;
  for (int k = 0; k < 3; ++k) {
    sum += (h & 0xffff) + ((h >> 16) & 0xffff) + ((h >> 32) & 0xffff) + (h >> 48);
    h = mix(h);
  }
  return static_cast<double>(sum) * (1.0 / 65536.0) - 6.0 + 6.0 / 65536.0;
}
// acos(x) for x in [0, 1] within 7e-5 rad (Abramowitz & Stegun 4.4.45): for the noise model only.
inline double acos_01(double x) {
  return std::sqrt(1.0 - x) * (1.5707288 + x * (-0.2121144 + x * (0.0742610 - 0.0187293 * x)));
}
// floor() without a libm call (|x| < 2⁶²).
inline double fast_floor(double x) {
  const double t = static_cast<double>(static_cast<int64_t>(x));
  return t > x ? t - 1.0 : t;
}
// Cheap zero-mean, unit-variance noise for pixel colours: channel c of one hash is the sum of two
// 10-bit uniforms (a triangular distribution, |x| ≤ √6).
inline float colour_noise(uint64_t h, int c) {
  const uint32_t bits = static_cast<uint32_t>(h >> (20 * c));
  const float s = static_cast<float>(bits & 0x3ff) + static_cast<float>((bits >> 10) & 0x3ff);
  return (s * (1.0f / 1024.0f) - (1023.0f / 1024.0f)) * 2.4494897f;
}

// ---------------------------------------------------------------- solids in the optical frame
enum class Kind : uint8_t { kBox, kCylinder, kCapsule, kEllipsoid };

// Everything that depends only on the camera (the ray origin is 0) is precomputed.
struct Prim {
  Kind kind;
  int solid;
  uint16_t label;            // the solid's truth label
  const Material* material;  // the solid's material
  double z_min;              // nearest optical z of the (clipped) bounding box
  Eigen::Matrix3d M;         // box: Rᵀ; ellipsoid: diag(1/s)·Rᵀ
  Vec3 o;                    // box / ellipsoid: the origin in the local frame; cylinder: o⊥
  Vec3 a;                    // cylinder / capsule: unit axis
  Vec3 p0, p1;               // capsule ends; cylinder base centre
  double h = 0.0;            // box: unused; cylinder / capsule: length along the axis
  double r = 0.0;            // radius
  double c = 0.0;  // precomputed constant term (cylinder: ‖o⊥‖² − r², ellipsoid ‖o‖² − 1)
  double oa = 0.0;             // cylinder / capsule: −p0·a (origin's axial coordinate)
  Vec3 half;                   // box half extents
  Vec3 normal_o, normal_half;  // box: o and half of the whole box a piece was cut from (normals)
};

struct Obb {
  Vec3 c;
  Eigen::Matrix3d R;
  Vec3 h;
};

Eigen::Matrix3d frame_with_axis(const Vec3& a) {
  const Vec3 x = a.normalized();
  const Vec3 helper = std::abs(x.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 y = x.cross(helper).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

// Returns false when the solid is degenerate for the renderer (zero-size).
Obb bounding_box(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Obb {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, OrientedBox>) {
          return {s.centre_m, s.map_R_box, s.half_extents_m};
        } else if constexpr (std::is_same_v<T, VerticalCylinder>) {
          return {Vec3(s.centre_xy_m.x(), s.centre_xy_m.y(), s.base_z_m + 0.5 * s.height_m),
                  Eigen::Matrix3d::Identity(), Vec3(s.radius_m, s.radius_m, 0.5 * s.height_m)};
        } else if constexpr (std::is_same_v<T, Capsule>) {
          const Vec3 ab = s.b_m - s.a_m;
          const double len = ab.norm();
          const Eigen::Matrix3d R = len > 1e-12 ? frame_with_axis(ab) : Eigen::Matrix3d::Identity();
          return {0.5 * (s.a_m + s.b_m), R, Vec3(0.5 * len + s.radius_m, s.radius_m, s.radius_m)};
        } else {
          return {s.centre_m, s.map_R_axes, s.semi_axes_m};
        }
      },
      shape);
}

struct Rect {
  int u0, v0, u1, v1;  // inclusive pixel range
};

// Projects the bounding box clipped to z ≥ near; false when nothing of it is visible.
bool project_box(const Obb& box_cam, const PinholeIntrinsics& K, double near, Rect* rect,
                 double* z_min) {
  Vec3 corners[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3 s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners[i] = box_cam.c + box_cam.R * s.cwiseProduct(box_cam.h);
  }
  double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf, zmin = kInf;
  int n = 0;
  auto add = [&](const Vec3& p) {
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    umin = std::min(umin, u), umax = std::max(umax, u);
    vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    zmin = std::min(zmin, p.z());
    ++n;
  };
  for (const Vec3& p : corners)
    if (p.z() >= near) add(p);
  // Edges that cross the near plane contribute their crossing point.
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;
      const Vec3 &p = corners[i], &q = corners[j];
      if ((p.z() < near) != (q.z() < near)) {
        const double t = (near - p.z()) / (q.z() - p.z());
        Vec3 x = p + t * (q - p);
        x.z() = near;
        add(x);
      }
    }
  if (n == 0) return false;
  const double lo = -1e6, hi = 1e6;  // keep the casts in range
  rect->u0 = static_cast<int>(std::floor(std::clamp(umin, lo, hi))) - 1;
  rect->u1 = static_cast<int>(std::floor(std::clamp(umax, lo, hi))) + 1;
  rect->v0 = static_cast<int>(std::floor(std::clamp(vmin, lo, hi))) - 1;
  rect->v1 = static_cast<int>(std::floor(std::clamp(vmax, lo, hi))) + 1;
  rect->u0 = std::max(rect->u0, 0), rect->v0 = std::max(rect->v0, 0);
  rect->u1 = std::min(rect->u1, K.width - 1), rect->v1 = std::min(rect->v1, K.height - 1);
  *z_min = zmin;
  return rect->u0 <= rect->u1 && rect->v0 <= rect->v1;
}

Prim make_prim(const Shape& shape, int solid, const Isometry3& cam_T_map) {
  const Eigen::Matrix3d Rc = cam_T_map.linear();
  Prim p{};
  p.solid = solid;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, OrientedBox>) {
          p.kind = Kind::kBox;
          const Eigen::Matrix3d R = Rc * s.map_R_box;  // box axes in the optical frame
          const Vec3 c = cam_T_map * s.centre_m;
          p.M = R.transpose();
          p.o = -(p.M * c);
          p.half = s.half_extents_m;
          p.normal_o = p.o;
          p.normal_half = p.half;
        } else if constexpr (std::is_same_v<T, VerticalCylinder>) {
          p.kind = Kind::kCylinder;
          p.a = Rc.col(2);
          p.p0 = cam_T_map * Vec3(s.centre_xy_m.x(), s.centre_xy_m.y(), s.base_z_m);
          p.h = s.height_m;
          p.r = s.radius_m;
          p.oa = -p.p0.dot(p.a);
          p.o = -p.p0 - p.oa * p.a;
          p.c = p.o.squaredNorm() - p.r * p.r;
        } else if constexpr (std::is_same_v<T, Capsule>) {
          p.kind = Kind::kCapsule;
          p.p0 = cam_T_map * s.a_m;
          p.p1 = cam_T_map * s.b_m;
          const Vec3 ab = p.p1 - p.p0;
          p.h = ab.norm();
          p.a = p.h > 1e-12 ? Vec3(ab / p.h) : Vec3::UnitZ();
          p.r = s.radius_m;
          p.oa = -p.p0.dot(p.a);
          p.o = -p.p0 - p.oa * p.a;
          p.c = p.o.squaredNorm() - p.r * p.r;
        } else {
          p.kind = Kind::kEllipsoid;
          const Eigen::Matrix3d R = Rc * s.map_R_axes;
          p.M = s.semi_axes_m.cwiseInverse().asDiagonal() * R.transpose();
          p.o = -(p.M * (cam_T_map * s.centre_m));
          p.c = p.o.squaredNorm() - 1.0;
        }
      },
      shape);
  return p;
}

// Entry parameter of the ray t·d (t > near) into a sphere centred at c, radius r; kInf if none.
inline double sphere_entry(const Vec3& d, double dd, const Vec3& c, double r, double near) {
  const double b = d.dot(c);
  const double cc = c.squaredNorm() - r * r;
  const double disc = b * b - dd * cc;
  if (disc < 0.0) return kInf;
  const double t = (b - std::sqrt(disc)) / dd;
  return t > near ? t : kInf;
}

// First entry (t > near) of the ray t·d into the primitive, kInf when none (rays that start
// inside a solid see its far side as nothing).
inline double intersect(const Prim& p, const Vec3& d, double dd, double near) {
  switch (p.kind) {
    case Kind::kBox: {
      const Vec3 dl = p.M * d;
      double t0 = -kInf, t1 = kInf;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(dl[i]) < 1e-15) {
          if (std::abs(p.o[i]) > p.half[i]) return kInf;
          continue;
        }
        const double inv = 1.0 / dl[i];
        double ta = (-p.half[i] - p.o[i]) * inv, tb = (p.half[i] - p.o[i]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return kInf;
      }
      return t0 > near ? t0 : kInf;
    }
    case Kind::kCylinder: {
      const double da = d.dot(p.a);
      const Vec3 dp = d - da * p.a;
      const double A = dp.squaredNorm(), B = p.o.dot(dp);
      double t0 = -kInf, t1 = kInf;
      if (A < 1e-18) {
        if (p.c > 0.0) return kInf;
      } else {
        const double disc = B * B - A * p.c;
        if (disc < 0.0) return kInf;
        const double sq = std::sqrt(disc);
        t0 = (-B - sq) / A;
        t1 = (-B + sq) / A;
      }
      if (std::abs(da) < 1e-15) {
        if (p.oa < 0.0 || p.oa > p.h) return kInf;
      } else {
        double ta = (0.0 - p.oa) / da, tb = (p.h - p.oa) / da;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 > t1) return kInf;
      return t0 > near ? t0 : kInf;
    }
    case Kind::kCapsule: {
      double best = kInf;
      const double da = d.dot(p.a);
      const Vec3 dp = d - da * p.a;
      const double A = dp.squaredNorm(), B = p.o.dot(dp);
      if (A > 1e-18) {
        const double disc = B * B - A * p.c;
        if (disc < 0.0) return kInf;  // misses the infinite cylinder, hence the capsule
        const double t = (-B - std::sqrt(disc)) / A;
        const double s = p.oa + t * da;
        if (t > near && s >= 0.0 && s <= p.h) return t;  // side entry is the first entry
      }
      best = std::min(best, sphere_entry(d, dd, p.p0, p.r, near));
      best = std::min(best, sphere_entry(d, dd, p.p1, p.r, near));
      return best;
    }
    case Kind::kEllipsoid: {
      const Vec3 dl = p.M * d;
      const double A = dl.squaredNorm(), B = p.o.dot(dl);
      const double disc = B * B - A * p.c;
      if (disc < 0.0) return kInf;
      const double t = (-B - std::sqrt(disc)) / A;
      return t > near ? t : kInf;
    }
  }
  return kInf;
}

// Outward unit normal (optical frame) at the hit point x on the primitive.
Vec3 normal_at(const Prim& p, const Vec3& x) {
  switch (p.kind) {
    case Kind::kBox: {
      const Vec3 q = p.M * x + p.normal_o;
      int axis = 0;
      double best = -kInf;
      for (int i = 0; i < 3; ++i) {
        const double f = p.normal_half[i] > 0.0 ? std::abs(q[i]) / p.normal_half[i] : kInf;
        if (f > best) best = f, axis = i;
      }
      return (q[axis] >= 0.0 ? 1.0 : -1.0) * p.M.row(axis).transpose();
    }
    case Kind::kCylinder: {
      const Vec3 rel = x - p.p0;
      const double s = rel.dot(p.a);
      const Vec3 radial = rel - s * p.a;
      const double dr = std::abs(radial.norm() - p.r);
      const double dz = std::min(std::abs(s), std::abs(s - p.h));
      if (dz < dr) return s < 0.5 * p.h ? Vec3(-p.a) : p.a;
      return radial.normalized();
    }
    case Kind::kCapsule: {
      const double s = std::clamp((x - p.p0).dot(p.a), 0.0, p.h);
      return (x - (p.p0 + s * p.a)).normalized();
    }
    case Kind::kEllipsoid: {
      const Vec3 q = p.M * x + p.o;
      return (p.M.transpose() * q).normalized();
    }
  }
  return Vec3::UnitZ();
}

// Fraction of [a, b] covered by stripes of width g centred on multiples of the period.
double stripe_coverage(double a, double b, double period, double g) {
  const double inv_period = 1.0 / period;
  // Common case: [a, b] is narrower than the gap between stripes, so it meets at most the one
  // nearest its centre.
  if (b - a <= period - g) {
    const double centre = fast_floor(0.5 * (a + b) * inv_period + 0.5) * period;
    const double overlap = std::min(b, centre + 0.5 * g) - std::max(a, centre - 0.5 * g);
    return overlap > 0.0 ? overlap / (b - a) : 0.0;
  }
  auto F = [&](double x) {
    const double y = x + 0.5 * g;
    const double k = fast_floor(y * inv_period);
    return k * g + std::min(y - k * period, g);
  };
  return std::clamp((F(b) - F(a)) / (b - a), 0.0, 1.0);
}

// Fabric: trilinear value noise on cells of size `cell` (in [−1, 1]) plus a finer grain at a third
// of the cell (±0.35), both hashes of the map point's cell.
inline double lattice(int64_t i, int64_t j, int64_t k) {
  return uniform01(mix(static_cast<uint64_t>(i) * 0x9e3779b97f4a7c15ull ^
                       static_cast<uint64_t>(j) * 0xc2b2ae3d27d4eb4full ^
                       static_cast<uint64_t>(k) * 0x165667b19e3779f9ull)) *
             2.0 -
         1.0;
}
float cloth_noise(const Vec3& pm, double cell) {
  const Vec3 q = pm / cell;
  const double fx = fast_floor(q.x()), fy = fast_floor(q.y()), fz = fast_floor(q.z());
  const int64_t i = static_cast<int64_t>(fx), j = static_cast<int64_t>(fy),
                k = static_cast<int64_t>(fz);
  auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double tx = smooth(q.x() - fx), ty = smooth(q.y() - fy), tz = smooth(q.z() - fz);
  double acc = 0.0;
  for (int c = 0; c < 8; ++c) {
    const double w =
        ((c & 1) ? tx : 1.0 - tx) * ((c & 2) ? ty : 1.0 - ty) * ((c & 4) ? tz : 1.0 - tz);
    acc += w * lattice(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
  }
  const Vec3 g = 3.0 * q;
  acc += 0.35 * lattice(static_cast<int64_t>(fast_floor(g.x())),
                        static_cast<int64_t>(fast_floor(g.y())),
                        static_cast<int64_t>(fast_floor(g.z())) + 7777);
  return static_cast<float>(acc);
}

struct Scene {
  const RenderWorld* world;
  const std::vector<Solid>* people_solids;
  std::vector<Prim> prims;
  std::vector<int> tile_start, tile_items;  // CSR: prims of tile k at [start[k], start[k+1])
  int tiles_x = 0, tile_px = 16;
  bool floor = false;
  Vec3 floor_n;          // floor normal in the optical frame
  double floor_h = 0.0;  // n·x = floor_h on the floor
  Isometry3 map_T_cam;
  const Solid& solid(int i) const {
    const int n = static_cast<int>(world->solids.size());
    return i < n ? world->solids[i] : (*people_solids)[i - n];
  }
};

struct Hit {
  double t = kInf;
  int prim = kNone;
};

inline Hit trace(const Scene& sc, int tile, const Vec3& d, double near) {
  Hit hit;
  const double dd = d.squaredNorm();
  if (sc.floor) {
    const double nd = sc.floor_n.dot(d);
    if (nd < -1e-15) {
      const double t = sc.floor_h / nd;
      if (t > near) hit.t = t, hit.prim = kFloor;
    }
  }
  for (int k = sc.tile_start[tile]; k < sc.tile_start[tile + 1]; ++k) {
    const Prim& p = sc.prims[sc.tile_items[k]];
    if (p.z_min >= hit.t) break;
    const double t = intersect(p, d, dd, near);
    if (t < hit.t) hit.t = t, hit.prim = sc.tile_items[k];
  }
  return hit;
}

struct Shaded {
  float r, g, b;
};

Shaded shade(const Scene& sc, const RgbParams& rp, const PinholeIntrinsics& K, const Vec3& d,
             const Hit& hit, const Vec3& light_cam, double* cos_incidence) {
  if (hit.prim == kNone) {
    *cos_incidence = 0.0;
    return {rp.background.r, rp.background.g, rp.background.b};
  }
  const Vec3 x = hit.t * d;
  Vec3 n;
  const Material* m;
  bool person = false;
  if (hit.prim == kFloor) {
    n = sc.floor_n;
    m = &sc.world->floor_material;
  } else {
    const Prim& p = sc.prims[hit.prim];
    n = normal_at(p, x);
    m = p.material;
    person = p.label != 0;
  }
  const Vec3 dn = d.normalized();
  double cn = n.dot(dn);
  if (cn > 0.0) n = -n, cn = -cn;  // the side facing the camera
  *cos_incidence = -cn;
  float gain = 1.0f;
  if (m->pattern == Material::Pattern::kTiles) {
    const Vec3 pm = sc.map_T_cam * x;
    const double ts = m->tile_size_m;
    const int64_t ix = static_cast<int64_t>(fast_floor(pm.x() / ts));
    const int64_t iy = static_cast<int64_t>(fast_floor(pm.y() / ts));
    const double j = uniform01(mix(static_cast<uint64_t>(ix) * 0x9e3779b97f4a7c15ull ^
                                   static_cast<uint64_t>(iy) * 0xc2b2ae3d27d4eb4full)) *
                         2.0 -
                     1.0;
    gain *= 1.0f + m->tile_jitter * static_cast<float>(j);
    // Box-filtered grout over the pixel's footprint on the floor.
    const double w = std::max(1e-6, x.z() / K.fx / std::max(0.15, -cn));
    const double cx = stripe_coverage(pm.x() - 0.5 * w, pm.x() + 0.5 * w, ts, m->grout_width_m);
    const double cy = stripe_coverage(pm.y() - 0.5 * w, pm.y() + 0.5 * w, ts, m->grout_width_m);
    const double cov = cx + cy - cx * cy;
    gain *= 1.0f - m->grout_darkening * static_cast<float>(cov);
  }
  double ambient = rp.ambient;
  if (m->pattern == Material::Pattern::kCloth || person) {
    const Vec3 pm = sc.map_T_cam * x;
    if (m->pattern == Material::Pattern::kCloth)
      gain *= 1.0f + m->cloth_amplitude * cloth_noise(pm, m->cloth_scale_m);
    if (person) {
      // Hemispherical ambient (sky above, floor below) and occlusion by the floor near it.
      const double nz = sc.map_T_cam.linear().row(2).dot(n);
      ambient *= (0.8 + 0.2 * nz) * (1.0 - 0.45 * std::exp(-(pm.z() - sc.world->floor_z_m) * 12.0));
    }
  }
  const double nl = n.dot(light_cam);
  const double lambert =
      m->wrap > 0.f ? std::max(0.0, (nl + m->wrap) / (1.0 + m->wrap)) : std::max(0.0, nl);
  const float light =
      static_cast<float>(ambient + rp.key_intensity * lambert + rp.fill_intensity * -cn) * gain;
  return {m->albedo.r * light, m->albedo.g * light, m->albedo.b * light};
}

void check_pose(const Isometry3& T) {
  const Eigen::Matrix3d R = T.linear();
  check(T.matrix().allFinite(), "render", "map_T_camera must be finite");
  check((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0,
        "render", "map_T_camera's rotation must be orthonormal with determinant +1");
}

// ---------------------------------------------------------------- the frame's scene

// The solids of every person, person by person, in the order given.
std::vector<Solid> people_solids_of(const std::vector<RenderPerson>& people,
                                    const BodyParams& body_params) {
  std::vector<Solid> people_solids;
  for (const RenderPerson& person : people) {
    std::vector<Solid> body = person_body(person, body_params);
    people_solids.insert(people_solids.end(), body.begin(), body.end());
  }
  return people_solids;
}

// What culling needs of the camera: intrinsics, the map → optical transform and the near plane.
struct CullView {
  const PinholeIntrinsics& K;
  Isometry3 cam_T_map;
  double near;
};

// Adds `shape` (solid i or a piece of it) as a primitive, with its screen rectangle in `rects`,
// when its bounding box is in view; a piece takes its normals from the whole box `whole`.
void add_prim(const Shape& shape, int i, const Prim* whole, const CullView& view, Scene* sc,
              std::vector<Rect>* rects) {
  const Isometry3& cam_T_map = view.cam_T_map;
  const Obb box = bounding_box(shape);
  const Obb box_cam{cam_T_map * box.c, cam_T_map.linear() * box.R, box.h};
  Rect r;
  double z_min;
  if (!project_box(box_cam, view.K, view.near, &r, &z_min)) return;
  Prim p = make_prim(shape, i, cam_T_map);
  if (whole) p.normal_o = whole->normal_o, p.normal_half = whole->normal_half;
  p.label = sc->solid(i).label;
  p.material = &sc->solid(i).material;
  p.z_min = z_min;
  sc->prims.push_back(p);
  rects->push_back(r);
}

// Adds solid i. Long boxes (walls) are cut into pieces of at most kPieceM along their long sides,
// so that each piece's screen rectangle and nearest depth are tight (the union is the same solid;
// normals come from the whole box, so the cuts leave no trace).
void add_solid(int i, const CullView& view, Scene* sc, std::vector<Rect>* rects) {
  const Shape& shape = sc->solid(i).shape;
  const auto* box = std::get_if<OrientedBox>(&shape);
  constexpr double kPieceM = 1.5;
  int n[3] = {1, 1, 1};
  if (box)
    for (int a = 0; a < 3; ++a)
      n[a] = std::clamp(static_cast<int>(std::ceil(2.0 * box->half_extents_m[a] / kPieceM)), 1, 32);
  if (n[0] * n[1] * n[2] == 1) {
    add_prim(shape, i, nullptr, view, sc, rects);
    return;
  }
  const Prim whole = make_prim(shape, i, view.cam_T_map);
  for (int a = 0; a < n[0]; ++a)
    for (int b = 0; b < n[1]; ++b)
      for (int c = 0; c < n[2]; ++c) {
        OrientedBox piece = *box;
        const int idx[3] = {a, b, c};
        Vec3 offset;
        for (int k = 0; k < 3; ++k) {
          piece.half_extents_m[k] = box->half_extents_m[k] / n[k];
          offset[k] = -box->half_extents_m[k] + (2 * idx[k] + 1) * piece.half_extents_m[k];
        }
        piece.centre_m = box->centre_m + box->map_R_box * offset;
        add_prim(piece, i, &whole, view, sc, rects);
      }
}

// Bins the primitives into the n_tiles tiles their rectangles overlap (CSR tile_start /
// tile_items), each tile's list ordered by nearest depth z_min.
void bin_into_tiles(const std::vector<Rect>& rects, int n_tiles, Scene* sc) {
  const int T = sc->tile_px;
  std::vector<int> order(sc->prims.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return sc->prims[a].z_min < sc->prims[b].z_min; });
  std::vector<int> count(n_tiles + 1, 0);
  for (int i : order)
    for (int ty = rects[i].v0 / T; ty <= rects[i].v1 / T; ++ty)
      for (int tx = rects[i].u0 / T; tx <= rects[i].u1 / T; ++tx) ++count[ty * sc->tiles_x + tx];
  sc->tile_start.assign(n_tiles + 1, 0);
  for (int k = 0; k < n_tiles; ++k) sc->tile_start[k + 1] = sc->tile_start[k] + count[k];
  sc->tile_items.resize(sc->tile_start[n_tiles]);
  std::vector<int> fill(sc->tile_start.begin(), sc->tile_start.end() - 1);
  for (int i : order)
    for (int ty = rects[i].v0 / T; ty <= rects[i].v1 / T; ++ty)
      for (int tx = rects[i].u0 / T; tx <= rects[i].u1 / T; ++tx)
        sc->tile_items[fill[ty * sc->tiles_x + tx]++] = i;
}

// The scene seen from map_T_camera: the floor plane in the optical frame, and the solids culled
// and binned into tiles of tile_px.
Scene build_scene(const RenderWorld& world, const std::vector<Solid>& people_solids,
                  const PinholeIntrinsics& K, const Isometry3& map_T_camera,
                  const RenderParams& params) {
  Scene sc;
  sc.world = &world;
  sc.people_solids = &people_solids;
  sc.map_T_cam = map_T_camera;
  // Floor z = floor_z in the optical frame: n·x = floor_h with n = Rᵀ e_z (seen from above).
  sc.floor_n = map_T_camera.linear().transpose() * Vec3::UnitZ();
  sc.floor_h = world.floor_z_m - map_T_camera.translation().z();
  sc.floor = world.floor && sc.floor_h < 0.0;

  const int T = params.tile_px;
  sc.tile_px = T;
  sc.tiles_x = (K.width + T - 1) / T;
  const int tiles_y = (K.height + T - 1) / T;
  const CullView view{K, map_T_camera.inverse(Eigen::Isometry), params.near_m};
  const int n_solids = static_cast<int>(world.solids.size() + people_solids.size());
  std::vector<Rect> rects;
  for (int i = 0; i < n_solids; ++i) add_solid(i, view, &sc, &rects);
  bin_into_tiles(rects, sc.tiles_x * tiles_y, &sc);
  return sc;
}

// ---------------------------------------------------------------- the pixel passes

// A frame of K's size stamped stamp_s: depth NaN (no return), labels 0, colours to be written.
perception::RgbdFrame empty_frame(const PinholeIntrinsics& K, const Isometry3& map_T_camera,
                                  double stamp_s) {
  perception::RgbdFrame frame;
  frame.rgb_stamp_s = frame.depth_stamp_s = stamp_s;
  frame.intrinsics = K;
  frame.map_T_camera = map_T_camera;
  frame.rgb = perception::RgbImage(K.width, K.height);
  frame.depth_m =
      perception::DepthImage(K.width, K.height, std::numeric_limits<float>::quiet_NaN());
  frame.truth_instances = perception::LabelImage(K.width, K.height, 0);
  return frame;
}

// Per-pixel scratch of the primary pass: exact depth z, cos of incidence, the solid hit.
struct PixelBuffers {
  float* z_exact;
  float* cos_inc;
  int* prim_of;
};

// Scratch for n pixels, kept between calls of a thread (fresh pages cost more than the work).
// (OpenMP workers see their own thread_local objects: only pointers go into the loops.)
PixelBuffers pixel_scratch(size_t n) {
  thread_local std::vector<float> z_buffer, cos_buffer;
  thread_local std::vector<int> prim_buffer;
  z_buffer.resize(n);
  cos_buffer.resize(n);
  prim_buffer.resize(n);
  return {z_buffer.data(), cos_buffer.data(), prim_buffer.data()};
}

// What shading a pixel needs: the scene, camera rays, the key light and the RGB writer.
struct PixelShader {
  const Scene& sc;
  const RgbParams& rp;
  const PinholeIntrinsics& K;
  double near;
  Vec3 light_cam;  // towards the key light, in the optical frame
  double inv_fx, inv_fy;
  float sigma_rgb;
  uint64_t frame_key;
  uint8_t* rgb_out;  // the frame's rgb data, 3 bytes per pixel

  // Ray t·d through image point (u, v); d_z = 1, so t is the depth.
  Vec3 ray(double u, double v) const { return Vec3((u - K.cx) * inv_fx, (v - K.cy) * inv_fy, 1.0); }
  // Writes colour c of pixel i as 0–255 levels plus its colour noise (σ = sigma_rgb).
  void put_rgb(size_t i, const Shaded& c) const {
    const float x[3] = {c.r, c.g, c.b};
    const uint64_t h = sigma_rgb > 0.f ? key(frame_key, i, 1) : 0;
    for (int ch = 0; ch < 3; ++ch) {
      float y = 255.0f * x[ch] + 0.5f;
      if (sigma_rgb > 0.f) y += sigma_rgb * colour_noise(h, ch);
      rgb_out[3 * i + ch] = static_cast<uint8_t>(std::clamp(y, 0.0f, 255.0f));
    }
  }
};

// One ray per pixel centre, tile by tile: the colour, the truth label, and into `buf` the exact
// depth, cos of incidence and solid hit (also the depth image itself when exact_depth).
void trace_pixels(const PixelShader& px, bool exact_depth, const PixelBuffers& buf,
                  perception::RgbdFrame* frame) {
  const Scene& sc = px.sc;
  const int W = px.K.width, H = px.K.height, T = sc.tile_px;
  const int n_tiles = static_cast<int>(sc.tile_start.size()) - 1;
  float* const z_exact = buf.z_exact;
  float* const cos_inc = buf.cos_inc;
  int* const prim_of = buf.prim_of;
  float* const depth_out = frame->depth_m.data.data();
  uint16_t* const labels_out = frame->truth_instances.data.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int tile = 0; tile < n_tiles; ++tile) {
    const int tx = tile % sc.tiles_x, ty = tile / sc.tiles_x;
    for (int v = ty * T; v < std::min(H, (ty + 1) * T); ++v)
      for (int u = tx * T; u < std::min(W, (tx + 1) * T); ++u) {
        const Vec3 d = px.ray(u + 0.5, v + 0.5);
        const Hit hit = trace(sc, tile, d, px.near);
        const size_t i = static_cast<size_t>(v) * W + u;
        double ci;
        px.put_rgb(i, shade(sc, px.rp, px.K, d, hit, px.light_cam, &ci));
        const float z = std::isfinite(hit.t) ? static_cast<float>(hit.t)
                                             : std::numeric_limits<float>::quiet_NaN();
        z_exact[i] = z;
        if (exact_depth) depth_out[i] = z;
        cos_inc[i] = static_cast<float>(ci);
        prim_of[i] = hit.prim >= 0 ? sc.prims[hit.prim].solid : hit.prim;  // solid, for AA
        labels_out[i] = hit.prim >= 0 ? sc.prims[hit.prim].label : 0;
      }
  }
}

// Silhouette pixels (a 4-neighbour sees another solid, not just another piece of the same
// wall): the mean colour of 4 sub-pixel rays.
void antialias_silhouettes(const PixelShader& px, const int* prim_of) {
  const Scene& sc = px.sc;
  const int W = px.K.width, H = px.K.height, T = sc.tile_px;
#pragma omp parallel for schedule(dynamic, 4)
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const int me = prim_of[i];
      const bool edge = (u > 0 && prim_of[i - 1] != me) || (u + 1 < W && prim_of[i + 1] != me) ||
                        (v > 0 && prim_of[i - W] != me) || (v + 1 < H && prim_of[i + W] != me);
      if (!edge) continue;
      const int tile = (v / T) * sc.tiles_x + u / T;
      Shaded c{0.f, 0.f, 0.f};
      for (int s = 0; s < 4; ++s) {
        const Vec3 d = px.ray(u + 0.25 + 0.5 * (s & 1), v + 0.25 + 0.5 * (s >> 1));
        double ci;
        const Shaded sh = shade(sc, px.rp, px.K, d, trace(sc, tile, d, px.near), px.light_cam, &ci);
        c.r += 0.25f * sh.r, c.g += 0.25f * sh.g, c.b += 0.25f * sh.b;
      }
      px.put_rgb(i, c);
    }
}

// σ_z(z, θ) = a + b·(z − z₀)² + c·θ²/(√z·(π/2 − θ)²) for cos θ = cos_theta (the grazing term only
// from 8° on: below, it is < 1e-6 m).
double depth_sigma_m(const DepthNoiseParams& dp, double z, double cos_theta) {
  const double dz = z - dp.sigma_offset_m;
  double sigma = dp.sigma_base_m + dp.sigma_quadratic_per_m * dz * dz;
  if (dp.sigma_angle_m > 0.0 && cos_theta < 0.99) {
    const double theta = acos_01(cos_theta);
    const double graze = M_PI / 2 - theta;
    sigma += dp.sigma_angle_m * theta * theta / (std::sqrt(z) * std::max(graze * graze, 1e-6));
  }
  return sigma;
}

// The depth sensor model over the exact depths into depth_out (left NaN for no return): outside
// the range or the incidence limit, at depth edges and at random none; else z + σ_z·n, then
// optionally disparity quantisation.
void apply_depth_noise(const DepthNoiseParams& dp, const PixelBuffers& buf, int W, int H,
                       uint64_t frame_key, float* depth_out) {
  const float* const z_exact = buf.z_exact;
  const float* const cos_inc = buf.cos_inc;
  const double fb = dp.disparity_focal_px * dp.disparity_baseline_m;
  const double cos_max_incidence = std::cos(dp.max_incidence_rad);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const double z = z_exact[i];
      if (!std::isfinite(z)) continue;
      if (z < dp.min_range_m || z > dp.max_range_m) continue;
      const double cos_theta = std::clamp(static_cast<double>(cos_inc[i]), 0.0, 1.0);
      if (cos_theta < cos_max_incidence) continue;
      // An edge: a 4-neighbour without a return or with a depth step (NaN compares false).
      const float jump = static_cast<float>(dp.edge_jump_m), zf = static_cast<float>(z);
      auto smooth = [&](size_t j) { return std::abs(z_exact[j] - zf) <= jump; };
      const bool edge = (u > 0 && !smooth(i - 1)) || (u + 1 < W && !smooth(i + 1)) ||
                        (v > 0 && !smooth(i - W)) || (v + 1 < H && !smooth(i + W));
      const uint64_t h = key(frame_key, i, 5);
      const double u_edge = static_cast<double>(h >> 32) * 0x1.0p-32;
      const double u_random = static_cast<double>(h & 0xffffffffull) * 0x1.0p-32;
      if (edge && u_edge < dp.edge_dropout_probability) continue;
      if (u_random < dp.random_dropout_probability) continue;
      double zn = z + depth_sigma_m(dp, z, cos_theta) * normal12(key(frame_key, i, 4));
      if (dp.quantise && zn > 0.0) {
        const double disp =
            static_cast<double>(static_cast<int64_t>(fb / zn / dp.disparity_step_px + 0.5)) *
            dp.disparity_step_px;
        if (!(disp > 0.0)) continue;
        zn = fb / disp;
      }
      if (zn < dp.min_range_m || zn > dp.max_range_m) continue;
      depth_out[i] = static_cast<float>(zn);
    }
}

}  // namespace

void DepthNoiseParams::validate() const {
  const std::string w = "DepthNoiseParams";
  check_non_negative(sigma_base_m, w, "sigma_base_m");
  check_non_negative(sigma_quadratic_per_m, w, "sigma_quadratic_per_m");
  check_non_negative(sigma_offset_m, w, "sigma_offset_m");
  check_non_negative(sigma_angle_m, w, "sigma_angle_m");
  check_positive(disparity_focal_px, w, "disparity_focal_px");
  check_positive(disparity_baseline_m, w, "disparity_baseline_m");
  check_positive(disparity_step_px, w, "disparity_step_px");
  check_non_negative(min_range_m, w, "min_range_m");
  check(max_range_m > min_range_m, w, "max_range_m must exceed min_range_m");
  check(max_incidence_rad > 0.0 && max_incidence_rad <= M_PI / 2, w,
        "max_incidence_rad must be in (0, π/2]");
  check_positive(edge_jump_m, w, "edge_jump_m");
  check(edge_dropout_probability >= 0 && edge_dropout_probability <= 1, w,
        "edge_dropout_probability must be in [0, 1]");
  check(random_dropout_probability >= 0 && random_dropout_probability <= 1, w,
        "random_dropout_probability must be in [0, 1]");
}

void RgbParams::validate() const {
  check(key_light_direction.allFinite() && key_light_direction.norm() > 0, "RgbParams",
        "key_light_direction must be finite and non-zero");
  check_non_negative(key_intensity, "RgbParams", "key_intensity");
  check_non_negative(fill_intensity, "RgbParams", "fill_intensity");
  check_non_negative(ambient, "RgbParams", "ambient");
  check_non_negative(noise_sigma, "RgbParams", "noise_sigma");
}

RenderParams RenderParams::exact() {
  RenderParams p;
  p.depth.enabled = false;
  p.rgb.noise_sigma = 0.0;
  p.rgb.antialias = false;
  return p;
}

void RenderParams::validate() const {
  depth.validate();
  rgb.validate();
  check_positive(near_m, "RenderParams", "near_m");
  check(tile_px >= 4 && tile_px <= 256, "RenderParams", "tile_px must be in [4, 256]");
}

perception::RgbdFrame render(const RenderWorld& world, const std::vector<RenderPerson>& people,
                             const PinholeIntrinsics& K, const Isometry3& map_T_camera,
                             double stamp_s, const RenderParams& params, uint64_t seed) {
  K.validate("render: intrinsics");
  check_pose(map_T_camera);
  check(std::isfinite(stamp_s), "render", "stamp_s must be finite");
  params.validate();
  world.validate();
  const std::vector<Solid> people_solids = people_solids_of(people, params.body);
  const Scene sc = build_scene(world, people_solids, K, map_T_camera, params);

  perception::RgbdFrame frame = empty_frame(K, map_T_camera, stamp_s);
  const PixelBuffers buf = pixel_scratch(static_cast<size_t>(K.width) * K.height);
  const RgbParams& rp = params.rgb;
  const uint64_t frame_key = mix(seed ^ 0x5851f42d4c957f2dull);
  const PixelShader px{
      .sc = sc,
      .rp = rp,
      .K = K,
      .near = params.near_m,
      .light_cam = map_T_camera.linear().transpose() * rp.key_light_direction.normalized(),
      .inv_fx = 1.0 / K.fx,
      .inv_fy = 1.0 / K.fy,
      .sigma_rgb = static_cast<float>(rp.noise_sigma),
      .frame_key = frame_key,
      .rgb_out = frame.rgb.data.data()};
  const bool exact_depth = !params.depth.enabled;
  trace_pixels(px, exact_depth, buf, &frame);
  if (rp.antialias) antialias_silhouettes(px, buf.prim_of);
  if (!exact_depth) {
    apply_depth_noise(params.depth, buf, K.width, K.height, frame_key, frame.depth_m.data.data());
  }
  return frame;
}

}  // namespace rhap::sim
