// URDF + sphere YAML (robot/urdf_robot.h UrdfRobot::parse): the input is the URDF, a break, then
// the sphere YAML. A robot that loads is also posed once (forward kinematics of its spheres).
#include "fuzz_support.h"
#include "rhap/robot/urdf_robot.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rhap::fuzz::split(data, size, 2);
  RHAP_FUZZ_EXPECT_ERRORS({
    const auto robot = rhap::robot::UrdfRobot::parse(std::string(parts[0]), std::string(parts[1]),
                                                     "robot.urdf", "spheres.yaml");
    std::vector<rhap::Vec3> centres;
    std::vector<rhap::robot::Mat3X> J;
    robot.sphere_centres(rhap::VecX::Zero(robot.dof()), &centres, &J);
  });
  return 0;
}
