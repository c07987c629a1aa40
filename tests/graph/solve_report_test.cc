// What a solve reports: the log of accepted steps (costs falling, λ and rejections per step), a
// one-line brief, and a graph that describes each factor with its current error.
#include <gtest/gtest.h>

#include "rhap/graph/factor_graph.h"
#include "rhap/graph/levenberg_marquardt.h"

namespace rhap::graph {
namespace {

// e = x² − c: a root of c, a little nonlinear.
class SquareFactor final : public Factor {
 public:
  SquareFactor(int key, double c) : Factor({key}, 1), c_(c) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    const double v = (*x[0])[0];
    *e = VecX::Constant(1, v * v - c_);
    if (J) (*J)[0] = MatX::Constant(1, 1, 2.0 * v);
  }
  std::string name() const override { return "square"; }

 private:
  double c_;
};

// e = 10·(x_a − x_b): the two variables agree.
class TieFactor final : public Factor {
 public:
  TieFactor(int a, int b) : Factor({a, b}, 1) {}
  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override {
    *e = VecX::Constant(1, 10.0 * ((*x[0])[0] - (*x[1])[0]));
    if (J) {
      (*J)[0] = MatX::Constant(1, 1, 10.0);
      (*J)[1] = MatX::Constant(1, 1, -10.0);
    }
  }
  std::string name() const override { return "tie"; }
};

TEST(SolveReport, LogsEveryAcceptedStepAndBriefsTheSolve) {
  FactorGraph g;
  g.add(std::make_shared<SquareFactor>(0, 2.0));
  g.add(std::make_shared<SquareFactor>(1, 2.0));
  g.add(std::make_shared<TieFactor>(0, 1));
  Values v(std::vector<VecX>{VecX::Constant(1, 3.0), VecX::Constant(1, 1.0)});
  LmParams p;
  p.relative_error_tol = 1e-8;
  p.absolute_error_tol = 1e-14;
  const SolveResult r = solve_lm(g, &v, p);
  ASSERT_EQ(r.status, SolveStatus::kConverged) << r.message;
  EXPECT_NEAR(v.at(0)[0], std::sqrt(2.0), 1e-6);
  ASSERT_FALSE(r.log.empty());
  double previous = r.initial_cost;
  for (const SolveResult::Step& s : r.log) {
    EXPECT_LT(s.cost, previous);  // each accepted step lowers the cost
    EXPECT_GT(s.lambda, 0.0);
    EXPECT_GE(s.rejected, 0);
    EXPECT_LE(s.iteration, r.iterations);
    previous = s.cost;
  }
  EXPECT_DOUBLE_EQ(r.log.back().cost, r.final_cost);
  const std::string b = r.brief();
  EXPECT_NE(b.find("converged after " + std::to_string(r.iterations) + " iterations"),
            std::string::npos)
      << b;
  EXPECT_NE(b.find("accepted steps"), std::string::npos) << b;
}

TEST(SolveReport, TheGraphDescribesItsFactorsMostCostlyFirst) {
  FactorGraph g;
  g.add(std::make_shared<SquareFactor>(0, 2.0));
  g.add(std::make_shared<TieFactor>(0, 1));
  const Values v(std::vector<VecX>{VecX::Constant(1, 1.0), VecX::Constant(1, 0.5)});
  // square: e = 1 − 2 = −1, cost 0.5; tie: e = 5, cost 12.5.
  EXPECT_EQ(g.describe(0, v), "factor #0 'square' (keys 0): cost 0.5, max |e_j| 1");
  const std::string report = g.report(v);
  EXPECT_LT(report.find("'tie'"), report.find("'square'")) << report;
  EXPECT_NE(report.find("cost 12.5"), std::string::npos) << report;
}

}  // namespace
}  // namespace rhap::graph
