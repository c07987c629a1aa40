#pragma once
// Models shared by the robot tests: every RobotModel in rhap, plus a small branched URDF tree
// (fixed root, revolute/prismatic/continuous/fixed/mimic joints, tilted axes and origins).
#include <memory>
#include <string>

#include "rhap/robot/robot_model.h"
#include "rhap/robot/urdf_robot.h"

namespace rhap::robot::testing {

inline std::string example_path(const std::string& file) {
  return std::string(RHAP_SOURCE_DIR) + "/examples/robots/" + file;
}

inline const char* kTreeUrdf = R"(<?xml version="1.0"?>
<robot name="tree">
  <link name="root"/> <link name="a"/> <link name="b"/> <link name="c"/> <link name="d"/>
  <link name="e"/>
  <joint name="ja" type="revolute">
    <parent link="root"/> <child link="a"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.5"/> <axis xyz="1 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1.5"/>
  </joint>
  <joint name="jb" type="prismatic">
    <parent link="a"/> <child link="b"/>
    <origin xyz="0.2 0 0.1" rpy="0 0.4 0"/> <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="0.2"/>
  </joint>
  <joint name="jc" type="continuous">
    <parent link="a"/> <child link="c"/>
    <origin xyz="-0.1 0.3 0" rpy="0.1 0.2 0.3"/> <axis xyz="0 0 1"/>
  </joint>
  <joint name="jd" type="revolute">
    <parent link="c"/> <child link="d"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/> <axis xyz="0 1 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="ja" multiplier="-1.5" offset="0.2"/>
  </joint>
  <joint name="je" type="fixed">
    <parent link="b"/> <child link="e"/>
    <origin xyz="0.3 0 0" rpy="0.5 0 0"/>
  </joint>
</robot>
)";

inline const char* kTreeSpheres = R"(
spheres:
  - {link: root, centre: [0, 0, 0.1], radius: 0.1}
  - {link: a, centre: [0.1, 0.2, -0.1], radius: 0.1}
  - {link: b, centre: [0.2, -0.1, 0.3], radius: 0.05}
  - {link: c, centre: [0.3, 0.1, 0.0], radius: 0.05}
  - {link: d, centre: [0.1, 0.2, 0.3], radius: 0.02}
  - {link: e, centre: [-0.2, 0.1, 0.1], radius: 0.0}
)";

inline std::shared_ptr<RobotModel> tree_robot() {
  return std::make_shared<UrdfRobot>(
      UrdfRobot::parse(kTreeUrdf, kTreeSpheres, "tree.urdf", "tree_spheres.yaml"));
}

}  // namespace rhap::robot::testing
