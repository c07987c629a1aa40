#include "rhap/robot/spherize.h"

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <queue>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/robot/urdf_pose.h"
#include "rhap/robot/urdf_robot.h"

namespace rhap::robot {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using detail::to_pose;

// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee).
double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(num, den);
}

std::vector<Vec3> circle(const Vec3& centre, const Vec3& u, const Vec3& v, double r, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i <= n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    out.push_back(centre + r * (std::cos(t) * u + std::sin(t) * v));
  }
  return out;
}

void add_polyline(const std::vector<Vec3>& pts, std::vector<std::pair<Vec3, Vec3>>* out) {
  for (size_t i = 1; i < pts.size(); ++i) out->push_back({pts[i - 1], pts[i]});
}

// Unit directions spread evenly over the sphere (Fibonacci lattice).
std::vector<Vec3> fibonacci_directions(int n) {
  std::vector<Vec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

void link_bounds(const LinkGeometry& g, Vec3* lo, Vec3* hi) {
  *lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  for (const CollisionShape& s : g.shapes) {
    Vec3 a, b;
    s.bounds(&a, &b);
    *lo = lo->cwiseMin(a);
    *hi = hi->cwiseMax(b);
  }
}

std::string exact(double v) { return format_exact(v); }

}  // namespace

// ---- shapes ----

double CollisionShape::signed_distance(const Vec3& p_link) const {
  const Vec3 p = pose.inverse() * p_link;
  switch (kind) {
    case Kind::kBox: {
      const Vec3 q = p.cwiseAbs() - 0.5 * size_m;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case Kind::kCylinder: {
      const double dx = std::hypot(p.x(), p.y()) - radius_m;
      const double dz = std::abs(p.z()) - 0.5 * length_m;
      return std::hypot(std::max(dx, 0.0), std::max(dz, 0.0)) + std::min(std::max(dx, dz), 0.0);
    }
    case Kind::kSphere:
      return p.norm() - radius_m;
    case Kind::kMesh: {
      double d2 = std::numeric_limits<double>::infinity();
      double winding = 0.0;
      for (const Triangle& t : triangles) {
        d2 = std::min(d2, (closest_on_triangle(p, t.a, t.b, t.c) - p).squaredNorm());
        winding += solid_angle(t.a - p, t.b - p, t.c - p);
      }
      const double d = std::sqrt(d2);
      return std::abs(winding) >= 2.0 * std::numbers::pi ? -d : d;  // |w| = |Σ Ω| / 4π ≥ ½
    }
  }
  return 0.0;
}

void CollisionShape::bounds(Vec3* lo, Vec3* hi) const {
  *lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  auto add = [&](const Vec3& p) {
    const Vec3 q = pose * p;
    *lo = lo->cwiseMin(q);
    *hi = hi->cwiseMax(q);
  };
  if (kind == Kind::kSphere) {
    *lo = pose.translation() - Vec3::Constant(radius_m);
    *hi = pose.translation() + Vec3::Constant(radius_m);
    return;
  }
  if (kind == Kind::kMesh) {
    for (const Triangle& t : triangles) {
      add(t.a);
      add(t.b);
      add(t.c);
    }
    return;
  }
  const Vec3 h = kind == Kind::kBox ? Vec3(0.5 * size_m) : Vec3(radius_m, radius_m, 0.5 * length_m);
  for (int i = 0; i < 8; ++i) {
    add(Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  }
}

std::vector<std::pair<Vec3, Vec3>> CollisionShape::outline() const {
  std::vector<std::pair<Vec3, Vec3>> out;
  switch (kind) {
    case Kind::kBox: {
      const Vec3 h = 0.5 * size_m;
      auto v = [&](int i) {
        return Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      };
      for (int i = 0; i < 8; ++i) {
        for (int bit : {1, 2, 4}) {
          if (!(i & bit)) out.push_back({v(i), v(i | bit)});
        }
      }
      break;
    }
    case Kind::kCylinder: {
      const double l = 0.5 * length_m;
      for (double z : {-l, l}) {
        add_polyline(circle(Vec3(0, 0, z), Vec3::UnitX(), Vec3::UnitY(), radius_m, 32), &out);
      }
      for (int k = 0; k < 8; ++k) {
        const double t = 2.0 * std::numbers::pi * k / 8;
        const Vec3 r(radius_m * std::cos(t), radius_m * std::sin(t), 0);
        out.push_back({r - Vec3(0, 0, l), r + Vec3(0, 0, l)});
      }
      break;
    }
    case Kind::kSphere:
      add_polyline(circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), radius_m, 48), &out);
      add_polyline(circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), radius_m, 48), &out);
      add_polyline(circle(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), radius_m, 48), &out);
      break;
    case Kind::kMesh:
      for (size_t i = 0; i < triangles.size() && i < 20000; ++i) {
        const Triangle& t = triangles[i];
        out.push_back({t.a, t.b});
        out.push_back({t.b, t.c});
        out.push_back({t.c, t.a});
      }
      break;
  }
  for (auto& [a, b] : out) {
    a = pose * a;
    b = pose * b;
  }
  return out;
}

