// The property checks every RobotModel passes (docs/architecture.md, "How to add"): analytic sphere
// Jacobians against central differences at seeded random configurations, sizes and counts, and
// rejection of wrong-size or non-finite q.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/point_robot.h"
#include "rhap/robot/urdf_robot.h"
#include "robot/robot_test_models.h"

namespace rhap::robot {
namespace {

struct ModelCase {
  std::string label;
  std::function<std::shared_ptr<RobotModel>()> make;
  int dof;
  size_t num_spheres;
  int workspace_dim;
  BaseType base_type;
};

std::ostream& operator<<(std::ostream& os, const ModelCase& c) { return os << c.label; }

std::vector<ModelCase> all_models() {
  return {
      {"point2d", [] { return std::make_shared<PointRobot>(2, 0.3); }, 2, 1, 2, BaseType::kVector},
      {"point3d", [] { return std::make_shared<PointRobot>(3, 0.2); }, 3, 1, 3, BaseType::kVector},
      {"planar_arm3", [] { return std::make_shared<PlanarArm>(planar_arm(3)); }, 3, 15, 2,
       BaseType::kVector},
      {"planar_arm_custom",
       [] {
         PlanarArmParams p;
         p.link_lengths_m = {0.7, 0.3};
         p.spheres_per_link = 3;
         p.sphere_radius_m = 0.1;
         p.base_xy_m = Vec2(1.0, -2.0);
         return std::make_shared<PlanarArm>(p);
       },
       2, 6, 2, BaseType::kVector},
      {"hsr", [] { return std::make_shared<MobileManipulator>(hsr()); }, 8, 22, 3,
       BaseType::kPlanarSE2},
      {"hsr_reverse_lift",
       [] {
         MobileManipulatorParams p = hsr().params();
         p.reverse_lift = true;
         return std::make_shared<MobileManipulator>(p);
       },
       8, 22, 3, BaseType::kPlanarSE2},
      {"mobile_arm_no_lift",
       [] {
         MobileManipulatorParams p = hsr().params();
         p.has_lift = false;
         p.limits = {};
         p.joint_names = {};
         return std::make_shared<MobileManipulator>(p);
       },
       7, 22, 3, BaseType::kPlanarSE2},
      {"urdf_planar_3link",
       [] {
         return std::make_shared<UrdfRobot>(
             UrdfRobot::load(testing::example_path("planar_3link.urdf"),
                             testing::example_path("planar_3link_spheres.yaml")));
       },
       3, 15, 2, BaseType::kVector},
      {"urdf_hsr_like",
       [] {
         return std::make_shared<UrdfRobot>(
             UrdfRobot::load(testing::example_path("hsr_like.urdf"),
                             testing::example_path("hsr_like_spheres.yaml")));
       },
       8, 22, 3, BaseType::kPlanarSE2},
      {"urdf_tree_mimic", [] { return testing::tree_robot(); }, 3, 6, 3, BaseType::kVector},
  };
}

// A random q: base x, y in [−5, 5] m and θ in [−π, π]; joints within finite limits, else [−π, π].
VecX random_q(const RobotModel& m, Rng& rng) {
  VecX q(m.dof());
  const JointLimits& L = m.limits();
  for (int i = 0; i < m.dof(); ++i) {
    if (m.base_type() == BaseType::kPlanarSE2 && i < 3) {
      q[i] = i < 2 ? rng.uniform(-5.0, 5.0) : rng.uniform(-M_PI, M_PI);
    } else if (std::isfinite(L.lower[i]) && std::isfinite(L.upper[i])) {
      q[i] = rng.uniform(L.lower[i], L.upper[i]);
    } else {
      q[i] = rng.uniform(-M_PI, M_PI);
    }
  }
  return q;
}

class RobotModelProperties : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override { model_ = GetParam().make(); }
  std::shared_ptr<RobotModel> model_;
};

TEST_P(RobotModelProperties, SizesAndCounts) {
  const ModelCase& c = GetParam();
  const RobotModel& m = *model_;
  EXPECT_EQ(m.dof(), c.dof);
  EXPECT_EQ(m.spheres().size(), c.num_spheres);
  EXPECT_EQ(m.workspace_dim(), c.workspace_dim);
  EXPECT_EQ(m.base_type(), c.base_type);
  EXPECT_FALSE(m.name().empty());
  EXPECT_EQ(static_cast<int>(m.joint_names().size()), m.dof());
  const JointLimits& L = m.limits();
  ASSERT_EQ(L.lower.size(), m.dof());
  ASSERT_EQ(L.upper.size(), m.dof());
  ASSERT_EQ(L.velocity_max.size(), m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    EXPECT_LE(L.lower[i], L.upper[i]);
    EXPECT_GT(L.velocity_max[i], 0.0);
  }
  for (const BodySphere& s : m.spheres()) {
    EXPECT_GE(s.link, 0);
    EXPECT_GE(s.radius_m, 0.0);
  }
}

TEST_P(RobotModelProperties, JacobiansMatchCentralDifferences) {
  const RobotModel& m = *model_;
  Rng rng(20240611);
  const double h = 1e-6;
  for (int trial = 0; trial < 40; ++trial) {
    const VecX q = random_q(m, rng);
    std::vector<Vec3> p;
    std::vector<Mat3X> J;
    m.sphere_centres(q, &p, &J);
    ASSERT_EQ(p.size(), m.spheres().size());
    ASSERT_EQ(J.size(), m.spheres().size());
    std::vector<Vec3> p_only;
    m.sphere_centres(q, &p_only);  // without Jacobians: the same centres
    for (int j = 0; j < m.dof(); ++j) {
      VecX qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      std::vector<Vec3> pp, pm;
      m.sphere_centres(qp, &pp);
      m.sphere_centres(qm, &pm);
      for (size_t s = 0; s < p.size(); ++s) {
        ASSERT_EQ(J[s].rows(), 3);
        ASSERT_EQ(J[s].cols(), m.dof());
        const Vec3 numeric = (pp[s] - pm[s]) / (2 * h);
        EXPECT_LT((J[s].col(j) - numeric).norm(), 1e-7)
            << "sphere " << s << " joint " << j << " q = " << q.transpose();
      }
    }
    for (size_t s = 0; s < p.size(); ++s) {
      EXPECT_EQ(p[s], p_only[s]);
      if (m.workspace_dim() == 2) {
        EXPECT_EQ(p[s].z(), 0.0);
        EXPECT_EQ(J[s].row(2).norm(), 0.0);
      }
    }
  }
}

// sphere_centres_visit (the obstacle factors' lazy-Jacobian path) visits every sphere in order
// with its centre, and the Jacobians of the spheres it selects equal sphere_centres()'s.
TEST_P(RobotModelProperties, VisitedJacobiansEqualFullForwardKinematics) {
  const RobotModel& m = *model_;
  Rng rng(77);
  struct Every3rd final : SphereVisitor {
    std::vector<int> order;
    std::vector<Vec3> seen;
    bool visit(int s, const Vec3& p_m) override {
      order.push_back(s);
      seen.push_back(p_m);
      return s % 3 == 1;
    }
  };
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = random_q(m, rng);
    std::vector<Vec3> p, pv;
    std::vector<Mat3X> J, Jv;
    m.sphere_centres(q, &p, &J);
    Every3rd visitor;
    m.sphere_centres_visit(q, &pv, &Jv, &visitor);
    ASSERT_EQ(pv.size(), p.size());
    ASSERT_EQ(Jv.size(), p.size());
    ASSERT_EQ(visitor.order.size(), p.size());
    for (size_t s = 0; s < p.size(); ++s) {
      EXPECT_EQ(visitor.order[s], static_cast<int>(s));
      EXPECT_EQ(visitor.seen[s], p[s]);
      EXPECT_EQ(pv[s], p[s]);
      if (s % 3 == 1) EXPECT_EQ(Jv[s], J[s]) << "sphere " << s;
    }
  }
}

TEST_P(RobotModelProperties, RejectsBadConfigurations) {
  const RobotModel& m = *model_;
  std::vector<Vec3> p;
  std::vector<Mat3X> J;
  EXPECT_THROW(m.sphere_centres(VecX::Zero(m.dof() - 1), &p), Error);
  EXPECT_THROW(m.sphere_centres(VecX::Zero(m.dof() + 1), &p, &J), Error);
  EXPECT_THROW(m.sphere_centres(VecX(), &p), Error);
  for (int i = 0; i < m.dof(); ++i) {
    VecX q = VecX::Zero(m.dof());
    q[i] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(m.sphere_centres(q, &p, &J), Error) << "NaN at " << i;
    q[i] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(m.sphere_centres(q, &p), Error) << "inf at " << i;
  }
  try {
    m.sphere_centres(VecX::Zero(m.dof() + 1), &p);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected " + std::to_string(m.dof())), std::string::npos)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, RobotModelProperties, ::testing::ValuesIn(all_models()),
                         [](const ::testing::TestParamInfo<ModelCase>& info) {
                           return info.param.label;
                         });

}  // namespace
}  // namespace rhap::robot
