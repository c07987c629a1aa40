#include "rhap/graph/factor_graph.h"

#include <gtest/gtest.h>

#include "graph/graph_test_problems.h"
#include "rhap/core/error.h"
#include "rhap/graph/linear_solver.h"
#include "support/factor_check.h"

namespace rhap::graph {
namespace {

using test::Problem;

// Stacked whitened residual and Jacobian of the whole graph, the slow obvious oracle.
void stacked(const FactorGraph& g, const Values& v, VecX* e, MatX* J) {
  std::vector<int> off(v.size() + 1, 0);
  for (int k = 0; k < v.size(); ++k) off[k + 1] = off[k] + v.at(k).size();
  int rows = 0;
  for (const auto& f : g.factors()) rows += f->dim();
  e->setZero(rows);
  J->setZero(rows, off.back());
  int r = 0;
  for (const auto& f : g.factors()) {
    std::vector<VecX> x;
    for (int k : f->keys()) x.push_back(v.at(k));
    std::vector<MatX> Jf = testing::analytic_jacobians(*f, x);
    std::vector<const VecX*> p;
    for (const VecX& xi : x) p.push_back(&xi);
    VecX ef;
    f->evaluate(p, &ef, nullptr);
    e->segment(r, f->dim()) = ef;
    for (size_t a = 0; a < f->keys().size(); ++a) {
      const int k = f->keys()[a];
      J->block(r, off[k], f->dim(), v.at(k).size()) = Jf[a];
    }
    r += f->dim();
  }
}

TEST(FactorGraph, CostAndNormalEquationsMatchTheStackedSystem) {
  for (const Problem& p :
       {test::range_chain(9, 1), test::trajectory(12, 2), test::curve_fit(20, 3)}) {
    VecX e;
    MatX J;
    stacked(p.graph, p.initial, &e, &J);
    EXPECT_NEAR(p.graph.cost(p.initial), 0.5 * e.squaredNorm(), 1e-9 * e.squaredNorm());
    NormalEquations ne;
    ne.setup(p.graph, p.initial);
    ASSERT_EQ(p.graph.linearize(p.initial, &ne), -1);
    EXPECT_NEAR(ne.cost(), 0.5 * e.squaredNorm(), 1e-9 * e.squaredNorm());
    const MatX H = J.transpose() * J;
    EXPECT_TRUE(ne.hessian_dense().isApprox(H, 1e-12));
    EXPECT_TRUE(ne.gradient().isApprox(J.transpose() * e, 1e-12));
    EXPECT_EQ(ne.bandwidth(), p.graph.bandwidth());
    int bad = 7;
    EXPECT_DOUBLE_EQ(p.graph.cost(p.initial, &ne, &bad), p.graph.cost(p.initial));
    EXPECT_EQ(bad, -1);
  }
  EXPECT_EQ(test::range_chain(9, 1).graph.bandwidth(), 2);
  EXPECT_EQ(test::trajectory(12, 2).graph.bandwidth(), 1);
  EXPECT_EQ(test::curve_fit(5, 3).graph.bandwidth(), 0);
}

TEST(FactorGraph, ValidateNamesTheOffendingFactor) {
  Problem p = test::range_chain(4, 1);
  EXPECT_NO_THROW(p.graph.validate(p.initial));
  EXPECT_THROW(p.graph.add(nullptr), Error);

  FactorGraph out_of_range = p.graph;
  out_of_range.add(std::make_shared<test::RangeFactor>(2, 4, 1.0, 1.0));
  try {
    out_of_range.validate(p.initial);
    ADD_FAILURE() << "expected rhap::Error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'range'"), std::string::npos) << m;
    EXPECT_NE(m.find("key 4 is out of range"), std::string::npos) << m;
  }
  NormalEquations ne;
  EXPECT_THROW(ne.setup(out_of_range, p.initial), Error);

  FactorGraph negative = p.graph;
  negative.add(std::make_shared<test::RangeFactor>(-1, 2, 1.0, 1.0));
  EXPECT_THROW(negative.validate(p.initial), Error);

