#include "rhap/graph/levenberg_marquardt.h"

#include <gtest/gtest.h>

#include <cmath>

#include "graph/graph_test_problems.h"
#include "peers/ceres_bridge.h"
#include "rhap/core/error.h"

namespace rhap::graph {
namespace {

using test::Problem;

// Tight settings so both solvers stop at the optimum to working precision.
LmParams tight_lm() {
  LmParams p;
  p.relative_error_tol = 1e-13;
  p.absolute_error_tol = 0.0;
  p.max_iterations = 500;
  return p;
}

void expect_same_optimum(const Values& a, double cost_a, const Values& b, double cost_b,
                         const std::string& what) {
  EXPECT_NEAR(cost_a, cost_b, 1e-6 * std::max(cost_b, 1e-12)) << what;
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (int k = 0; k < a.size(); ++k)
    worst = std::max(worst, (a.at(k) - b.at(k)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-5) << what;
}

struct Named {
  std::string name;
  Problem problem;
};

std::vector<Named> problems() {
  return {{"range_chain", test::range_chain(12, 21)},
          {"curve_fit", test::curve_fit(60, 22)},
          {"trajectory_80", test::trajectory(80, 23)}};
}

TEST(LevenbergMarquardt, ReachesTheCeresOptimum) {
  for (const Named& np : problems()) {
    const Problem& p = np.problem;
    const testing::CeresSolution ref = testing::solve_with_ceres(p.graph, p.initial);
    ASSERT_TRUE(ref.usable) << ref.summary.BriefReport();
    for (bool diag : {false, true}) {
      LmParams params = tight_lm();
      params.diagonal_damping = diag;
      Values v = p.initial;
      const SolveResult r = solve_lm(p.graph, &v, params);
      EXPECT_EQ(r.status, SolveStatus::kConverged) << np.name << ": " << r.message;
      EXPECT_NEAR(r.initial_cost, ref.initial_cost, 1e-9 * ref.initial_cost);
      EXPECT_DOUBLE_EQ(r.final_cost, p.graph.cost(v));
      expect_same_optimum(v, r.final_cost, ref.values, ref.final_cost,
                          np.name + (diag ? " (diagonal damping)" : ""));
      EXPECT_GT(r.iterations, 0);
      EXPECT_GE(r.timings.total_ms(), r.timings.ms("linearize"));
    }
  }
}

TEST(LevenbergMarquardt, EveryLinearSolverGivesTheSameOptimum) {
  const Problem p = test::range_chain(15, 31);
  Values ref = p.initial;
  LmParams params = tight_lm();
  params.linear_solver = LinearSolverType::kDense;
  const SolveResult rd = solve_lm(p.graph, &ref, params);
  ASSERT_TRUE(rd.ok()) << rd.message;
  EXPECT_EQ(rd.linear_solver, LinearSolverType::kDense);
  for (LinearSolverType t : {LinearSolverType::kBanded, LinearSolverType::kSparse}) {
    params.linear_solver = t;
    Values v = p.initial;
    const SolveResult r = solve_lm(p.graph, &v, params);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.linear_solver, t);
    expect_same_optimum(v, r.final_cost, ref, rd.final_cost, to_string(t));
  }
}

// Pure Gauss–Newton overshoots from far starts (it may stop with kCostIncreased there); from a
// start near the optimum of a small-residual problem it converges to it. (range_chain is left
// out: its range residuals' curvature dominates the weak priors, and GN does not converge.)
TEST(GaussNewton, ReachesTheCeresOptimumFromNearby) {
  Rng rng(5);
  for (const Named& np : problems()) {
    if (np.name == "range_chain") continue;
    const Problem& p = np.problem;
    const testing::CeresSolution ref = testing::solve_with_ceres(p.graph, p.initial);
    Values start = ref.values;
    for (int k = 0; k < start.size(); ++k) {
      for (int c = 0; c < start.at(k).size(); ++c) start.at(k)[c] += rng.normal(0, 0.02);
    }
    GnParams params;
    params.relative_error_tol = 1e-13;
    params.absolute_error_tol = 0.0;
    Values v = start;
    const SolveResult r = solve_gauss_newton(p.graph, &v, params);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << np.name << ": " << r.message;
    expect_same_optimum(v, r.final_cost, ref.values, ref.final_cost, np.name);
  }
}

TEST(LevenbergMarquardt, WorkspaceReuseGivesIdenticalResults) {
  const Problem p = test::trajectory(30, 41);
  SolverWorkspace ws;
  Values a = p.initial, b = p.initial, c = p.initial;
  const SolveResult ra = solve_lm(p.graph, &a, {}, &ws);
  const SolveResult rb = solve_lm(p.graph, &b, {}, &ws);
  const SolveResult rc = solve_lm(p.graph, &c, {});
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.final_cost, rb.final_cost);
  EXPECT_EQ(ra.final_cost, rc.final_cost);
  for (int k = 0; k < a.size(); ++k) EXPECT_EQ(a.at(k), b.at(k));
  // A different graph through the same workspace.
  const Problem q = test::range_chain(7, 42);
  Values d = q.initial, e = q.initial;
  EXPECT_EQ(solve_lm(q.graph, &d, {}, &ws).final_cost, solve_lm(q.graph, &e, {}).final_cost);
}

// Gauss–Newton on e = atan(x) from x = 2 overshoots to x ≈ −3.5 where the cost is higher.
TEST(GaussNewton, StopsAtTheBestIterateWhenAStepRaisesTheCost) {
  FactorGraph g;
  g.add(std::make_shared<test::AtanFactor>(0));
  Values v({VecX::Constant(1, 2.0)});
  const SolveResult r = solve_gauss_newton(g, &v);
  EXPECT_EQ(r.status, SolveStatus::kCostIncreased) << r.message;
  EXPECT_EQ(v.at(0)[0], 2.0);
  EXPECT_EQ(r.final_cost, r.initial_cost);
  EXPECT_EQ(r.iterations, 1);
}

TEST(LevenbergMarquardt, RejectsCostIncreasesAndStillConverges) {
  FactorGraph g;
  g.add(std::make_shared<test::AtanFactor>(0, 0.5));
  Values v({VecX::Constant(1, 3.0)});
  LmParams params;
  params.lambda_initial = 1e-8;  // the first try is a pure GN step, which raises the cost
  params.lambda_min = 1e-8;
  params.absolute_error_tol = 1e-20;
  params.relative_error_tol = 0.0;
  const SolveResult r = solve_lm(g, &v, params);
  EXPECT_EQ(r.status, SolveStatus::kConverged) << r.message;
  EXPECT_NEAR(v.at(0)[0], 0.5, 1e-9);
  EXPECT_LT(r.final_cost, r.initial_cost);
}

// A factor whose Jacobian has the wrong sign: every step raises the cost, λ overflows, and the
// values are exactly the initial ones (the best seen).
TEST(LevenbergMarquardt, LambdaOverflowKeepsTheBestValues) {
  FactorGraph g;
  g.add(std::make_shared<test::AtanFactor>(0, 0.0, /*wrong_sign=*/true));
  Values v({VecX::Constant(1, 1.0)});
  const SolveResult r = solve_lm(g, &v);
  EXPECT_EQ(r.status, SolveStatus::kLambdaOverflow) << r.message;
  EXPECT_EQ(v.at(0)[0], 1.0);
  EXPECT_EQ(r.final_cost, r.initial_cost);
  EXPECT_NE(r.message.find("best iterate"), std::string::npos) << r.message;
}

TEST(LevenbergMarquardt, NeverReturnsAWorseIterate) {
  // Many random starts of a non-convex problem, a loose and a tight budget.
  Rng rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    Problem p = test::range_chain(8, 100 + trial);
    for (int k = 0; k < p.initial.size(); ++k) p.initial.at(k) += 2.0 * VecX::Random(2);
    for (int iters : {1, 2, 5, 100}) {
      Values v = p.initial;
      LmParams params;
      params.max_iterations = iters;
      params.lambda_initial = std::pow(10.0, rng.uniform(-8, 2));
      const SolveResult r = solve_lm(p.graph, &v, params);
      EXPECT_LE(r.final_cost, r.initial_cost);
      EXPECT_DOUBLE_EQ(p.graph.cost(v), r.final_cost);
      EXPECT_NE(r.status, SolveStatus::kNumericalFailure) << r.message;
    }
  }
}