double LinkGeometry::signed_distance(const Vec3& p_link) const {
  double d = std::numeric_limits<double>::infinity();
  for (const CollisionShape& s : shapes) d = std::min(d, s.signed_distance(p_link));
  return d;
}

// ---- URDF ----

std::vector<LinkGeometry> read_collision_geometry(const std::string& urdf_path) {
  const std::filesystem::path dir = std::filesystem::path(urdf_path).parent_path();
  return parse_collision_geometry(read_text(urdf_path), urdf_path, dir.string());
}

std::vector<LinkGeometry> parse_collision_geometry(const std::string& urdf_xml,
                                                   const std::string& urdf_where,
                                                   const std::string& mesh_dir) {
  // The tree order (and every check of the kinematic tree) from UrdfRobot.
  const UrdfRobot robot = UrdfRobot::parse(urdf_xml, "spheres: []\n", urdf_where, "<none>");
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    throw Error(urdf_where + ": malformed URDF: " + e.what());
  }
  check(model != nullptr, urdf_where, "malformed URDF");
  std::vector<LinkGeometry> out;
  for (const std::string& name : robot.link_names()) {
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    if (!link || link->collision_array.empty()) continue;
    const std::string lw = urdf_where + ": link '" + name + "'";
    LinkGeometry g{name, {}};
    for (size_t k = 0; k < link->collision_array.size(); ++k) {
      const auto& col = link->collision_array[k];
      const std::string cw = lw + " <collision> " + std::to_string(k);
      check(col && col->geometry, cw, "has no <geometry>");
      CollisionShape s;
      s.pose = to_pose(col->origin);
      const urdf::Geometry& geom = *col->geometry;
      switch (geom.type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(geom);
          s.kind = CollisionShape::Kind::kBox;
          s.size_m = Vec3(b.dim.x, b.dim.y, b.dim.z);
          check(s.size_m.allFinite() && s.size_m.minCoeff() > 0, cw, "box size must be positive");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(geom);
          s.kind = CollisionShape::Kind::kCylinder;
          s.radius_m = c.radius;
          s.length_m = c.length;
          check(c.radius > 0 && c.length > 0, cw, "cylinder radius and length must be positive");
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sp = static_cast<const urdf::Sphere&>(geom);
          s.kind = CollisionShape::Kind::kSphere;
          s.radius_m = sp.radius;
          check(sp.radius > 0, cw, "sphere radius must be positive");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(geom);
          s.kind = CollisionShape::Kind::kMesh;
          std::string file = m.filename;
          check(file.rfind("package://", 0) != 0, cw,
                "mesh '" + file +
                    "': package:// URIs are not resolved (no ROS package path); use a path "
                    "relative to the URDF");
          if (file.rfind("file://", 0) == 0) file = file.substr(7);
          std::string ext = std::filesystem::path(file).extension().string();
          std::transform(ext.begin(), ext.end(), ext.begin(),
                         [](unsigned char ch) { return std::tolower(ch); });
          check(ext == ".stl", cw,
                "mesh '" + m.filename + "': unsupported mesh format '" + ext +
                    "' (only .stl is read; convert it, or use box/cylinder/sphere)");
          std::filesystem::path path(file);
          if (path.is_relative() && !mesh_dir.empty())
            path = std::filesystem::path(mesh_dir) / path;
          s.source = path.string();
          try {
            s.triangles = read_stl(s.source);
          } catch (const Error& e) {
            throw Error(cw + ": " + e.what());
          }
          const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
          check(scale.allFinite() && scale.minCoeff() > 0, cw, "mesh scale must be positive");
          for (Triangle& t : s.triangles) {
            t.a = t.a.cwiseProduct(scale);
            t.b = t.b.cwiseProduct(scale);
            t.c = t.c.cwiseProduct(scale);
          }
          break;
        }
        default:
          throw Error(cw + ": unknown geometry type");
      }
      g.shapes.push_back(std::move(s));
    }
    out.push_back(std::move(g));
  }
  check(!out.empty(), urdf_where,
        "no link has <collision> geometry (box, cylinder, sphere or .stl mesh) to fit spheres to");
  return out;
}