  FactorGraph repeated = p.graph;
  repeated.add(std::make_shared<test::RangeFactor>(1, 1, 1.0, 1.0));
  EXPECT_THROW(repeated.validate(p.initial), Error);

  FactorGraph bad_residual = p.graph;
  bad_residual.add(std::make_shared<test::BadShapeFactor>(0, false));
  EXPECT_THROW(bad_residual.validate(p.initial), Error);

  FactorGraph bad_jacobian = p.graph;
  bad_jacobian.add(std::make_shared<test::BadShapeFactor>(0, true));
  try {
    bad_jacobian.validate(p.initial);
    ADD_FAILURE() << "expected rhap::Error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'bad_shape'"), std::string::npos) << m;
    EXPECT_NE(m.find("Jacobian wrt key 0"), std::string::npos) << m;
  }
}

// The three linear solvers agree on (H + λD) δ = −g, and kAuto picks by structure.
TEST(LinearSolver, AllMethodsAgree) {
  for (const Problem& p : {test::range_chain(30, 4), test::trajectory(40, 5)}) {
    NormalEquations ne;
    ne.setup(p.graph, p.initial);
    ASSERT_EQ(p.graph.linearize(p.initial, &ne), -1);
    for (bool diag : {false, true}) {
      const double lambda = 1e-3;
      MatX A = ne.hessian_dense();
      VecX D = diag ? VecX(A.diagonal().cwiseMax(1e-6)) : VecX::Ones(A.rows());
      A.diagonal() += lambda * D;
      const VecX expected = A.llt().solve(-ne.gradient());
      for (LinearSolverType t : {LinearSolverType::kAuto, LinearSolverType::kBanded,
                                 LinearSolverType::kSparse, LinearSolverType::kDense}) {
        LinearSolver s;
        s.prepare(ne, t);
        if (t == LinearSolverType::kAuto) {
          EXPECT_EQ(s.method(), LinearSolverType::kBanded);
        }
        VecX delta;
        ASSERT_TRUE(s.solve(ne, lambda, diag, 1e-6, &delta)) << s.message();
        EXPECT_LT((delta - expected).norm(), 1e-8 * expected.norm()) << to_string(t);
        EXPECT_NEAR(s.delta_D_delta(), delta.dot(D.cwiseProduct(delta)),
                    1e-9 * delta.squaredNorm() * D.maxCoeff());
      }
    }
  }
  // A factor from the first to the last variable makes the band wide: not banded any more.
  Problem p = test::range_chain(60, 4);
  p.graph.add(std::make_shared<test::RangeFactor>(0, 59, 1.0, 1.0));
  NormalEquations ne;
  ne.setup(p.graph, p.initial);
  LinearSolver s;
  s.prepare(ne, LinearSolverType::kAuto);
  EXPECT_NE(s.method(), LinearSolverType::kBanded);
  ASSERT_EQ(p.graph.linearize(p.initial, &ne), -1);
  VecX delta;
  EXPECT_TRUE(s.solve(ne, 1e-4, false, 1e-6, &delta)) << s.message();
}

TEST(LinearSolver, ReportsSingularSystemsForEveryMethod) {
  // A variable that no factor touches: H is singular, λ = 0 (Gauss–Newton) must fail.
  Problem p = test::range_chain(5, 1);
  p.initial.push_back(VecX::Zero(2));
  NormalEquations ne;
  ne.setup(p.graph, p.initial);
  ASSERT_EQ(p.graph.linearize(p.initial, &ne), -1);
  for (LinearSolverType t :
       {LinearSolverType::kBanded, LinearSolverType::kSparse, LinearSolverType::kDense}) {
    LinearSolver s;
    s.prepare(ne, t);
    VecX delta;
    EXPECT_FALSE(s.solve(ne, 0.0, false, 1e-6, &delta)) << to_string(t);
    EXPECT_NE(s.message().find("not positive definite"), std::string::npos) << s.message();
    EXPECT_TRUE(s.solve(ne, 1e-6, false, 1e-6, &delta)) << to_string(t) << s.message();
  }
}

}  // namespace
}  // namespace rhap::graph