TEST(LevenbergMarquardt, MaxIterationsIsReported) {
  const Problem p = test::trajectory(40, 51);
  Values v = p.initial;
  LmParams params = tight_lm();
  params.max_iterations = 1;
  const SolveResult r = solve_lm(p.graph, &v, params);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations) << r.message;
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(r.final_cost, r.initial_cost);
}

TEST(LevenbergMarquardt, NanResidualIsANumericalFailureNamingTheFactor) {
  // NaN at the initial values.
  {
    FactorGraph g;
    g.add(std::make_shared<test::PriorFactor>(0, VecX::Constant(1, 5.0),
                                              GaussianNoise::isotropic(1, 1.0)));
    g.add(std::make_shared<test::SqrtLimitFactor>(0, 1.0));
    Values v({VecX::Constant(1, 2.0)});
    const SolveResult r = solve_lm(g, &v);
    EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
    EXPECT_NE(r.message.find("'sqrt_limit'"), std::string::npos) << r.message;
    EXPECT_EQ(v.at(0)[0], 2.0);
    EXPECT_EQ(r.iterations, 0);
  }
  // NaN at a trial step: the prior pulls x to 5, past the sqrt's limit 1.5.
  for (bool gn : {false, true}) {
    FactorGraph g;
    g.add(std::make_shared<test::PriorFactor>(0, VecX::Constant(1, 5.0),
                                              GaussianNoise::isotropic(1, 1.0)));
    g.add(std::make_shared<test::SqrtLimitFactor>(0, 1.5));
    Values v({VecX::Constant(1, 0.0)});
    const SolveResult r = gn ? solve_gauss_newton(g, &v) : solve_lm(g, &v);
    EXPECT_EQ(r.status, SolveStatus::kNumericalFailure) << r.message;
    EXPECT_NE(r.message.find("'sqrt_limit'"), std::string::npos) << r.message;
    EXPECT_EQ(v.at(0)[0], 0.0);
    EXPECT_EQ(r.final_cost, r.initial_cost);
  }
  // Non-finite initial values are invalid input.
  {
    FactorGraph g;
    g.add(std::make_shared<test::AtanFactor>(0));
    Values v({VecX::Constant(1, std::nan(""))});
    EXPECT_EQ(solve_lm(g, &v).status, SolveStatus::kInvalidInput);
  }
}