// ---- the fit ----

void SpherizeParams::validate(const std::string& where) const {
  check_positive(tolerance_m, where, "tolerance_m");
  check(std::isfinite(target_coverage) && target_coverage > 0 && target_coverage <= 1, where,
        "target_coverage = " + format_number(target_coverage) + " must be in (0, 1]");
  check(max_spheres_per_link >= 1, where, "max_spheres_per_link must be >= 1");
  check(fit_samples >= 8, where, "fit_samples must be >= 8");
  check(coverage_samples >= 1, where, "coverage_samples must be >= 1");
  check(protrusion_directions >= 1, where, "protrusion_directions must be >= 1");
}

Spherizer::Spherizer(SpherizeParams params) : params_(params) { params_.validate(); }

LinkSpheres Spherizer::fit(const LinkGeometry& geometry) const {
  const std::string lw = "link '" + geometry.link + "'";
  check(!geometry.shapes.empty(), lw, "has no collision geometry");
  Vec3 lo, hi;
  link_bounds(geometry, &lo, &hi);
  const Vec3 ext = hi - lo;
  check(ext.allFinite() && ext.minCoeff() > 0, lw, "collision geometry has no volume");
  // Grid of cell centres over the bounding box, spacing ≈ cbrt(V / fit_samples).
  const double h = std::cbrt(ext.prod() / params_.fit_samples);
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(ext[k] / h)));
  std::vector<Vec3> grid;
  for (int i = 0; i < n.x(); ++i) {
    for (int j = 0; j < n.y(); ++j) {
      for (int k = 0; k < n.z(); ++k) {
        grid.push_back(lo + Vec3((i + 0.5) * ext.x() / n.x(), (j + 0.5) * ext.y() / n.y(),
                                 (k + 0.5) * ext.z() / n.z()));
      }
    }
  }
  std::vector<double> sd(grid.size());
  const int n_grid = static_cast<int>(grid.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (int g = 0; g < n_grid; ++g) sd[g] = geometry.signed_distance(grid[g]);
  std::vector<Vec3> points;
  std::vector<double> radius;
  for (int g = 0; g < n_grid; ++g) {
    if (sd[g] < 0) {
      points.push_back(grid[g]);
      radius.push_back(-sd[g] + params_.tolerance_m);
    }
  }
  check(!points.empty(), lw,
        "collision geometry has no interior at the fit resolution (an open or flat mesh?)");
  const int m = static_cast<int>(points.size());
  std::vector<char> covered(m, 0);
  auto gain = [&](int c) {
    const double r2 = radius[c] * radius[c];
    int g = 0;
    for (int i = 0; i < m; ++i) {
      if (!covered[i] && (points[i] - points[c]).squaredNorm() <= r2) ++g;
    }
    return g;
  };
  // Lazy greedy: stale gains are upper bounds (coverage only grows); ties go to the lower index.
  using Entry = std::pair<int, int>;  // (gain, −index)
  std::priority_queue<Entry> heap;
  std::vector<int> initial(m);
#pragma omp parallel for schedule(dynamic, 64)
  for (int c = 0; c < m; ++c) initial[c] = gain(c);
  for (int c = 0; c < m; ++c) heap.push({initial[c], -c});
  LinkSpheres out;
  out.link = geometry.link;
  out.shapes = static_cast<int>(geometry.shapes.size());
  out.interior_samples = m;
  int n_covered = 0;
  const int need = static_cast<int>(std::ceil(params_.target_coverage * m - 1e-9));
  while (n_covered < need && static_cast<int>(out.spheres.size()) < params_.max_spheres_per_link &&
         !heap.empty()) {
    const Entry top = heap.top();
    heap.pop();
    const int c = -top.second;
    const Entry fresh{gain(c), top.second};
    if (fresh.first == 0) continue;
    if (!heap.empty() && fresh < heap.top()) {
      heap.push(fresh);
      continue;
    }
    const double r2 = radius[c] * radius[c];
    for (int i = 0; i < m; ++i) {
      if (!covered[i] && (points[i] - points[c]).squaredNorm() <= r2) {
        covered[i] = 1;
        ++n_covered;
      }
    }
    out.spheres.push_back({points[c], radius[c]});
  }
  measure(geometry, &out);
  return out;
}

