#pragma once
// The robot registry: every built-in robot by the name the command line and scenarios use, or a
// URDF file with its collision-sphere YAML. Adding a robot is a model file plus one line in
// registry.cc.
#include <memory>
#include <string>
#include <vector>

#include "rhap/robot/robot_model.h"

namespace rhap::robot {

// name: "hsr" | "point" (a 2-D disc of point_radius_m) | "point3" (a 3-D ball) | "planar3" | a
// path ending in ".urdf" (then spheres_yaml is required). Throws rhap::Error for an unknown name
// (listing the allowed ones) and for URDF / sphere files that fail to load (naming the file).
std::shared_ptr<const RobotModel> make_robot(const std::string& name,
                                             const std::string& spheres_yaml = {},
                                             double point_radius_m = 0.2);

// The built-in names, in the order --help lists them.
std::vector<std::string> robot_names();

}  // namespace rhap::robot
