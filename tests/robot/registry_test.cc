// The robot registry: each built-in name builds its model; a URDF without spheres and unknown
// names are refused with the allowed ones listed.
#include "rhap/robot/registry.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::robot {
namespace {

TEST(RobotRegistry, BuiltInRobotsHaveTheirShapes) {
  EXPECT_EQ(make_robot("hsr")->dof(), 8);
  EXPECT_EQ(make_robot("hsr")->base_type(), BaseType::kPlanarSE2);
  EXPECT_EQ(make_robot("point")->workspace_dim(), 2);
  EXPECT_EQ(make_robot("point3")->workspace_dim(), 3);
  EXPECT_DOUBLE_EQ(make_robot("point", {}, 0.35)->spheres()[0].radius_m, 0.35);
  EXPECT_EQ(make_robot("planar3")->dof(), 3);
  EXPECT_EQ(robot_names().size(), 4u);
  for (const std::string& n : robot_names()) EXPECT_NO_THROW(make_robot(n)) << n;
}

TEST(RobotRegistry, LoadsAUrdfWithItsSpheres) {
  const std::string dir = std::string(RHAP_SOURCE_DIR) + "/examples/robots/";
  const auto r = make_robot(dir + "planar_3link.urdf", dir + "planar_3link_spheres.yaml");
  EXPECT_EQ(r->dof(), 3);
}

TEST(RobotRegistry, RefusesUnknownNamesAndUrdfsWithoutSpheres) {
  try {
    make_robot("pr2");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'pr2'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("planar3"), std::string::npos);
  }
  EXPECT_THROW(make_robot("arm.urdf"), Error);
}

}  // namespace
}  // namespace rhap::robot
