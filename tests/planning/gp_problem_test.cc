// The GPMP2 problem builder: the factors it lays out (priors, one GP prior per interval, obstacle
// hinges from the first obstacle state on and between supports, limit hinges, extras), and that
// it is the planner's graph.
#include "rhap/planning/gp_problem.h"

#include <gtest/gtest.h>

#include <map>

#include "rhap/core/error.h"
#include "rhap/planning/planner.h"
#include "rhap/robot/point_robot.h"

namespace rhap::planning {
namespace {

class Wall final : public distance::DistanceField<2> {
 public:
  double distance(const Vec2& p, Vec2* J) const override {
    if (J) *J = Vec2(1.0, 0.0);
    return p.x() - 1.0;
  }
};

std::map<std::string, int> count_by_name(const graph::FactorGraph& g) {
  std::map<std::string, int> n;
  for (int i = 0; i < g.size(); ++i) ++n[g.factor(i).name()];
  return n;
}

TEST(GpProblem, LaysOutEachKindOfFactor) {
  auto point = std::make_shared<robot::PointRobot>(2, 0.1);
  auto field = std::make_shared<distance::StaticTimedField<2>>(std::make_shared<Wall>());
  const int n = 6;
  GpProblem<2> p(point, n, 10.0, 0.5, MatX::Identity(2, 2));
  p.prior(0, Vec2(2, 0), Vec2(0, 0), 1e-3, 1e-3).prior(n - 1, Vec2(4, 0), Vec2(0, 0), 1e-3, 0.0);
  p.obstacles(field, {0.2, 0.1}, 3, 1);
  p.velocity_limits({-Vec2(1, 1), Vec2(1, 1), 1e-3, 0.0, 2});
  std::vector<double> extra_times;
  p.extra([&](int, double t) {
    extra_times.push_back(t);
    return std::vector<std::shared_ptr<const graph::Factor>>{};
  });
  const graph::FactorGraph g = p.build();
  const auto c = count_by_name(g);
  EXPECT_EQ(c.at("gp_prior"), n - 1);
  EXPECT_EQ(c.at("obstacle"), n - 1);  // from state 1 on
  EXPECT_EQ(c.at("interpolated_obstacle"), 3 * (n - 1));
  EXPECT_EQ(c.at("velocity_limit"), n);
  EXPECT_EQ(c.at("interpolated_velocity_limit"), 2 * (n - 1));
  EXPECT_EQ(c.count("position_limit"), 0u);
  ASSERT_EQ(extra_times.size(), static_cast<size_t>(n));
  EXPECT_DOUBLE_EQ(extra_times.back(), 12.5);  // t0 + 5·Δt
  EXPECT_DOUBLE_EQ(p.time(2), 11.0);
  // Priors come first.
  EXPECT_EQ(g.factor(0).name(), g.factor(1).name());
  const Trajectory t = p.trajectory(std::vector<VecX>(n, VecX::Zero(4)));
  EXPECT_DOUBLE_EQ(t.t0_s, 10.0);
  EXPECT_DOUBLE_EQ(t.dt_s, 0.5);
}

TEST(GpProblem, IsThePlannersGraph) {
  auto point = std::make_shared<robot::PointRobot>(2, 0.1);
  auto field = std::make_shared<distance::StaticTimedField<2>>(std::make_shared<Wall>());
  PlannerParams params = PlannerParams::point2d_example();
  const Planner<2> planner(point, field, params);
  const PlanRequest r{Vec2(2, 0), Vec2(3, 1), {}, {}, 4.0, 9, 1.5};
  const graph::FactorGraph a = planner.build_graph(r);
  GpProblem<2> p(point, 9, 1.5, 0.5, params.qc * MatX::Identity(2, 2));
  p.prior(0, r.start_q, Vec2::Zero(), params.prior_sigma, params.prior_sigma)
      .prior(8, r.goal_q, Vec2::Zero(), params.prior_sigma, params.prior_sigma)
      .obstacles(field, params.obstacle, params.check_inter);
  const graph::FactorGraph b = p.build();
  ASSERT_EQ(a.size(), b.size());
  const Trajectory line = straight_line(r.start_q, r.goal_q, 1.5, 4.0, 9, point->base_type(),
                                        params.qc * MatX::Identity(2, 2));
  const graph::Values v(line.states);
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a.factor(i).name(), b.factor(i).name()) << i;
  EXPECT_DOUBLE_EQ(a.cost(v), b.cost(v));
}

TEST(GpProblem, RefusesBadShapes) {
  auto point = std::make_shared<robot::PointRobot>(2, 0.1);
  EXPECT_THROW(GpProblem<2>(point, 1, 0.0, 0.5, MatX::Identity(2, 2)), Error);
  EXPECT_THROW(GpProblem<2>(point, 4, 0.0, 0.0, MatX::Identity(2, 2)), Error);
  EXPECT_THROW(GpProblem<2>(nullptr, 4, 0.0, 0.5, MatX::Identity(2, 2)), Error);
  GpProblem<2> p(point, 4, 0.0, 0.5, MatX::Identity(2, 2));
  EXPECT_THROW(p.prior(4, Vec2::Zero(), Vec2::Zero(), 1.0, 1.0), Error);
}

}  // namespace
}  // namespace rhap::planning
