#include "rhap/gp/lie_prior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gp/numeric_jacobian.h"
#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/gp/se2.h"

namespace rhap::gp {
namespace {

using testing::max_abs_diff;
using testing::numeric_jacobian;
constexpr double kPi = std::numbers::pi;

VecX random_vec(Rng& rng, int n, double scale = 1.0) {
  VecX x(n);
  for (int a = 0; a < n; ++a) x[a] = scale * rng.normal();
  return x;
}

VecX random_config(Rng& rng, int d, double theta) {
  VecX q = random_vec(rng, d);
  q[2] = theta;
  return q;
}

// Configurations equal up to a multiple of 2π in the base angle.
double config_diff(const VecX& a, const VecX& b) {
  VecX d = a - b;
  d[2] = se2::wrap_angle(d[2]);
  return d.cwiseAbs().maxCoeff();
}

MatX random_qc(Rng& rng, int d) {
  MatX A(d, d);
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) A(r, c) = rng.normal();
  return A * A.transpose() / d + 0.2 * MatX::Identity(d, d);
}

// (θ_i, θ_{i+1}) pairs: ordinary, large, and differences that wrap around ±π.
std::vector<std::pair<double, double>> angle_pairs() {
  return {{0.0, 0.0},  {0.2, -0.4}, {3.0, -3.0}, {-3.0, 3.0}, {3.0, 3.1},
          {1e-9, 0.0}, {2.9, -2.8}, {10.0, 7.5}, {-6.0, 0.2}, {0.0, kPi - 1e-3}};
}

TEST(GpLiePrior, ZeroErrorForConstantBodyTwist) {
  Rng rng(21);
  for (int n : {0, 1, 5}) {
    const int d = 3 + n;
    for (double theta : {0.0, 0.5, 3.0, -3.0, 12.0}) {
      const double dt = rng.uniform(0.1, 1.0);
      const VecX q_i = random_config(rng, d, theta);
      VecX v = random_vec(rng, d);
      v[2] = rng.uniform(-2.5, 2.5) / dt;  // |Δt·ω| < π
      const VecX q_ip1 = lie_compose_exp(q_i, dt * v);
      const VecX e = lie_prior_error(q_i, v, q_ip1, v, dt);
      ASSERT_EQ(e.size(), 2 * d);
      EXPECT_LT(e.cwiseAbs().maxCoeff(), 1e-12) << "theta=" << theta << " n=" << n;
    }
  }
}

TEST(GpLiePrior, ReducesToTheLinearPriorWithoutRotation) {
  Rng rng(22);
  for (int n : {0, 2}) {
    const int d = 3 + n;
    const double dt = 0.5;
    VecX q_i = random_vec(rng, d), v_i = random_vec(rng, d);
    VecX q_ip1 = random_vec(rng, d), v_ip1 = random_vec(rng, d);
    q_i[2] = q_ip1[2] = v_i[2] = v_ip1[2] = 0.0;  // θ ≡ 0: body frame = world frame
    VecX x_i(2 * d), x_ip1(2 * d);
    x_i << q_i, v_i;
    x_ip1 << q_ip1, v_ip1;
    const VecX e_lie = lie_prior_error(q_i, v_i, q_ip1, v_ip1, dt);
    const VecX e_lin = linear_prior_error(x_i, x_ip1, dt);
    EXPECT_LT(max_abs_diff(e_lie, -e_lin), 1e-14);  // GPMP2's sign convention differs
  }
}

TEST(GpLiePrior, JacobiansMatchNumeric) {
  Rng rng(23);
  for (int n : {0, 1, 5}) {
    const int d = 3 + n;
    for (const auto& [th_i, th_ip1] : angle_pairs()) {
      const double dt = rng.uniform(0.1, 1.0);
      const VecX q_i = random_config(rng, d, th_i), q_ip1 = random_config(rng, d, th_ip1);
      const VecX v_i = random_vec(rng, d), v_ip1 = random_vec(rng, d);
      MatX J1, J2, J3, J4;
      lie_prior_error(q_i, v_i, q_ip1, v_ip1, dt, &J1, &J2, &J3, &J4);
      const double tol = 1e-7;
      EXPECT_LT(
          max_abs_diff(
              J1,
              numeric_jacobian(
                  [&](const VecX& x) { return lie_prior_error(x, v_i, q_ip1, v_ip1, dt); }, q_i)),
          tol)
          << th_i << " " << th_ip1;
      EXPECT_LT(
          max_abs_diff(
              J2,
              numeric_jacobian(
                  [&](const VecX& x) { return lie_prior_error(q_i, x, q_ip1, v_ip1, dt); }, v_i)),
          tol);
      EXPECT_LT(max_abs_diff(
                    J3, numeric_jacobian(
                            [&](const VecX& x) { return lie_prior_error(q_i, v_i, x, v_ip1, dt); },
                            q_ip1)),
                tol)
          << th_i << " " << th_ip1;
      EXPECT_LT(max_abs_diff(
                    J4, numeric_jacobian(
                            [&](const VecX& x) { return lie_prior_error(q_i, v_i, q_ip1, x, dt); },
                            v_ip1)),
                tol);
    }
  }
}

TEST(GpLiePrior, WrapsTheRelativeAngle) {
  // θ_i = 3.0, θ_{i+1} = −3.0: the relative rotation is 2π − 6 ≈ 0.283, not −6.
  VecX q_i(3), q_ip1(3);
  q_i << 0, 0, 3.0;
  q_ip1 << 0, 0, -3.0;
  const VecX r = lie_log_between(q_i, q_ip1);
  EXPECT_NEAR(r[2], 2 * kPi - 6.0, 1e-14);
  // The same pose written with θ + 2π gives the same residual.
  VecX q_ip1_b = q_ip1;
  q_ip1_b[2] += 2 * kPi;
  EXPECT_LT(max_abs_diff(lie_log_between(q_i, q_ip1_b), r), 1e-14);
}

TEST(GpLieInterpolation, EndpointsReproduceTheStates) {
  Rng rng(24);
  for (int n : {0, 3}) {
    const int d = 3 + n;
    const MatX Qc = random_qc(rng, d);
    for (const auto& [th_i, th_ip1] : angle_pairs()) {
      const double dt = rng.uniform(0.1, 1.0);
      const VecX q_i = random_config(rng, d, th_i), q_ip1 = random_config(rng, d, th_ip1);
      const VecX v_i = random_vec(rng, d), v_ip1 = random_vec(rng, d);
      VecX q, v;
      lie_interpolate(q_i, v_i, q_ip1, v_ip1, GpInterpolator(0.0, dt, Qc), &q, &v);
      EXPECT_EQ(max_abs_diff(q, q_i), 0.0);
      EXPECT_EQ(max_abs_diff(v, v_i), 0.0);
      lie_interpolate(q_i, v_i, q_ip1, v_ip1, GpInterpolator(dt, dt, Qc), &q, &v);
      EXPECT_LT(config_diff(q, q_ip1), 1e-12) << th_i << " " << th_ip1;
      EXPECT_EQ(max_abs_diff(v, v_ip1), 0.0);
      // Unwrapped angle continuity: q(Δt)'s θ is θ_i + wrapped(θ_{i+1} − θ_i).
      EXPECT_NEAR(q[2], th_i + se2::wrap_angle(th_ip1 - th_i), 1e-12);
    }
  }
}

TEST(GpLieInterpolation, ConstantTwistIsInterpolatedExactly) {
  Rng rng(25);
  for (int n : {0, 2}) {
    const int d = 3 + n;
    const MatX Qc = random_qc(rng, d);
    for (double theta : {0.0, 1.0, 3.0, -3.0}) {
      const double dt = 0.5;
      const VecX q_i = random_config(rng, d, theta);
      VecX v = random_vec(rng, d);
      v[2] = rng.uniform(-5.0, 5.0);  // |Δt·ω| < π
      const VecX q_ip1 = lie_compose_exp(q_i, dt * v);
      for (double tau : {0.0, 0.1, 0.25, 0.4, 0.5}) {
        VecX q, vt;
        lie_interpolate(q_i, v, q_ip1, v, GpInterpolator(tau, dt, Qc), &q, &vt);
        EXPECT_LT(max_abs_diff(q, lie_compose_exp(q_i, tau * v)), 1e-12) << tau;
        EXPECT_LT(max_abs_diff(vt, v), 1e-12) << tau;
      }
    }
  }
}

TEST(GpLieInterpolation, MatchesLinearInterpolationWithoutRotation) {
  Rng rng(26);
  const int d = 5;
  const MatX Qc = random_qc(rng, d);
  VecX q_i = random_vec(rng, d), v_i = random_vec(rng, d);
  VecX q_ip1 = random_vec(rng, d), v_ip1 = random_vec(rng, d);
  q_i[2] = q_ip1[2] = v_i[2] = v_ip1[2] = 0.0;
  VecX x_i(2 * d), x_ip1(2 * d);
  x_i << q_i, v_i;
  x_ip1 << q_ip1, v_ip1;
  for (double tau : {0.05, 0.2, 0.33}) {
    const GpInterpolator interp(tau, 0.4, Qc);
    VecX q, v;
    lie_interpolate(q_i, v_i, q_ip1, v_ip1, interp, &q, &v);
    const VecX x = linear_interpolate(x_i, x_ip1, interp);
    EXPECT_LT(max_abs_diff(q, x.head(d)), 1e-14);
    EXPECT_LT(max_abs_diff(v, x.tail(d)), 1e-14);
  }
}

TEST(GpLieInterpolation, JacobiansMatchNumeric) {
  Rng rng(27);
  for (int n : {0, 1, 5}) {
    const int d = 3 + n;
    const MatX Qc = random_qc(rng, d);
    for (const auto& [th_i, th_ip1] : angle_pairs()) {
      const double dt = rng.uniform(0.1, 1.0);
      const GpInterpolator interp(rng.uniform(0.0, dt), dt, Qc);
      const VecX q_i = random_config(rng, d, th_i), q_ip1 = random_config(rng, d, th_ip1);
      const VecX v_i = random_vec(rng, d), v_ip1 = random_vec(rng, d);
      MatX A[4], B[4];
      VecX q, v;
      lie_interpolate(q_i, v_i, q_ip1, v_ip1, interp, &q, &v, &A[0], &A[1], &A[2], &A[3], &B[0],
                      &B[1], &B[2], &B[3]);
      const VecX inputs[4] = {q_i, v_i, q_ip1, v_ip1};
      for (int k = 0; k < 4; ++k) {
        auto eval = [&](const VecX& x, bool want_q) {
          VecX in[4] = {q_i, v_i, q_ip1, v_ip1};
          in[k] = x;
          VecX qq, vv;
          lie_interpolate(in[0], in[1], in[2], in[3], interp, &qq, &vv);
          return want_q ? qq : vv;
        };
        const MatX Nq = numeric_jacobian([&](const VecX& x) { return eval(x, true); }, inputs[k]);
        const MatX Nv = numeric_jacobian([&](const VecX& x) { return eval(x, false); }, inputs[k]);
        EXPECT_LT(max_abs_diff(A[k], Nq), 1e-7) << "q(τ) wrt input " << k << " n=" << n;
        EXPECT_LT(max_abs_diff(B[k], Nv), 1e-7) << "v(τ) wrt input " << k << " n=" << n;
      }
      // Asking for one Jacobian alone gives the same matrix.
      MatX only;
      lie_interpolate(q_i, v_i, q_ip1, v_ip1, interp, nullptr, nullptr, nullptr, nullptr, &only);
      EXPECT_EQ(max_abs_diff(only, A[2]), 0.0);
    }
  }
}

TEST(GpLiePrior, RejectsBadInput) {
  const VecX z3 = VecX::Zero(3), z4 = VecX::Zero(4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lie_prior_error(VecX::Zero(2), VecX::Zero(2), VecX::Zero(2), VecX::Zero(2), 0.5),
               Error);
  EXPECT_THROW(lie_prior_error(z3, z4, z3, z3, 0.5), Error);
  EXPECT_THROW(lie_prior_error(z3, z3, z3, z3, 0.0), Error);
  EXPECT_THROW(lie_prior_error(z3, z3, VecX::Constant(3, nan), z3, 0.5), Error);
  const GpInterpolator interp(0.1, 0.5, MatX::Identity(4, 4));
  VecX q;
  EXPECT_THROW(lie_interpolate(z3, z3, z3, z3, interp, &q), Error);
  EXPECT_NO_THROW(lie_interpolate(z4, z4, z4, z4, interp, &q));
  EXPECT_THROW(lie_compose_exp(z3, z4), Error);
  EXPECT_THROW(lie_log_between(z3, z4), Error);
}

}  // namespace
}  // namespace rhap::gp
