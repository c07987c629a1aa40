// URDF + sphere-YAML models: cross-checks against the presets built from the same facts, and the
// errors for bad files.
#include "rhap/robot/urdf_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "robot/robot_test_models.h"

namespace rhap::robot {
namespace {

using testing::example_path;

// Both models' sphere centres, radii and Jacobians agree at random configurations.
void expect_same_bodies(const RobotModel& a, const RobotModel& b, uint64_t seed, double tol) {
  ASSERT_EQ(a.dof(), b.dof());
  ASSERT_EQ(a.spheres().size(), b.spheres().size());
  for (size_t s = 0; s < a.spheres().size(); ++s) {
    EXPECT_EQ(a.spheres()[s].radius_m, b.spheres()[s].radius_m) << "sphere " << s;
  }
  Rng rng(seed);
  for (int trial = 0; trial < 50; ++trial) {
    VecX q(a.dof());
    for (int i = 0; i < a.dof(); ++i) {
      const double lo = a.limits().lower[i], hi = a.limits().upper[i];
      q[i] = std::isfinite(lo) && std::isfinite(hi) ? rng.uniform(lo, hi) : rng.uniform(-4, 4);
    }
    std::vector<Vec3> pa, pb;
    std::vector<Mat3X> Ja, Jb;
    a.sphere_centres(q, &pa, &Ja);
    b.sphere_centres(q, &pb, &Jb);
    for (size_t s = 0; s < pa.size(); ++s) {
      EXPECT_LT((pa[s] - pb[s]).norm(), tol) << "sphere " << s << " q " << q.transpose();
      EXPECT_LT((Ja[s] - Jb[s]).norm(), tol) << "sphere " << s << " q " << q.transpose();
    }
  }
}

TEST(UrdfRobot, HsrLikeEqualsTheHsrPreset) {
  const UrdfRobot urdf =
      UrdfRobot::load(example_path("hsr_like.urdf"), example_path("hsr_like_spheres.yaml"));
  const MobileManipulator preset = hsr();
  EXPECT_EQ(urdf.name(), "hsr_like");
  EXPECT_EQ(urdf.base_type(), BaseType::kPlanarSE2);
  EXPECT_EQ(urdf.joint_names(), preset.joint_names());
  EXPECT_EQ(urdf.limits().lower, preset.limits().lower);
  EXPECT_EQ(urdf.limits().upper, preset.limits().upper);
  EXPECT_EQ(urdf.limits().velocity_max, preset.limits().velocity_max);
  expect_same_bodies(urdf, preset, 1234, 1e-12);
  EXPECT_EQ(urdf.link_names()[urdf.spheres()[0].link], "base_link");
  EXPECT_EQ(urdf.link_index("wrist_roll_link"), urdf.spheres().back().link);
  EXPECT_EQ(urdf.link_index("no_such_link"), -1);
}

TEST(UrdfRobot, Planar3LinkEqualsThePlanarArmPreset) {
  const UrdfRobot urdf =
      UrdfRobot::load(example_path("planar_3link.urdf"), example_path("planar_3link_spheres.yaml"));
  EXPECT_EQ(urdf.workspace_dim(), 2);
  EXPECT_EQ(urdf.base_type(), BaseType::kVector);
  EXPECT_EQ(urdf.joint_names(), (std::vector<std::string>{"joint1", "joint2", "joint3"}));
  EXPECT_EQ(urdf.link_names().size(), 5u);  // base_link, link1..3, tool
  expect_same_bodies(urdf, planar_arm(3), 77, 1e-12);
  // The fixed tool frame sits at the arm's tip.
  const auto F = urdf.link_poses(Vec3(M_PI / 2, 0, 0));
  EXPECT_LT((F[urdf.link_index("tool")].translation() - Vec3(0, 1.5, 0)).norm(), 1e-12);
}

TEST(UrdfRobot, TreeOrderAndMimic) {
  const auto tree = testing::tree_robot();
  const auto& robot = dynamic_cast<const UrdfRobot&>(*tree);
  // Depth first from the root, siblings by joint name; the mimic joint jd is not a coordinate.
  EXPECT_EQ(robot.link_names(), (std::vector<std::string>{"root", "a", "b", "e", "c", "d"}));
  EXPECT_EQ(robot.joint_names(), (std::vector<std::string>{"ja", "jb", "jc"}));
  EXPECT_EQ(robot.limits().upper[1], 0.5);
  EXPECT_EQ(robot.limits().velocity_max[0], 1.5);
  EXPECT_TRUE(std::isinf(robot.limits().upper[2]));  // continuous
  EXPECT_TRUE(std::isinf(robot.limits().velocity_max[2]));
  // The root sphere never moves; ja = 0.3 turns link d by −1.5·0.3 + 0.2 about its axis.
  std::vector<Vec3> p0, p1;
  robot.sphere_centres(Vec3::Zero(), &p0);
  robot.sphere_centres(Vec3(0.3, 0.1, -0.2), &p1);
  EXPECT_EQ(p0[0], Vec3(0, 0, 0.1));
  EXPECT_EQ(p1[0], Vec3(0, 0, 0.1));
}

TEST(UrdfRobot, ActiveJointOrderFromYaml) {
  const UrdfRobot r = UrdfRobot::parse(testing::kTreeUrdf,
                                       std::string("joints: [jc, ja]\n") + testing::kTreeSpheres);
  EXPECT_EQ(r.dof(), 2);
  EXPECT_EQ(r.joint_names(), (std::vector<std::string>{"jc", "ja"}));
  // jb is held at 0: link b's sphere does not depend on q through jb.
  std::vector<Vec3> p;
  std::vector<Mat3X> J;
  r.sphere_centres(Vec2(0.4, -0.3), &p, &J);
  EXPECT_EQ(J[3].col(1).norm() > 0, true);  // link c moves with ja (its grandparent)
}

// Expects parse(urdf, yaml) to throw rhap::Error whose message contains every fragment.
void expect_error(const std::string& urdf, const std::string& yaml,
                  const std::vector<std::string>& fragments) {
  try {
    UrdfRobot::parse(urdf, yaml, "robot.urdf", "spheres.yaml");
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const Error& e) {
    for (const auto& f : fragments) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "message '" << e.what() << "' lacks '" << f << "'";
    }
  }
}

TEST(UrdfRobot, SphereYamlErrorsNameTheFileAndTheProblem) {
  const std::string urdf = testing::kTreeUrdf;
  // A complex key is bad input, not an internal error.
  expect_error(urdf, "? [a, b]\n: 1\nspheres: []\n", {"spheres.yaml", "plain names"});
  expect_error(urdf, "name: a\nname: b\nspheres: []\n", {"spheres.yaml", "'name' appears twice"});
  expect_error(urdf, "spheres:\n  - {link: nowhere, centre: [0, 0, 0], radius: 0.1}\n",
               {"spheres.yaml", "spheres[0]", "unknown link 'nowhere'"});
  expect_error(urdf, "spheres:\n  - {link: a, centre: [0, 0, 0]}\n",
               {"spheres.yaml", "spheres[0]", "missing key 'radius'"});
  expect_error(urdf, "spheres:\n  - {link: a, radius: 0.1}\n", {"missing key 'centre'"});
  expect_error(urdf, "name: x\n", {"spheres.yaml", "missing key 'spheres'"});
  expect_error(urdf, "spheres:\n  - {link: a, centre: [0, 0, 0], radius: -0.1}\n",
               {"spheres.yaml", "spheres[0].radius", ">= 0"});
  expect_error(urdf, "spheres:\n  - {link: a, center: [0, 0, 0], radius: 0.1}\n",
               {"spheres.yaml", "unknown key 'center'"});
  expect_error(urdf, "spheres: []\ncolour: red\n", {"spheres.yaml", "unknown key 'colour'"});
  expect_error(urdf, "spheres:\n  - {link: a, centre: [0, 0], radius: 0.1}\n",
               {"spheres[0].centre", "3 numbers"});
  expect_error(urdf, "spheres:\n  - {link: a, centre: [0, x, 0], radius: 0.1}\n",
               {"spheres[0].centre[1]", "number"});
  expect_error(urdf, "spheres: [\n", {"spheres.yaml", "malformed YAML"});
  expect_error(urdf, "base: {type: wheeled}\nspheres: []\n", {"base.type", "wheeled"});
  expect_error(urdf, "base: {type: planar, speed: 1}\nspheres: []\n", {"unknown key 'speed'"});
  expect_error(urdf, "joints: [ja, nope]\nspheres: []\n", {"joints[1]", "unknown joint 'nope'"});
  expect_error(urdf, "joints: [je]\nspheres: []\n", {"joints[0]", "fixed"});
  expect_error(urdf, "joints: [jd]\nspheres: []\n", {"joints[0]", "mimic"});
  expect_error(urdf, "joints: [ja, ja]\nspheres: []\n", {"listed twice"});
  expect_error(urdf, "workspace_dim: 2\n" + std::string(testing::kTreeSpheres),
               {"workspace_dim 2", "z = 0"});
}

TEST(UrdfRobot, UrdfErrorsNameTheFileAndTheProblem) {
  expect_error("<robot name='x'><link name='a'/>", "spheres: []\n",
               {"robot.urdf", "malformed URDF"});
  expect_error("not xml at all", "spheres: []\n", {"robot.urdf", "malformed URDF"});
  for (const std::string type : {"floating", "planar"}) {
    const std::string urdf =
        "<robot name='x'><link name='a'/><link name='b'/>"
        "<joint name='j' type='" +
        type + "'><parent link='a'/><child link='b'/></joint></robot>";
    expect_error(urdf, "spheres: []\n", {"robot.urdf", "joint 'j'", "unsupported joint type"});
  }
  // A fixed joint from the tool back to link1 closes a loop (urdfdom accepts it): refused, not
  // walked forever.
  const std::string loop =
      "<robot name='x'><link name='base'/><link name='link1'/><link name='tool'/>"
      "<joint name='j1' type='continuous'><parent link='base'/><child link='link1'/>"
      "<axis xyz='0 0 1'/></joint>"
      "<joint name='jt' type='fixed'><parent link='link1'/><child link='tool'/></joint>"
      "<joint name='back' type='fixed'><parent link='tool'/><child link='link1'/></joint>"
      "</robot>";
  try {
    UrdfRobot::parse(loop, "spheres: []\n", "robot.urdf", "spheres.yaml");
    ADD_FAILURE() << "no error for a kinematic loop";
  } catch (const Error& e) {
    // urdfdom itself may refuse it; either way a clear error, never a hang.
    EXPECT_NE(std::string(e.what()).find("robot.urdf"), std::string::npos) << e.what();
  }
  // Found by fuzzing: loops that urdfdom links before failing on something else (a missing
  // link, no root link) are refused before urdfdom sees them, whose half-built model would leak.
  expect_error(
      "<robot name='x'><link name='a'/><link name='b'/>"
      "<joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>"
      "<joint name='j2' type='fixed'><parent link='b'/><child link='b'/></joint>"
      "<joint name='j3' type='fixed'><parent link='b'/><child link='nolink'/></joint></robot>",
      "spheres: []\n",
      {"robot.urdf", "link 'b' is reached a second time (through joint 'j2')", "kinematic loop"});
  expect_error(
      "<robot name='x'><link name='a'/><link name='b'/>"
      "<joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>"
      "<joint name='j2' type='fixed'><parent link='b'/><child link='a'/></joint></robot>",
      "spheres: []\n", {"robot.urdf", "kinematic loop"});
  try {
    UrdfRobot::load("/nonexistent/robot.urdf", example_path("hsr_like_spheres.yaml"));
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
  try {
    UrdfRobot::load(example_path("hsr_like.urdf"), "/nonexistent/spheres.yaml");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/spheres.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace rhap::robot
