// The planner's no-allocation fast paths against their straightforward oracles: interpolate_state
// vs gp::linear_interpolate / gp::lie_interpolate (values and every Jacobian), GpPriorFactor vs
// R·gp::lie_prior_error / R·gp::linear_prior_error with R·J, and linearize_stored() after
// evaluate_trial()/accept_trial() vs a fresh linearize() (the LM loop's evaluate-once path).
#include <gtest/gtest.h>

#include <random>
#include "rhap/gp/constant_velocity.h"
#include "rhap/gp/lie_prior.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/planning/gp_prior_factor.h"
#include "rhap/planning/interpolation.h"

namespace rhap::planning {
namespace {

VecX random_vec(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

double diff(const MatX& a, const MatX& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.size() == 0) return a.size() ? 1e9 : 0.0;
  return (a - b).cwiseAbs().maxCoeff();
}

MatX stack(const MatX& a, const MatX& b) {
  MatX out(a.rows(), a.cols() + b.cols());
  out << a, b;
  return out;
}

TEST(PlanningFastPaths, InterpolateStateMatchesGpOracles) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    for (const robot::BaseType base : {robot::BaseType::kVector, robot::BaseType::kPlanarSE2}) {
      const int d = base == robot::BaseType::kVector ? 2 + trial % 3 : 3 + trial % 6;
      const MatX Qc = (0.1 + 0.1 * (trial % 4)) * MatX::Identity(d, d);
      const double dt = 0.3 + 0.05 * trial;
      const gp::GpInterpolator ip(dt * ((trial % 7) + 0.5) / 8.0, dt, Qc);
      const VecX xi = random_vec(rng, 2 * d, 2.0), xj = random_vec(rng, 2 * d, 2.0);
      VecX q, v;
      MatX Jqi, Jqj, Jvi, Jvj;
      interpolate_state(base, xi, xj, ip, &q, &v, &Jqi, &Jqj, &Jvi, &Jvj);
      VecX q_ref, v_ref;
      MatX Jqi_ref, Jqj_ref, Jvi_ref, Jvj_ref;
      if (base == robot::BaseType::kVector) {
        MatX Ji, Jj;
        const VecX x = gp::linear_interpolate(xi, xj, ip, &Ji, &Jj);
        q_ref = x.head(d);
        v_ref = x.tail(d);
        Jqi_ref = Ji.topRows(d);
        Jqj_ref = Jj.topRows(d);
        Jvi_ref = Ji.bottomRows(d);
        Jvj_ref = Jj.bottomRows(d);
      } else {
        MatX a, b, c, e, f, g, h, k;
        gp::lie_interpolate(xi.head(d), xi.tail(d), xj.head(d), xj.tail(d), ip, &q_ref, &v_ref, &a,
                            &b, &c, &e, &f, &g, &h, &k);
        Jqi_ref = stack(a, b);
        Jqj_ref = stack(c, e);
        Jvi_ref = stack(f, g);
        Jvj_ref = stack(h, k);
      }
      EXPECT_LT(diff(q, q_ref), 1e-12);
      EXPECT_LT(diff(v, v_ref), 1e-12);
      EXPECT_LT(diff(Jqi, Jqi_ref), 1e-12);
      EXPECT_LT(diff(Jqj, Jqj_ref), 1e-12);
      EXPECT_LT(diff(Jvi, Jvi_ref), 1e-12);
      EXPECT_LT(diff(Jvj, Jvj_ref), 1e-12);
      // Value-only calls agree with the Jacobian calls.
      VecX q2, v2;
      interpolate_state(base, xi, xj, ip, &q2, &v2);
      EXPECT_EQ(diff(q2, q), 0.0);
      EXPECT_EQ(diff(v2, v), 0.0);
    }
  }
}

TEST(PlanningFastPaths, GpPriorFactorMatchesGpOracles) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    for (const robot::BaseType base : {robot::BaseType::kVector, robot::BaseType::kPlanarSE2}) {
      const int d = base == robot::BaseType::kVector ? 2 + trial % 3 : 3 + trial % 6;
      // A non-diagonal Qc too, so R is a full upper-triangular Kronecker product.
      MatX A = random_vec(rng, d * d, 1.0).reshaped(d, d);
      const MatX Qc = trial % 2 ? MatX(0.3 * MatX::Identity(d, d))
                                : MatX(A * A.transpose() + 0.5 * MatX::Identity(d, d));
      const double dt = 0.2 + 0.1 * trial;
      const GpPriorFactor f(0, 1, base, dt, Qc);
      const VecX xi = random_vec(rng, 2 * d, 2.0), xj = random_vec(rng, 2 * d, 2.0);
      VecX e;
      std::vector<MatX> J(2);
      f.evaluate({&xi, &xj}, &e, &J);
      const MatX R = gp::sqrt_information(dt, Qc);
      VecX e_ref;
      MatX Ji_ref, Jj_ref;
      if (base == robot::BaseType::kVector) {
        MatX Ji, Jj;
        e_ref = R * gp::linear_prior_error(xi, xj, dt, &Ji, &Jj);
        Ji_ref = R * Ji;
        Jj_ref = R * Jj;
      } else {
        MatX a, b, c, g;
        e_ref = R * gp::lie_prior_error(xi.head(d), xi.tail(d), xj.head(d), xj.tail(d), dt, &a, &b,
                                        &c, &g);
        Ji_ref = R * stack(a, b);
        Jj_ref = R * stack(c, g);
      }
      const double scale = 1.0 + e_ref.cwiseAbs().maxCoeff() + R.cwiseAbs().maxCoeff();
      EXPECT_LT(diff(e, e_ref), 1e-12 * scale);
      EXPECT_LT(diff(J[0], Ji_ref), 1e-12 * scale);
      EXPECT_LT(diff(J[1], Jj_ref), 1e-12 * scale);
      VecX e2;
      f.evaluate({&xi, &xj}, &e2, nullptr);
      EXPECT_EQ(diff(e2, e), 0.0);
    }
  }
}

TEST(PlanningFastPaths, StoredLinearisationEqualsFreshOne) {
  std::mt19937_64 rng(3);
  const int d = 8, n = 6;
  const MatX Qc = 0.1 * MatX::Identity(d, d);
  graph::FactorGraph g;
  for (int k = 0; k + 1 < n; ++k) {
    g.add(std::make_shared<GpPriorFactor>(k, k + 1, robot::BaseType::kPlanarSE2, 0.5, Qc));
  }
  graph::Values a, b;
  for (int k = 0; k < n; ++k) {
    a.push_back(random_vec(rng, 2 * d, 1.0));
    b.push_back(random_vec(rng, 2 * d, 1.0));
  }
  graph::NormalEquations fresh, stored;
  fresh.setup(g, b);
  stored.setup(g, a);
  ASSERT_EQ(g.linearize(b, &fresh), -1);
  ASSERT_EQ(g.linearize(a, &stored), -1);
  int bad = 0;
  const double cost = g.evaluate_trial(b, &stored, &bad);
  EXPECT_EQ(bad, -1);
  g.accept_trial(&stored);
  ASSERT_EQ(g.linearize_stored(b, &stored), -1);
  EXPECT_EQ(cost, g.cost(b));
  EXPECT_EQ(stored.cost(), fresh.cost());
  EXPECT_EQ(diff(stored.hessian_dense(), fresh.hessian_dense()), 0.0);
  EXPECT_EQ(diff(stored.gradient(), fresh.gradient()), 0.0);
}

}  // namespace
}  // namespace rhap::planning
