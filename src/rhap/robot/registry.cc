#include "rhap/robot/registry.h"

#include "rhap/core/error.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/point_robot.h"
#include "rhap/robot/urdf_robot.h"

namespace rhap::robot {

std::vector<std::string> robot_names() { return {"hsr", "point", "point3", "planar3"}; }

std::shared_ptr<const RobotModel> make_robot(const std::string& name,
                                             const std::string& spheres_yaml,
                                             double point_radius_m) {
  if (name == "hsr") return std::make_shared<MobileManipulator>(hsr());
  if (name == "point") return std::make_shared<PointRobot>(2, point_radius_m);
  if (name == "point3") return std::make_shared<PointRobot>(3, point_radius_m);
  if (name == "planar3") return std::make_shared<PlanarArm>(planar_arm(3));
  if (name.size() > 5 && name.substr(name.size() - 5) == ".urdf") {
    check(!spheres_yaml.empty(), "--robot " + name, "a URDF robot needs --spheres SPHERES.yaml");
    return std::make_shared<UrdfRobot>(UrdfRobot::load(name, spheres_yaml));
  }
  throw Error("--robot: unknown robot '" + name +
              "'; use hsr, point, point3, planar3 or a .urdf file with --spheres");
}

}  // namespace rhap::robot
