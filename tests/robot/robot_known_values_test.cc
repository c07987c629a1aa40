// Hand-computed forward kinematics of the point robots, the DH arm, the planar arm and the HSR.
#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/robot/dh.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/point_robot.h"

namespace rhap::robot {
namespace {

std::vector<Vec3> centres_at(const RobotModel& m, const VecX& q) {
  std::vector<Vec3> p;
  m.sphere_centres(q, &p);
  return p;
}

void expect_near(const Vec3& a, const Vec3& b, double tol, const std::string& what = "") {
  EXPECT_LE((a - b).norm(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

TEST(PointRobot, CentreIsTheConfiguration) {
  const PointRobot p2(2, 0.4), p3(3, 0.1);
  expect_near(centres_at(p2, Vec2(1.5, -2.0))[0], Vec3(1.5, -2.0, 0.0), 0.0);
  expect_near(centres_at(p3, Vec3(1.0, 2.0, 3.0))[0], Vec3(1.0, 2.0, 3.0), 0.0);
  EXPECT_EQ(p2.spheres()[0].radius_m, 0.4);
  EXPECT_TRUE(std::isinf(p2.limits().upper[0]));
  EXPECT_THROW(PointRobot(4, 0.1), Error);
  EXPECT_THROW(PointRobot(2, -0.1), Error);
  PointRobotParams bad;
  bad.limits.lower = VecX::Zero(3);  // wrong size
  EXPECT_THROW(PointRobot{bad}, Error);
}

TEST(Dh, TransformIsTheProductOfElementaryMotions) {
  Rng rng(7);
  for (int i = 0; i < 20; ++i) {
    const DhRow row{rng.uniform(-1, 1), rng.uniform(-3, 3), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double th = rng.uniform(-3, 3);
    const Pose3 expected = rot_z(th + row.theta_bias_rad) * translation(Vec3(0, 0, row.d_m)) *
                           translation(Vec3(row.a_m, 0, 0)) * rot_x(row.alpha_rad);
    EXPECT_LT((dh_transform(row, th).matrix() - expected.matrix()).norm(), 1e-12);
  }
}

TEST(PlanarArm, TipPositionsForSimpleAngles) {
  const PlanarArm arm = planar_arm(3);
  ASSERT_EQ(arm.spheres().size(), 15u);
  const double h = M_PI / 2;
  // Spheres 4, 9, 14 sit at the tips of links 0, 1, 2; sphere 0 is 0.1 m along link 0.
  struct Case {
    Vec3 q;
    Vec3 tip0, tip1, tip2;
  };
  const Case cases[] = {
      {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1.0, 0, 0), Vec3(1.5, 0, 0)},
      {Vec3(h, 0, 0), Vec3(0, 0.5, 0), Vec3(0, 1.0, 0), Vec3(0, 1.5, 0)},
      {Vec3(0, h, 0), Vec3(0.5, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 1.0, 0)},
      {Vec3(h, -h, h), Vec3(0, 0.5, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 1.0, 0)},
      {Vec3(M_PI, 0, -h), Vec3(-0.5, 0, 0), Vec3(-1.0, 0, 0), Vec3(-1.0, 0.5, 0)},
  };
  for (const Case& c : cases) {
    const auto p = centres_at(arm, c.q);
    expect_near(p[4], c.tip0, 1e-12, "tip 0");
    expect_near(p[9], c.tip1, 1e-12, "tip 1");
    expect_near(p[14], c.tip2, 1e-12, "tip 2");
    expect_near(p[0], 0.2 * c.tip0, 1e-12, "first sphere");
  }
  // The base offset translates everything.
  PlanarArmParams params = arm.params();
  params.base_xy_m = Vec2(2.0, -1.0);
  const PlanarArm moved(params);
  expect_near(centres_at(moved, Vec3(0, h, 0))[14], Vec3(2.5, 0.0, 0), 1e-12, "moved tip");
  // link_poses: frame k's origin is the tip of link k.
  const auto F = arm.link_poses(Vec3(0, h, 0));
  expect_near(F[2].translation(), Vec3(0.5, 1.0, 0), 1e-12, "frame 2");
  EXPECT_THROW(planar_arm(0), Error);
  params.link_lengths_m = {0.5, -0.1};
  EXPECT_THROW(PlanarArm{params}, Error);
}

TEST(Hsr, PresetFacts) {
  const MobileManipulator m = hsr();
  EXPECT_EQ(m.dof(), 8);
  EXPECT_EQ(m.num_links(), 6);
  ASSERT_EQ(m.spheres().size(), 22u);
  std::vector<int> per_link(6, 0);
  for (const auto& s : m.spheres()) per_link[s.link]++;
  EXPECT_EQ(per_link, (std::vector<int>{8, 4, 3, 2, 0, 5}));
  VecX vmax(8);
  vmax << 0.17, 0.17, 0.5, 0.1, 0.3, 1.0, 1.0, 1.0;
  EXPECT_EQ(m.limits().velocity_max, vmax);
  EXPECT_TRUE(std::isinf(m.limits().lower[0]) && std::isinf(m.limits().upper[2]));
  EXPECT_EQ(m.limits().lower[3], 0.0);
  EXPECT_EQ(m.limits().upper[3], 0.69);
  EXPECT_EQ(m.limits().lower[4], -2.62);
  EXPECT_EQ(m.limits().upper[7], 3.67);
  EXPECT_EQ(m.joint_names()[3], "arm_lift_joint");
  EXPECT_EQ(m.joint_names()[7], "wrist_roll_joint");
  EXPECT_EQ(hsr_neutral_arm(), (VecX(5) << 0, 0, 0, -1.57, 0).finished());
  EXPECT_EQ(hsr_go_arm(), (VecX(5) << 0, 0, -1.57, -1.57, 0).finished());
  EXPECT_EQ(hsr_q(1, 2, 3, hsr_go_arm()).head(3), Vec3(1, 2, 3));
  EXPECT_THROW(hsr_q(0, 0, 0, VecX::Zero(4)), Error);
}

TEST(Hsr, NeutralAtTheOriginByHand) {
  const MobileManipulator m = hsr();
  for (const double lift : {0.0, 0.3}) {
    VecX arm = hsr_neutral_arm();
    arm[0] = lift;
    const auto p = centres_at(m, hsr_q(0, 0, 0, arm));
    // Base spheres stay put.
    expect_near(p[0], Vec3(0.14, 0, 0.13), 1e-12, "base +x");
    expect_near(p[1], Vec3(-0.14, 0, 0.13), 1e-12, "base -x");
    expect_near(p[3], Vec3(0, -0.14, 0.13), 1e-12, "base -y");
    expect_near(p[7], Vec3(-0.07, -0.07, 0.62), 1e-12, "base upper");
    // Torso and head rise with the lift: torso origin at 0.34 + lift.
    expect_near(p[8], Vec3(0, 0, 0.44 + lift), 1e-12, "torso low");
    expect_near(p[10], Vec3(0, 0, 0.64 + lift), 1e-12, "torso high");
    expect_near(p[11], Vec3(-0.04, 0, 0.87 + lift), 1e-12, "head");
    // arm_flex at 0: the first arm link points straight up from (0.141, 0.078, 0.34 + lift).
    expect_near(p[12], Vec3(0.141, 0.078, 0.34 + lift), 1e-12, "arm_flex joint");
    expect_near(p[14], Vec3(0.141, 0.078, 0.56 + lift), 1e-12, "arm_flex top");
    // arm_roll frame: + (a, 0, d) = (0.005, 0, 0.345).
    expect_near(p[15], Vec3(0.156, 0.078, 0.685 + lift), 1e-12, "arm_roll");
    // Wrist flexed by −1.57: the gripper axis points along +x (≈ Ry(π/2)).
    expect_near(p[17], Vec3(0.246, 0.078, 0.695 + lift), 2e-3, "gripper");
  }
  // arm_flex −π/2 tilts the arm forward (+x): the link-2 sphere 0.12 m up its axis.
  VecX arm = hsr_neutral_arm();
  arm[1] = -M_PI / 2;
  const auto p = centres_at(m, hsr_q(0, 0, 0, arm));
  expect_near(p[13], Vec3(0.141 + 0.12, 0.078, 0.34), 2e-3, "arm flexed forward");
}

TEST(Hsr, BasePoseRotatesAndTranslatesEverySphere) {
  const MobileManipulator m = hsr();
  Rng rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    VecX arm(5);
    for (int i = 0; i < 5; ++i) {
      arm[i] = rng.uniform(m.limits().lower[3 + i], m.limits().upper[3 + i]);
    }
    const double x = rng.uniform(-5, 5), y = rng.uniform(-5, 5), th = rng.uniform(-M_PI, M_PI);
    const auto p0 = centres_at(m, hsr_q(0, 0, 0, arm));
    const auto p = centres_at(m, hsr_q(x, y, th, arm));
    const Pose3 T = planar_base_pose(x, y, th);
    for (size_t s = 0; s < p.size(); ++s) expect_near(p[s], T * p0[s], 1e-12, "sphere");
  }
  const auto F = m.link_poses(hsr_q(1, 2, 0.5, hsr_go_arm()));
  ASSERT_EQ(F.size(), 6u);
  expect_near(F[0].translation(), Vec3(1, 2, 0), 1e-12, "base frame");
}

TEST(MobileManipulator, RejectsBadSpheres) {
  MobileManipulatorParams p = hsr().params();
  p.spheres.push_back(BodySphere{6, Vec3::Zero(), 0.1});
  EXPECT_THROW(MobileManipulator{p}, Error);
  p.spheres.back() = BodySphere{5, Vec3::Zero(), -0.1};
  EXPECT_THROW(MobileManipulator{p}, Error);
  p = hsr().params();
  p.joint_names.pop_back();
  EXPECT_THROW(MobileManipulator{p}, Error);
}

}  // namespace
}  // namespace rhap::robot