TEST(LevenbergMarquardt, BadKeysAndShapesThrow) {
  Problem p = test::range_chain(4, 1);
  p.graph.add(std::make_shared<test::RangeFactor>(1, 9, 1.0, 1.0));
  Values v = p.initial;
  EXPECT_THROW(solve_lm(p.graph, &v), Error);
  EXPECT_THROW(solve_gauss_newton(p.graph, &v), Error);
  Problem q = test::range_chain(4, 1);
  q.graph.add(std::make_shared<test::BadShapeFactor>(0, true));
  v = q.initial;
  try {
    solve_lm(q.graph, &v);
    ADD_FAILURE() << "expected rhap::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'bad_shape'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_lm(q.graph, nullptr), Error);
}

TEST(LevenbergMarquardt, ParamsAreValidated) {
  const Problem p = test::curve_fit(5, 1);
  const auto throws = [&](const LmParams& params) {
    Values v = p.initial;
    EXPECT_THROW(solve_lm(p.graph, &v, params), Error);
  };
  LmParams a;
  a.lambda_initial = -1.0;
  throws(a);
  LmParams b;
  b.max_iterations = 0;
  throws(b);
  LmParams c;
  c.lambda_factor = 1.0;
  throws(c);
  LmParams d;
  d.relative_error_tol = -1e-3;
  throws(d);
  LmParams e;
  e.lambda_max = 1e-9;
  throws(e);
  LmParams f;
  f.lambda_min = 0.0;
  throws(f);
  LmParams nan;
  nan.absolute_error_tol = std::nan("");
  throws(nan);
  GnParams g;
  g.max_iterations = 0;
  Values v = p.initial;
  EXPECT_THROW(solve_gauss_newton(p.graph, &v, g), Error);
  EXPECT_NO_THROW(LmParams().validate());
  EXPECT_NO_THROW(LmParams::gpmp2_original().validate());
}

TEST(LevenbergMarquardt, Gpmp2PresetMatchesTheRelease) {
  const LmParams p = LmParams::gpmp2_original();
  EXPECT_EQ(p.lambda_initial, 100.0);
  EXPECT_EQ(p.relative_error_tol, 1e-2);
  EXPECT_EQ(p.max_iterations, 50);
  EXPECT_EQ(p.absolute_error_tol, 0.0);
  // It still solves a problem, stopping earlier than the tight settings.
  const Problem q = test::trajectory(20, 61);
  Values v = q.initial;
  const SolveResult r = solve_lm(q.graph, &v, p);
  EXPECT_EQ(r.status, SolveStatus::kConverged) << r.message;
  EXPECT_LT(r.final_cost, r.initial_cost);
}

TEST(LevenbergMarquardt, AlreadyOptimalAndEmptyProblemsConverge) {
  const Problem p = test::range_chain(6, 71);
  Values v = p.initial;
  ASSERT_TRUE(solve_lm(p.graph, &v, tight_lm()).ok());
  const Values opt = v;
  const SolveResult again = solve_lm(p.graph, &v, tight_lm());
  EXPECT_EQ(again.status, SolveStatus::kConverged) << again.message;
  EXPECT_LE(again.final_cost, again.initial_cost);
  Values none({VecX::Zero(2)});
  const SolveResult empty = solve_lm(FactorGraph(), &none);
  EXPECT_EQ(empty.status, SolveStatus::kConverged);
  EXPECT_EQ(empty.iterations, 0);
}

}  // namespace
}  // namespace rhap::graph
