#include "robot_choice.h"

#include <cmath>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/point_robot.h"
#include "rhap/robot/urdf_robot.h"

namespace rhap::cli {

std::shared_ptr<const robot::RobotModel> make_robot(const std::string& name,
                                                    const std::string& spheres_yaml,
                                                    double point_radius_m) {
  if (name == "hsr") return std::make_shared<robot::MobileManipulator>(robot::hsr());
  if (name == "point") return std::make_shared<robot::PointRobot>(2, point_radius_m);
  if (name == "point3") return std::make_shared<robot::PointRobot>(3, point_radius_m);
  if (name == "planar3") return std::make_shared<robot::PlanarArm>(robot::planar_arm(3));
  if (name.size() > 5 && name.substr(name.size() - 5) == ".urdf") {
    check(!spheres_yaml.empty(), "--robot " + name, "a URDF robot needs --spheres SPHERES.yaml");
    return std::make_shared<robot::UrdfRobot>(robot::UrdfRobot::load(name, spheres_yaml));
  }
  throw Error("--robot: unknown robot '" + name +
              "'; use hsr, point, point3, planar3 or a .urdf file with --spheres");
}

VecX parse_vector(const std::string& text, const std::string& what) {
  std::string t = text;
  for (char& c : t) {
    if (c == ',' || c == '[' || c == ']') c = ' ';
  }
  std::istringstream is(t);
  std::vector<double> values;
  std::string token;
  while (is >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    check(end && *end == '\0' && std::isfinite(v), what,
          "'" + token + "' is not a finite number (in \"" + text + "\")");
    values.push_back(v);
  }
  check(!values.empty(), what, "no numbers given");
  return Eigen::Map<VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace rhap::cli
