#include "rhap/gp/constant_velocity.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "gp/numeric_jacobian.h"
#include "rhap/core/error.h"
#include "rhap/core/rng.h"

namespace rhap::gp {
namespace {

using testing::max_abs_diff;
using testing::numeric_jacobian;

MatX random_spd(Rng& rng, int d) {
  MatX A(d, d);
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) A(r, c) = rng.normal();
  return A * A.transpose() / d + 0.2 * MatX::Identity(d, d);
}

MatX random_diag(Rng& rng, int d) {
  VecX diag(d);
  for (int a = 0; a < d; ++a) diag[a] = rng.uniform(0.05, 3.0);
  return diag.asDiagonal();
}

VecX random_vec(Rng& rng, int n, double scale = 1.0) {
  VecX x(n);
  for (int a = 0; a < n; ++a) x[a] = scale * rng.normal();
  return x;
}

// Q(τ) as the integral ∫₀^τ Φ(s)·[0; I]·Qc·[0, I]·Φ(s)ᵀ ds of the process noise, by Simpson's
// rule (exact: the integrand is quadratic in s). Independent of q_matrix; Q(0) = 0.
MatX process_covariance(double tau, const MatX& Qc) {
  const int d = static_cast<int>(Qc.rows());
  auto integrand = [&](double s) {
    MatX G(2 * d, d);
    G << s * MatX::Identity(d, d), MatX::Identity(d, d);
    return MatX(G * Qc * G.transpose());
  };
  return tau / 6.0 * (integrand(0.0) + 4.0 * integrand(0.5 * tau) + integrand(tau));
}

// Φ(τ) built from the ODE ẋ = [[0, I], [0, 0]]·x: exp of a nilpotent matrix, I + τ·A.
MatX transition(double tau, int d) {
  MatX A = MatX::Zero(2 * d, 2 * d);
  A.topRightCorner(d, d).setIdentity();
  return MatX::Identity(2 * d, 2 * d) + tau * A;
}

std::vector<MatX> test_qcs(Rng& rng) {
  std::vector<MatX> qcs;
  for (int d = 1; d <= 8; ++d) {
    qcs.push_back(random_diag(rng, d));
    qcs.push_back(random_spd(rng, d));
  }
  qcs.push_back(0.1 * MatX::Identity(8, 8));  // the HSR planner's Qc
  return qcs;
}

TEST(GpConstantVelocity, PhiMatchesTheTransitionAndComposes) {
  for (int d = 1; d <= 8; ++d) {
    for (double a : {0.0, 0.1, 0.5, 2.0}) {
      EXPECT_EQ(max_abs_diff(phi(a, d), transition(a, d)), 0.0);
      for (double b : {0.05, 0.3, 1.7}) {
        EXPECT_LT(max_abs_diff(phi(a, d) * phi(b, d), phi(a + b, d)), 1e-14);
      }
      EXPECT_LT(max_abs_diff(phi(a, d) * phi(-a, d), MatX::Identity(2 * d, 2 * d)), 1e-14);
    }
  }
}

TEST(GpConstantVelocity, QMatrixIsTheIntegratedProcessNoise) {
  Rng rng(11);
  for (const MatX& Qc : test_qcs(rng)) {
    for (double tau : {0.01, 0.125, 0.5, 1.0, 3.0}) {
      const MatX Q = q_matrix(tau, Qc);
      EXPECT_LT(max_abs_diff(Q, process_covariance(tau, Qc)), 1e-13 * (1 + Q.norm()));
      EXPECT_LT(max_abs_diff(Q, Q.transpose()), 1e-15 * (1 + Q.norm()));
    }
  }
}

TEST(GpConstantVelocity, QTimesQInverseIsIdentity) {
  Rng rng(12);
  for (const MatX& Qc : test_qcs(rng)) {
    const int d = static_cast<int>(Qc.rows());
    const MatX I = MatX::Identity(2 * d, 2 * d);
    for (double tau : {0.05, 0.125, 0.5, 1.0, 2.5}) {
      const MatX Q = q_matrix(tau, Qc), Qi = q_inverse(tau, Qc);
      EXPECT_LT(max_abs_diff(Q * Qi, I), 1e-10) << "d=" << d << " tau=" << tau;
      EXPECT_LT(max_abs_diff(Qi * Q, I), 1e-10) << "d=" << d << " tau=" << tau;
    }
  }
}

TEST(GpConstantVelocity, SqrtInformationIsAnUpperCholeskyFactorOfQInverse) {
  Rng rng(13);
  for (const MatX& Qc : test_qcs(rng)) {
    const int d = static_cast<int>(Qc.rows());
    for (double dt : {1e-3, 0.1, 0.5, 2.0}) {
      const MatX R = sqrt_information(dt, Qc);
      ASSERT_EQ(R.rows(), 2 * d);
      ASSERT_EQ(R.cols(), 2 * d);
      EXPECT_EQ(MatX(R.triangularView<Eigen::StrictlyLower>()).cwiseAbs().maxCoeff(), 0.0);
      const MatX Qi = q_inverse(dt, Qc);
      EXPECT_LT(max_abs_diff(R.transpose() * R, Qi), 1e-12 * Qi.cwiseAbs().maxCoeff())
          << "d=" << d << " dt=" << dt;
      // Whitening: R·Q·Rᵀ = I (checked where Q is not too ill-conditioned to form).
      if (dt >= 0.1) {
        EXPECT_LT(max_abs_diff(R * q_matrix(dt, Qc) * R.transpose(), MatX::Identity(2 * d, 2 * d)),
                  1e-10);
      }
    }
  }
}

TEST(GpConstantVelocity, InterpolationMatchesTheGpmp2Formula) {
  Rng rng(14);
  for (const MatX& Qc : test_qcs(rng)) {
    const int d = static_cast<int>(Qc.rows());
    for (double dt : {0.2, 0.5, 1.5}) {
      for (double frac : {0.1, 0.25, 0.5, 0.77, 0.9}) {
        const double tau = frac * dt;
        // Λ = Φ(τ) − Q(τ)Φ(Δt−τ)ᵀQ(Δt)⁻¹Φ(Δt), Ψ = Q(τ)Φ(Δt−τ)ᵀQ(Δt)⁻¹, as GPMP2 writes them.
        const MatX Psi = q_matrix(tau, Qc) * phi(dt - tau, d).transpose() * q_inverse(dt, Qc);
        const MatX Lambda = phi(tau, d) - Psi * phi(dt, d);
        EXPECT_LT(max_abs_diff(lambda_matrix(tau, dt, Qc), Lambda), 1e-11);
        EXPECT_LT(max_abs_diff(psi_matrix(tau, dt, Qc), Psi), 1e-11);
        const GpInterpolator interp(tau, dt, Qc);
        EXPECT_EQ(max_abs_diff(interp.lambda(), lambda_matrix(tau, dt, Qc)), 0.0);
        EXPECT_EQ(max_abs_diff(interp.psi(), psi_matrix(tau, dt, Qc)), 0.0);
        // Λ(τ) + Ψ(τ)Φ(Δt) = Φ(τ): a constant-velocity trajectory is interpolated exactly.
        EXPECT_LT(max_abs_diff(interp.lambda() + interp.psi() * phi(dt, d), phi(tau, d)), 1e-14);
      }
    }
  }
}

// The dense oracle: the posterior mean of x(τ) given x(0) = x_i, x(Δt) = x_{i+1} from the joint
// Gaussian of [x(0), x(τ), x(Δt)] (x(0) ~ N(0, P0), then the constant-velocity process), by a
// generic dense solve.
VecX dense_posterior_mean(const VecX& x_i, const VecX& x_ip1, double tau, double dt, const MatX& Qc,
                          const MatX& P0) {
  const int n = static_cast<int>(x_i.size()), d = n / 2;
  const MatX F1 = transition(tau, d), F2 = transition(dt - tau, d);
  const MatX S00 = P0;
  const MatX S10 = F1 * P0;
  const MatX S11 = F1 * P0 * F1.transpose() + process_covariance(tau, Qc);
  const MatX S20 = F2 * S10;
  const MatX S21 = F2 * S11;
  const MatX S22 = F2 * S11 * F2.transpose() + process_covariance(dt - tau, Qc);
  MatX joint(3 * n, 3 * n);
  joint << S00, S10.transpose(), S20.transpose(), S10, S11, S21.transpose(), S20, S21, S22;
  // Condition block 1 (x(τ)) on blocks 0 and 2.
  MatX S_oo(2 * n, 2 * n), S_to(n, 2 * n);
  S_oo << joint.block(0, 0, n, n), joint.block(0, 2 * n, n, n), joint.block(2 * n, 0, n, n),
      joint.block(2 * n, 2 * n, n, n);
  S_to << joint.block(n, 0, n, n), joint.block(n, 2 * n, n, n);
  VecX obs(2 * n);
  obs << x_i, x_ip1;
  return S_to * S_oo.fullPivLu().solve(obs);
}

TEST(GpConstantVelocity, InterpolationEqualsTheDenseGaussianPosteriorMean) {
  Rng rng(15);
  for (const MatX& Qc : test_qcs(rng)) {
    const int d = static_cast<int>(Qc.rows());
    const MatX P0 = random_spd(rng, 2 * d);
    for (double dt : {0.25, 0.5, 1.0}) {
      for (double frac : {0.0, 0.1, 0.37, 0.5, 0.8, 1.0}) {
        const double tau = frac * dt;
        const VecX x_i = random_vec(rng, 2 * d), x_ip1 = random_vec(rng, 2 * d);
        const VecX oracle = dense_posterior_mean(x_i, x_ip1, tau, dt, Qc, P0);
        const GpInterpolator interp(tau, dt, Qc);
        const VecX mean = interp.lambda() * x_i + interp.psi() * x_ip1;
        EXPECT_LT(max_abs_diff(mean, oracle), 1e-8) << "d=" << d << " tau=" << tau;
        EXPECT_LT(max_abs_diff(linear_interpolate(x_i, x_ip1, interp), mean), 1e-14);
      }
    }
  }
}

TEST(GpConstantVelocity, InterpolationEndpointsAreExact) {
  Rng rng(16);
  for (const MatX& Qc : test_qcs(rng)) {
    const int d = static_cast<int>(Qc.rows());
    const MatX I = MatX::Identity(2 * d, 2 * d), Z = MatX::Zero(2 * d, 2 * d);
    for (double dt : {0.1, 0.5, 0.3}) {
      EXPECT_EQ(max_abs_diff(lambda_matrix(0.0, dt, Qc), I), 0.0);
      EXPECT_EQ(max_abs_diff(psi_matrix(0.0, dt, Qc), Z), 0.0);
      EXPECT_EQ(max_abs_diff(lambda_matrix(dt, dt, Qc), Z), 0.0);
      EXPECT_EQ(max_abs_diff(psi_matrix(dt, dt, Qc), I), 0.0);
      const VecX x_i = random_vec(rng, 2 * d), x_ip1 = random_vec(rng, 2 * d);
      EXPECT_EQ(max_abs_diff(linear_interpolate(x_i, x_ip1, GpInterpolator(0.0, dt, Qc)), x_i),
                0.0);
      EXPECT_EQ(max_abs_diff(linear_interpolate(x_i, x_ip1, GpInterpolator(dt, dt, Qc)), x_ip1),
                0.0);
    }
  }
}

TEST(GpConstantVelocity, LinearInterpolationJacobiansMatchNumeric) {
  Rng rng(17);
  const MatX Qc = random_spd(rng, 4);
  const GpInterpolator interp(0.3, 0.5, Qc);
  const VecX x_i = random_vec(rng, 8), x_ip1 = random_vec(rng, 8);
  MatX J_a, J_b;
  linear_interpolate(x_i, x_ip1, interp, &J_a, &J_b);
  EXPECT_LT(max_abs_diff(
                J_a, numeric_jacobian(
                         [&](const VecX& x) { return linear_interpolate(x, x_ip1, interp); }, x_i)),
            1e-8);
  EXPECT_LT(max_abs_diff(
                J_b, numeric_jacobian(
                         [&](const VecX& x) { return linear_interpolate(x_i, x, interp); }, x_ip1)),
            1e-8);
}

TEST(GpConstantVelocity, LinearPriorErrorIsZeroForConstantVelocity) {
  Rng rng(18);
  for (int d = 1; d <= 8; ++d) {
    const double dt = rng.uniform(0.05, 2.0);
    const VecX q = random_vec(rng, d), v = random_vec(rng, d);
    VecX x_i(2 * d), x_ip1(2 * d);
    x_i << q, v;
    x_ip1 << q + dt * v, v;
    EXPECT_LT(linear_prior_error(x_i, x_ip1, dt).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT(max_abs_diff(linear_prior_error(x_i, x_ip1, dt), phi(dt, d) * x_i - x_ip1), 1e-14);
  }
}

TEST(GpConstantVelocity, LinearPriorJacobiansAndWhitenedCost) {
  Rng rng(19);
  for (int d = 1; d <= 8; ++d) {
    const MatX Qc = (d % 2) ? random_spd(rng, d) : random_diag(rng, d);
    const double dt = rng.uniform(0.05, 2.0);
    const VecX x_i = random_vec(rng, 2 * d), x_ip1 = random_vec(rng, 2 * d);
    MatX J_a, J_b;
    const VecX e = linear_prior_error(x_i, x_ip1, dt, &J_a, &J_b);
    EXPECT_LT(max_abs_diff(
                  J_a, numeric_jacobian(
                           [&](const VecX& x) { return linear_prior_error(x, x_ip1, dt); }, x_i)),
              1e-8);
    EXPECT_LT(max_abs_diff(
                  J_b, numeric_jacobian(
                           [&](const VecX& x) { return linear_prior_error(x_i, x, dt); }, x_ip1)),
              1e-8);
    const double cost_white = 0.5 * (sqrt_information(dt, Qc) * e).squaredNorm();
    const double cost_closed = 0.5 * e.dot(q_inverse(dt, Qc) * e);
    const double cost_dense = 0.5 * e.dot(q_matrix(dt, Qc).fullPivLu().solve(e));
    EXPECT_NEAR(cost_white, cost_closed, 1e-11 * cost_closed);
    EXPECT_NEAR(cost_white, cost_dense, 1e-8 * cost_dense);
  }
}

TEST(GpConstantVelocity, RejectsBadInput) {
  const MatX Qc = MatX::Identity(2, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(phi(nan, 2), Error);
  EXPECT_THROW(phi(0.1, 0), Error);
  for (double t : {0.0, -0.1, nan, inf}) {
    EXPECT_THROW(q_matrix(t, Qc), Error);
    EXPECT_THROW(q_inverse(t, Qc), Error);
    EXPECT_THROW(sqrt_information(t, Qc), Error);
    EXPECT_THROW(GpInterpolator(0.0, t, Qc), Error);
  }
  EXPECT_THROW(lambda_matrix(-1e-9, 0.5, Qc), Error);
  EXPECT_THROW(psi_matrix(0.5 + 1e-9, 0.5, Qc), Error);
  EXPECT_THROW(GpInterpolator(nan, 0.5, Qc), Error);
  EXPECT_NO_THROW(GpInterpolator(0.0, 0.5, Qc));
  EXPECT_NO_THROW(GpInterpolator(0.5, 0.5, Qc));

  MatX nonsym(2, 2), indefinite(2, 2), semidefinite(2, 2);
  nonsym << 1, 0.5, 0, 1;
  indefinite << 1, 2, 2, 1;
  semidefinite << 1, 1, 1, 1;
  for (const MatX& bad : {MatX(MatX::Identity(2, 3)), MatX(), nonsym, indefinite, semidefinite,
                          MatX(MatX::Zero(2, 2)), MatX(MatX::Constant(1, 1, nan))}) {
    EXPECT_THROW(q_matrix(0.5, bad), Error);
    EXPECT_THROW(q_inverse(0.5, bad), Error);
    EXPECT_THROW(sqrt_information(0.5, bad), Error);
    EXPECT_THROW(GpInterpolator(0.1, 0.5, bad), Error);
    EXPECT_THROW(lambda_matrix(0.1, 0.5, bad), Error);
  }
  try {
    q_matrix(0.5, indefinite);
    FAIL() << "expected rhap::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("gp::q_matrix"), std::string::npos);
  }

  EXPECT_THROW(linear_prior_error(VecX::Zero(3), VecX::Zero(3), 0.5), Error);
  EXPECT_THROW(linear_prior_error(VecX::Zero(4), VecX::Zero(6), 0.5), Error);
  EXPECT_THROW(linear_prior_error(VecX::Zero(4), VecX::Zero(4), 0.0), Error);
  EXPECT_THROW(linear_prior_error(VecX::Constant(4, nan), VecX::Zero(4), 0.5), Error);
  EXPECT_THROW(linear_interpolate(VecX::Zero(6), VecX::Zero(6), GpInterpolator(0.1, 0.5, Qc)),
               Error);
}

}  // namespace
}  // namespace rhap::gp
