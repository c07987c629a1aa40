// Sphere fitting to URDF collision geometry (robot/spherize.h), the STL reader, and cuRobo-style
// collision-sphere YAML read beside rhap's own format (robot/urdf_robot.h).
#include "rhap/robot/spherize.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "rhap/core/error.h"
#include "rhap/robot/urdf_robot.h"
#include "robot/robot_test_models.h"

namespace rhap::robot {
namespace {

// Expects `f` to throw rhap::Error whose message contains every fragment.
template <typename F>
void expect_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no error (wanted '" << fragments.front() << "')";
  } catch (const Error& e) {
    for (const auto& s : fragments) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos)
          << "message '" << e.what() << "' lacks '" << s << "'";
    }
  }
}

std::string one_link_urdf(const std::string& collision) {
  return R"(<?xml version="1.0"?>
<robot name="one">
  <link name="root"/>
  <link name="body">
    <collision>)" +
         collision + R"(</collision>
  </link>
  <joint name="j" type="revolute">
    <parent link="root"/> <child link="body"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/> <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";
}

LinkGeometry only_link(const std::string& collision, const std::string& mesh_dir = {}) {
  const auto links = parse_collision_geometry(one_link_urdf(collision), "one.urdf", mesh_dir);
  EXPECT_EQ(links.size(), 1u);
  return links.at(0);
}

void expect_within_tolerance(const LinkSpheres& fit, const LinkGeometry& g, double tol) {
  EXPECT_LE(fit.max_protrusion_m, tol + 1e-12);
  for (const FitSphere& s : fit.spheres) {
    // The construction bound: every sphere is its centre's depth plus at most τ.
    EXPECT_LE(s.radius_m + g.signed_distance(s.centre_m), tol + 1e-12);
    EXPECT_LT(g.signed_distance(s.centre_m), 0.0) << "centre outside the geometry";
  }
}

TEST(Spherize, BoxIsCoveredWithoutProtrudingPastTheTolerance) {
  const LinkGeometry g = only_link(
      R"(<origin xyz="0.1 0 0.2" rpy="0 0.3 0"/><geometry><box size="0.4 0.2 0.3"/></geometry>)");
  SpherizeParams p;  // τ = 0.02 m
  const LinkSpheres fit = Spherizer(p).fit(g);
  EXPECT_GE(fit.coverage, 0.95);
  EXPECT_NEAR(fit.volume_m3, 0.4 * 0.2 * 0.3, 0.03 * 0.024);
  EXPECT_LE(static_cast<int>(fit.spheres.size()), p.max_spheres_per_link);
  expect_within_tolerance(fit, g, p.tolerance_m);
  // A looser tolerance needs fewer spheres.
  p.tolerance_m = 0.04;
  const LinkSpheres loose = Spherizer(p).fit(g);
  EXPECT_LT(loose.spheres.size(), fit.spheres.size());
  EXPECT_GE(loose.coverage, 0.95);
  expect_within_tolerance(loose, g, p.tolerance_m);
}

TEST(Spherize, CylinderAndSpherePrimitives) {
  const LinkGeometry cyl = only_link(
      R"(<origin xyz="0 0 0.15" rpy="1.57 0 0"/><geometry><cylinder radius="0.06" length="0.3"/></geometry>)");
  const LinkSpheres c = Spherizer().fit(cyl);
  EXPECT_GE(c.coverage, 0.95);
  EXPECT_NEAR(c.volume_m3, std::numbers::pi * 0.06 * 0.06 * 0.3,
              0.03 * std::numbers::pi * 0.06 * 0.06 * 0.3);
  expect_within_tolerance(c, cyl, 0.02);
  // A sphere primitive is one sphere, τ larger, at its centre.
  const LinkGeometry sph =
      only_link(R"(<origin xyz="0.1 0.2 0.3"/><geometry><sphere radius="0.1"/></geometry>)");
  const LinkSpheres s = Spherizer().fit(sph);
  ASSERT_GE(s.spheres.size(), 1u);
  EXPECT_LT((s.spheres[0].centre_m - Vec3(0.1, 0.2, 0.3)).norm(), 0.01);
  EXPECT_NEAR(s.spheres[0].radius_m, 0.12, 0.01);
  EXPECT_GE(s.coverage, 0.97);
  expect_within_tolerance(s, sph, 0.02);
}

