#pragma once
// Robots by name on the command line: hsr, point (2-D disc), point3, planar3, or a URDF file
// with its sphere YAML.
#include <memory>
#include <string>

#include "rhap/robot/robot_model.h"

namespace rhap::cli {

// name: "hsr" | "point" | "point3" | "planar3" | path to a .urdf (then spheres_yaml is required).
std::shared_ptr<const robot::RobotModel> make_robot(const std::string& name,
                                                    const std::string& spheres_yaml,
                                                    double point_radius_m = 0.2);

// "1, 2, 3" or "1 2 3" → vector; throws rhap::Error naming `what` on bad numbers.
VecX parse_vector(const std::string& text, const std::string& what);

}  // namespace rhap::cli
