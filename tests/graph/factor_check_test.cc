// The generic factor property check on the test factors, and that it catches a wrong Jacobian.
#include "support/factor_check.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "graph/graph_test_problems.h"

namespace rhap::graph {
namespace {

TEST(FactorCheck, TestFactorsHaveCorrectJacobians) {
  Rng rng(9);
  for (const test::Problem& p :
       {test::range_chain(6, 1), test::trajectory(8, 2), test::curve_fit(10, 3)}) {
    for (const auto& f : p.graph.factors()) {
      std::vector<VecX> x;
      for (int k : f->keys()) {
        VecX v = p.initial.at(k);
        for (int c = 0; c < v.size(); ++c) v[c] += rng.normal(0, 0.1);
        x.push_back(v);
      }
      testing::expect_jacobians_match(*f, x);
    }
  }
  testing::expect_jacobians_match(test::AtanFactor(0, 0.3), {VecX::Constant(1, 1.7)});
  testing::expect_jacobians_match(test::SqrtLimitFactor(0, 2.0), {VecX::Constant(1, 0.5)});
}

TEST(FactorCheck, CatchesAWrongJacobianAndNamesTheFactor) {
  EXPECT_NONFATAL_FAILURE(
      testing::expect_jacobians_match(test::AtanFactor(0, 0.0, true), {VecX::Constant(1, 0.5)}),
      "factor 'atan_wrong_jacobian' key 0");
  EXPECT_NONFATAL_FAILURE(
      testing::expect_jacobians_match(test::BadShapeFactor(0, false), {VecX::Zero(2)}),
      "residual length");
}

TEST(FactorCheck, NumericJacobiansOfALinearFactorAreExact) {
  VecX z(3);
  z << 1, 2, 3;
  const test::BetweenFactor f(0, 1, z, GaussianNoise::isotropic(3, 0.5));
  const std::vector<MatX> J = testing::numeric_jacobians(f, {VecX::Zero(3), VecX::Ones(3)});
  EXPECT_TRUE(J[0].isApprox(-2.0 * MatX::Identity(3, 3), 1e-8));
  EXPECT_TRUE(J[1].isApprox(2.0 * MatX::Identity(3, 3), 1e-8));
}

}  // namespace
}  // namespace rhap::graph