TEST(Spherize, StlCubeEqualsTheBoxResult) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rhap_spherize_test";
  std::filesystem::create_directories(dir);
  // Edge lengths exact in float32, the STL's vertex type.
  const Vec3 size(0.25, 0.25, 0.25);
  write_stl((dir / "cube.stl").string(), box_triangles(size));
  // The same cube as ASCII STL, read back equal.
  {
    std::ofstream out(dir / "cube_ascii.stl");
    out << "solid cube\n";
    for (const Triangle& t : box_triangles(size)) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (const Vec3* v : {&t.a, &t.b, &t.c}) {
        out << "   vertex " << v->x() << " " << v->y() << " " << v->z() << "\n";
      }
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid cube\n";
  }
  EXPECT_EQ(read_stl((dir / "cube.stl").string()).size(), 12u);
  const std::string origin = R"(<origin xyz="0.05 -0.02 0.1" rpy="0.2 0 0.4"/>)";
  const LinkGeometry box =
      only_link(origin + R"(<geometry><box size="0.25 0.25 0.25"/></geometry>)");
  for (const char* file : {"cube.stl", "cube_ascii.stl"}) {
    const LinkGeometry mesh =
        only_link(origin + "<geometry><mesh filename=\"" + file + "\"/></geometry>", dir.string());
    ASSERT_EQ(mesh.shapes.at(0).kind, CollisionShape::Kind::kMesh);
    const LinkSpheres a = Spherizer().fit(box), b = Spherizer().fit(mesh);
    ASSERT_EQ(a.spheres.size(), b.spheres.size()) << file;
    for (size_t i = 0; i < a.spheres.size(); ++i) {
      EXPECT_LT((a.spheres[i].centre_m - b.spheres[i].centre_m).norm(), 1e-9) << file << " " << i;
      EXPECT_NEAR(a.spheres[i].radius_m, b.spheres[i].radius_m, 1e-9) << file << " " << i;
    }
    EXPECT_NEAR(a.coverage, b.coverage, 1e-6) << file;
    EXPECT_NEAR(a.max_protrusion_m, b.max_protrusion_m, 1e-9) << file;
    EXPECT_GE(b.coverage, 0.95);
  }
  std::filesystem::remove_all(dir);
}

