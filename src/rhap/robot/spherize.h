#pragma once
// Collision spheres fitted to a URDF's <collision> geometry (boxes, cylinders, spheres, STL
// meshes), written in rhap's sphere format (urdf_robot.h) so that `rhap plan --robot X.urdf
// --spheres S.yaml` reads them.
//
// Let G be a link's geometry (the union of its collision shapes) and d(c) ≥ 0 how deep c lies in
// G (−signed distance; the deepest containing shape's depth, a lower bound for the union). The
// ball B(c, d(c) + τ) = B(c, d(c)) ⊕ B(0, τ) with B(c, d(c)) ⊆ G reaches at most τ outside G, so
// every candidate sphere protrudes ≤ τ by construction. The fit samples G's interior on a regular
// grid (points P, candidates c ∈ P with radius d(c) + τ) and covers P by a greedy set cover: it
// takes the candidate covering the most still-uncovered points (ties: the first in grid order),
// until target_coverage of P is covered or max_spheres_per_link are taken (lazy greedy, exact).
// Coverage (the fraction of G's volume inside some sphere) is then estimated by Monte Carlo over
// G's bounding box with a fixed seed, and the protrusion max over the spheres' surface points
// (Fibonacci directions) of G's signed distance.
#include <string>
#include <vector>

#include "rhap/robot/kinematics.h"
#include "rhap/robot/stl.h"

namespace rhap::robot {

struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Pose3 pose = Pose3::Identity();   // the shape frame in the link frame (<collision><origin>)
  Vec3 size_m = Vec3::Zero();       // box: edge lengths along the shape's x, y, z
  double radius_m = 0.0;            // cylinder, sphere
  double length_m = 0.0;            // cylinder, along the shape's z, centred on its origin
  std::vector<Triangle> triangles;  // mesh, in the shape frame (scale applied); closed surface
  std::string source;               // mesh: the file it came from

  // Signed distance (negative inside) of a point in the link frame. Exact for the primitives;
  // meshes: distance to the nearest triangle, inside when the winding number is ≥ ½.
  double signed_distance(const Vec3& p_link) const;
  // Axis-aligned bounds in the link frame (cylinders: of their bounding box).
  void bounds(Vec3* lo, Vec3* hi) const;
  // Outline segments in the link frame, for pictures (box edges, cylinder rims and sides, three
  // great circles of a sphere, mesh triangle edges).
  std::vector<std::pair<Vec3, Vec3>> outline() const;
};

struct LinkGeometry {
  std::string link;
  std::vector<CollisionShape> shapes;
  // The union's signed distance: min over the shapes (exact outside, a bound inside).
  double signed_distance(const Vec3& p_link) const;
};

// Every link's <collision> geometry, links in the tree order of UrdfRobot::link_names(), links
// without <collision> left out. Mesh files are resolved relative to `mesh_dir` ("file://" is
// stripped; "package://" URIs are refused); only .stl meshes are read. Throws rhap::Error naming
// the URDF and the link: malformed URDF, no link with <collision> geometry, a mesh that is not
// .stl or cannot be read.
std::vector<LinkGeometry> read_collision_geometry(const std::string& urdf_path);
std::vector<LinkGeometry> parse_collision_geometry(const std::string& urdf_xml,
                                                   const std::string& urdf_where,
                                                   const std::string& mesh_dir);

struct SpherizeParams {
  double tolerance_m = 0.02;         // τ: no sphere reaches further than this outside the geometry
  double target_coverage = 0.98;     // stop once this fraction of the interior samples is covered
  int max_spheres_per_link = 64;     // ... or once this many spheres are taken
  int fit_samples = 8000;            // grid points over each link's bounding box for the fit
  int coverage_samples = 100000;     // Monte-Carlo points over the bounding box for the coverage
  int protrusion_directions = 1000;  // surface points per sphere for the measured protrusion
  uint64_t seed = 1;                 // of the Monte-Carlo coverage estimate
  // Throws rhap::Error naming `where` and the parameter.
  void validate(const std::string& where = "spherize") const;
};

struct FitSphere {
  Vec3 centre_m = Vec3::Zero();  // in the link frame
  double radius_m = 0.0;
};

struct LinkSpheres {
  std::string link;
  int shapes = 0;
  std::vector<FitSphere> spheres;
  double volume_m3 = 0.0;         // Monte-Carlo estimate of the geometry's volume
  double coverage = 0.0;          // fraction of that volume inside some sphere (Monte Carlo)
  double max_protrusion_m = 0.0;  // measured: how far any sphere reaches outside the geometry
  int interior_samples = 0;       // fit grid points inside the geometry
};

// Fit: interior grid points P of G, candidates B(c, d(c) + τ) for c ∈ P (d: depth in G), so each
// protrudes ≤ τ; greedy set cover of P (most uncovered points first) until target_coverage·|P|
// or max_spheres_per_link. Measured: coverage = |MC ∩ G ∩ ∪B| / |MC ∩ G|, protrusion = max sd_G.
class Spherizer {
 public:
  explicit Spherizer(SpherizeParams params = {});
  // Throws rhap::Error naming the link when its geometry has no interior at the fit resolution.
  LinkSpheres fit(const LinkGeometry& geometry) const;
  std::vector<LinkSpheres> fit(const std::vector<LinkGeometry>& links) const;
  // Coverage and protrusion of given spheres (fills volume_m3, coverage, max_protrusion_m).
  void measure(const LinkGeometry& geometry, LinkSpheres* fit) const;
  const SpherizeParams& params() const { return params_; }

 private:
  SpherizeParams params_;
};

// rhap's sphere YAML for the fits: `comment` lines (prefixed "# "), then `header` verbatim (YAML
// keys such as name, base, joints; may be empty), then `spheres:` (numbers printed exactly).
std::string spheres_yaml(const std::vector<LinkSpheres>& links, const std::string& header,
                         const std::string& comment = {});

}  // namespace rhap::robot