std::vector<LinkSpheres> Spherizer::fit(const std::vector<LinkGeometry>& links) const {
  std::vector<LinkSpheres> out;
  for (const LinkGeometry& g : links) out.push_back(fit(g));
  return out;
}

void Spherizer::measure(const LinkGeometry& geometry, LinkSpheres* fit) const {
  Vec3 lo, hi;
  link_bounds(geometry, &lo, &hi);
  // Points drawn in sequence (the same for any thread count), then tested in parallel; the
  // integer counts do not depend on the order of summation.
  Rng rng(params_.seed);
  std::vector<Vec3> samples(params_.coverage_samples);
  for (Vec3& p : samples) {
    const double x = rng.uniform(lo.x(), hi.x()), y = rng.uniform(lo.y(), hi.y());
    p = Vec3(x, y, rng.uniform(lo.z(), hi.z()));
  }
  int64_t inside = 0, covered = 0;
  const int n_samples = params_.coverage_samples;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : inside, covered)
  for (int s = 0; s < n_samples; ++s) {
    const Vec3& p = samples[s];
    if (geometry.signed_distance(p) > 0) continue;
    ++inside;
    for (const FitSphere& b : fit->spheres) {
      if ((p - b.centre_m).squaredNorm() <= b.radius_m * b.radius_m) {
        ++covered;
        break;
      }
    }
  }
  fit->volume_m3 = (hi - lo).prod() * inside / params_.coverage_samples;
  fit->coverage = inside > 0 ? static_cast<double>(covered) / inside : 0.0;
  const std::vector<Vec3> dirs = fibonacci_directions(params_.protrusion_directions);
  std::vector<double> worst(fit->spheres.size(), 0.0);
  const int n_spheres = static_cast<int>(fit->spheres.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < n_spheres; ++k) {
    const FitSphere& b = fit->spheres[k];
    for (const Vec3& u : dirs) {
      worst[k] = std::max(worst[k], geometry.signed_distance(b.centre_m + b.radius_m * u));
    }
  }
  fit->max_protrusion_m = 0.0;
  for (const double w : worst) fit->max_protrusion_m = std::max(fit->max_protrusion_m, w);
}

std::string spheres_yaml(const std::vector<LinkSpheres>& links, const std::string& header,
                         const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << header;
  if (!header.empty() && header.back() != '\n') out << "\n";
  out << "spheres:\n";
  for (const LinkSpheres& l : links) {
    out << "  # " << l.link << ": " << l.spheres.size() << " spheres\n";
    for (const FitSphere& s : l.spheres) {
      out << "  - {link: " << l.link << ", centre: [" << exact(s.centre_m.x()) << ", "
          << exact(s.centre_m.y()) << ", " << exact(s.centre_m.z())
          << "], radius: " << exact(s.radius_m) << "}\n";
    }
  }
  return out.str();
}

}  // namespace rhap::robot