TEST(Spherize, BadInputIsRefusedWithClearMessages) {
  // No link has collision geometry.
  expect_error([] { parse_collision_geometry(testing::kTreeUrdf, "tree.urdf", ""); },
               {"tree.urdf", "no link has <collision> geometry"});
  // Mesh formats other than STL, and missing STL files, name the link.
  expect_error([] { only_link(R"(<geometry><mesh filename="body.dae"/></geometry>)"); },
               {"one.urdf", "link 'body'", "unsupported mesh format '.dae'", "only .stl"});
  expect_error([] { only_link(R"(<geometry><mesh filename="package://p/body.stl"/></geometry>)"); },
               {"link 'body'", "package://"});
  expect_error([] { only_link(R"(<geometry><mesh filename="/nonexistent/b.stl"/></geometry>)"); },
               {"link 'body'", "/nonexistent/b.stl", "cannot open STL file"});
  expect_error([] { parse_stl("not a mesh at all", "x.stl"); }, {"x.stl", "not an STL file"});
  expect_error(
      [] { parse_stl("solid a\n facet normal 0 0 1\n outer loop\n vertex 0 0\n", "y.stl"); },
      {"y.stl", "three numbers"});
  // Tolerance and the other parameters.
  SpherizeParams p;
  p.tolerance_m = -0.01;
  expect_error([&] { Spherizer{p}; }, {"tolerance_m", "-0.01"});
  p = {};
  p.target_coverage = 1.5;
  expect_error([&] { Spherizer{p}; }, {"target_coverage", "(0, 1]"});
  // An empty link.
  expect_error(
      [] {
        Spherizer().fit(LinkGeometry{"nothing", {}});
      },
      {"link 'nothing'", "no collision geometry"});
}

TEST(Spherize, OutputReadsBackAsTheRobotsSpheres) {
  const std::string urdf = one_link_urdf(R"(<geometry><box size="0.2 0.1 0.1"/></geometry>)");
  const auto links = parse_collision_geometry(urdf, "one.urdf", "");
  const auto fits = Spherizer().fit(links);
  const std::string yaml = spheres_yaml(fits, "name: fitted\n", "a comment\nover two lines");
  const UrdfRobot robot = UrdfRobot::parse(urdf, yaml, "one.urdf", "fitted.yaml");
  EXPECT_EQ(robot.name(), "fitted");
  ASSERT_EQ(robot.spheres().size(), fits[0].spheres.size());
  for (size_t i = 0; i < fits[0].spheres.size(); ++i) {
    EXPECT_EQ(robot.spheres()[i].radius_m, fits[0].spheres[i].radius_m);  // printed exactly
    EXPECT_EQ(robot.spheres()[i].centre_m, fits[0].spheres[i].centre_m);
    EXPECT_EQ(robot.link_names()[robot.spheres()[i].link], "body");
  }
}

// ---- cuRobo-style collision-sphere YAML ----

TEST(CuroboSpheres, ReadBesideRhapsOwnFormat) {
  const std::string urdf = testing::kTreeUrdf;
  const UrdfRobot rhap_format =
      UrdfRobot::parse(urdf,
                       "spheres:\n  - {link: a, centre: [0.1, 0, 0], radius: 0.05}\n"
                       "  - {link: a, centre: [0, 0.2, 0], radius: 0.04}\n"
                       "  - {link: c, centre: [0, 0, 0.3], radius: 0.03}\n");
  const UrdfRobot curobo = UrdfRobot::parse(urdf,
                                            "collision_spheres:\n"
                                            "  a:\n"
                                            "    - center: [0.1, 0, 0]\n"
                                            "      radius: 0.05\n"
                                            "    - {center: [0, 0.2, 0], radius: 0.04}\n"
                                            "  c:\n"
                                            "    - {center: [0, 0, 0.3], radius: 0.03}\n"
                                            "  d: []\n");
  ASSERT_EQ(curobo.spheres().size(), rhap_format.spheres().size());
  for (size_t i = 0; i < curobo.spheres().size(); ++i) {
    EXPECT_EQ(curobo.spheres()[i].link, rhap_format.spheres()[i].link);
    EXPECT_EQ(curobo.spheres()[i].centre_m, rhap_format.spheres()[i].centre_m);
    EXPECT_EQ(curobo.spheres()[i].radius_m, rhap_format.spheres()[i].radius_m);
  }
  EXPECT_EQ(curobo.dof(), rhap_format.dof());
  // rhap's optional keys stand beside collision_spheres.
  const UrdfRobot named =
      UrdfRobot::parse(urdf, "name: t2\njoints: [ja]\ncollision_spheres: {a: []}\n");
  EXPECT_EQ(named.name(), "t2");
  EXPECT_EQ(named.dof(), 1);
}

TEST(CuroboSpheres, ErrorsNameTheFileAndTheKeyPath) {
  const std::string urdf = testing::kTreeUrdf;
  auto bad = [&](const std::string& yaml, const std::vector<std::string>& fragments) {
    expect_error([&] { UrdfRobot::parse(urdf, yaml, "tree.urdf", "curobo.yml"); }, fragments);
  };
  bad("collision_spheres:\n  nowhere:\n    - {center: [0, 0, 0], radius: 0.1}\n",
      {"curobo.yml", "collision_spheres.nowhere", "unknown link 'nowhere'", "tree.urdf"});
  bad("collision_spheres:\n  a:\n    - {center: [0, 0, 0], radius: 0.1}\n    - {center: [0, 0], "
      "radius: 0.1}\n",
      {"curobo.yml", "collision_spheres.a[1].center", "3 numbers"});
  bad("collision_spheres:\n  a:\n    - {center: [0, 0, 0]}\n",
      {"collision_spheres.a[0]", "missing key 'radius'"});
  bad("collision_spheres:\n  a:\n    - {centre: [0, 0, 0], radius: 0.1}\n",
      {"collision_spheres.a[0]", "unknown key 'centre'", "center"});
  bad("collision_spheres:\n  a:\n    - {center: [0, 0, 0], radius: -0.1}\n",
      {"collision_spheres.a[0].radius", ">= 0"});
  bad("collision_spheres:\n  a:\n    - {center: [0, 0, 0], radius: x}\n",
      {"collision_spheres.a[0].radius", "expected a number"});
  bad("collision_spheres: [1, 2]\n", {"curobo.yml: collision_spheres", "expected a mapping"});
  bad("collision_spheres:\n  a: {center: [0, 0, 0], radius: 0.1}\n",
      {"collision_spheres.a", "expected a list"});
  bad("collision_spheres: {a: []}\nspheres: []\n", {"curobo.yml", "both", "keep one"});
  bad("collision_spheres: {a: []}\ncolour: red\n", {"curobo.yml", "unknown key 'colour'"});
  bad("name: x\n", {"curobo.yml", "'spheres' (rhap format) or 'collision_spheres' (cuRobo"});
  bad("[1, 2]\n", {"curobo.yml", "expected a mapping"});
}

}  // namespace
}  // namespace rhap::robot
