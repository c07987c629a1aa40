#include "rhap/gp/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gp/numeric_jacobian.h"
#include "rhap/core/rng.h"

namespace rhap::gp::se2 {
namespace {

using gp::testing::max_abs_diff;
using gp::testing::numeric_jacobian;
constexpr double kPi = std::numbers::pi;

Vec3 random_pose(Rng& rng, double theta_lo = -kPi, double theta_hi = kPi) {
  return Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(theta_lo, theta_hi));
}

// Poses equal up to a multiple of 2π in the angle.
double pose_diff(const Vec3& a, const Vec3& b) {
  return std::max((a.head<2>() - b.head<2>()).cwiseAbs().maxCoeff(),
                  std::abs(wrap_angle(a.z() - b.z())));
}

// Angles that exercise the series branch, its threshold (1e-2), ordinary values, large unwrapped
// values and the neighbourhood of ±π.
std::vector<double> test_angles() {
  return {0.0,  1e-9, -1e-9, 1e-6, -3e-4, 5e-3,       9.999e-3,    1.0001e-2, -1e-2, 0.3,
          -1.2, 2.0,  3.0,   -3.0, 3.14,  kPi - 1e-3, -kPi + 1e-3, 7.0,       -9.5};
}

std::function<VecX(const VecX&)> as_vecx(const std::function<Vec3(const Vec3&)>& f) {
  return [f](const VecX& x) { return VecX(f(Vec3(x))); };
}

TEST(GpSe2, WrapAngleIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.1), 0.1, 1e-15);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.1), -0.1, 1e-15);
  Rng rng(1);
  for (int k = 0; k < 1000; ++k) {
    const double t = rng.uniform(-50, 50);
    const double w = wrap_angle(t);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(t - w, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(GpSe2, ExpLogRoundTrips) {
  Rng rng(2);
  for (double th : test_angles()) {
    for (int k = 0; k < 5; ++k) {
      const Vec3 T(rng.uniform(-3, 3), rng.uniform(-3, 3), th);
      const Vec3 xi = log(T);
      EXPECT_TRUE(xi.allFinite());
      EXPECT_GT(xi.z(), -kPi);
      EXPECT_LE(xi.z(), kPi);
      EXPECT_LT(pose_diff(exp(xi), T), 1e-12) << "theta=" << th;
      if (std::abs(th) < kPi) {
        const Vec3 xi2(rng.uniform(-3, 3), rng.uniform(-3, 3), th);
        EXPECT_LT(max_abs_diff(log(exp(xi2)), xi2), 1e-12) << "theta=" << th;
      }
    }
  }
}

TEST(GpSe2, SmallAngleIsExactAndSmooth) {
  const Vec3 xi0(0.7, -0.4, 0.0);
  EXPECT_EQ(max_abs_diff(exp(xi0), xi0), 0.0);  // pure translation
  EXPECT_EQ(max_abs_diff(log(xi0), xi0), 0.0);
  for (double th : {1e-9, -1e-9, 1e-12}) {
    const Vec3 xi(0.7, -0.4, th);
    EXPECT_LT(max_abs_diff(exp(xi), Vec3(0.7 + 0.2 * th, -0.4 + 0.35 * th, th)), 1e-15);
    EXPECT_LT(max_abs_diff(log(exp(xi)), xi), 1e-15);
  }
  // Both sides of the series threshold agree with an extended-precision closed form.
  for (double th : {1e-4, 3e-3, 9.9999e-3, 1.00001e-2, 0.02}) {
    const long double t = th;
    const long double A = std::sin(t) / t, B = (1.0L - std::cos(t)) / t;
    const Vec3 xi(1.3, 0.6, th);
    const Vec3 ref(static_cast<double>(A * 1.3L - B * 0.6L),
                   static_cast<double>(B * 1.3L + A * 0.6L), th);
    EXPECT_LT(max_abs_diff(exp(xi), ref), 2e-15) << th;
  }
  // The Jacobians are continuous across the threshold (θ moves by 2e-12, entries by < 1e-12).
  Mat3 Ja, Jb, La, Lb;
  exp(Vec3(1.3, 0.6, 1e-2 - 1e-12), &Ja);
  exp(Vec3(1.3, 0.6, 1e-2 + 1e-12), &Jb);
  log(Vec3(1.3, 0.6, 1e-2 - 1e-12), &La);
  log(Vec3(1.3, 0.6, 1e-2 + 1e-12), &Lb);
  EXPECT_LT(max_abs_diff(Ja, Jb), 3e-12);
  EXPECT_LT(max_abs_diff(La, Lb), 3e-12);
}

TEST(GpSe2, NearPiLogWrapsTheAngle) {
  const Vec3 T(1.0, 2.0, kPi);
  const Vec3 xi = log(T);
  EXPECT_DOUBLE_EQ(xi.z(), kPi);
  // α(π) = 0: ρ = (π/2)·(y, −x).
  EXPECT_NEAR(xi.x(), 0.5 * kPi * 2.0, 1e-14);
  EXPECT_NEAR(xi.y(), -0.5 * kPi * 1.0, 1e-14);
  EXPECT_LT(pose_diff(exp(xi), T), 1e-14);
  EXPECT_DOUBLE_EQ(log(Vec3(1.0, 2.0, -kPi)).z(), kPi);
  EXPECT_NEAR(log(Vec3(1.0, 2.0, kPi + 1e-6)).z(), -kPi + 1e-6, 1e-12);
  EXPECT_NEAR(log(Vec3(1.0, 2.0, 6.0)).z(), 6.0 - 2 * kPi, 1e-14);
}

TEST(GpSe2, GroupIdentities) {
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const Vec3 a = random_pose(rng, -10, 10), b = random_pose(rng, -10, 10);
    const Vec3 c = random_pose(rng, -10, 10);
    EXPECT_LT(max_abs_diff(compose(a, inverse(a)), Vec3::Zero()), 1e-14);
    EXPECT_LT(max_abs_diff(compose(inverse(a), a), Vec3::Zero()), 1e-14);
    EXPECT_LT(max_abs_diff(inverse(inverse(a)), a), 1e-14);
    EXPECT_LT(max_abs_diff(between(a, b), compose(inverse(a), b)), 1e-13);
    EXPECT_LT(max_abs_diff(compose(a, between(a, b)), b), 1e-13);
    EXPECT_LT(max_abs_diff(compose(compose(a, b), c), compose(a, compose(b, c))), 1e-13);
    EXPECT_LT(max_abs_diff(inverse(compose(a, b)), compose(inverse(b), inverse(a))), 1e-13);
    EXPECT_EQ(max_abs_diff(compose(a, Vec3::Zero()), a), 0.0);
    // exp is a one-parameter subgroup: Exp(sξ)∘Exp(tξ) = Exp((s+t)ξ).
    const Vec3 xi(rng.normal(), rng.normal(), rng.uniform(-1.5, 1.5));
    EXPECT_LT(max_abs_diff(compose(exp(0.3 * xi), exp(0.7 * xi)), exp(xi)), 1e-13);
  }
}

TEST(GpSe2, JacobiansMatchNumeric) {
  Rng rng(4);
  const double tol = 1e-8;
  for (double th : test_angles()) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 a(rng.uniform(-3, 3), rng.uniform(-3, 3), th);
      const Vec3 b = random_pose(rng, -10, 10);
      Mat3 J1, J2;
      compose(a, b, &J1, &J2);
      EXPECT_LT(max_abs_diff(
                    J1, numeric_jacobian(as_vecx([&](const Vec3& x) { return compose(x, b); }), a)),
                tol);
      EXPECT_LT(max_abs_diff(
                    J2, numeric_jacobian(as_vecx([&](const Vec3& x) { return compose(a, x); }), b)),
                tol);
      inverse(a, &J1);
      EXPECT_LT(
          max_abs_diff(J1, numeric_jacobian(as_vecx([&](const Vec3& x) { return inverse(x); }), a)),
          tol);
      between(a, b, &J1, &J2);
      EXPECT_LT(max_abs_diff(
                    J1, numeric_jacobian(as_vecx([&](const Vec3& x) { return between(x, b); }), a)),
                tol);
      EXPECT_LT(max_abs_diff(
                    J2, numeric_jacobian(as_vecx([&](const Vec3& x) { return between(a, x); }), b)),
                tol);
      log(a, &J1);
      EXPECT_LT(
          max_abs_diff(J1, numeric_jacobian(as_vecx([&](const Vec3& x) { return log(x); }), a)),
          tol)
          << "theta=" << th;
      exp(a, &J1);
      EXPECT_LT(
          max_abs_diff(J1, numeric_jacobian(as_vecx([&](const Vec3& x) { return exp(x); }), a)),
          tol)
          << "theta=" << th;
    }
  }
}

TEST(GpSe2, JacobiansAreFiniteAtZeroAndPi) {
  for (double th : {0.0, kPi, -kPi}) {
    Mat3 J1, J2;
    EXPECT_TRUE(log(Vec3(0.3, -0.2, th), &J1).allFinite());
    EXPECT_TRUE(J1.allFinite());
    EXPECT_TRUE(exp(Vec3(0.3, -0.2, th), &J2).allFinite());
    EXPECT_TRUE(J2.allFinite());
  }
  // At θ = 0 the log Jacobian is [[1, 0, y/2], [0, 1, −x/2], [0, 0, 1]] and exp's is its inverse.
  Mat3 L, E;
  log(Vec3(0.3, -0.2, 0.0), &L);
  exp(Vec3(0.3, -0.2, 0.0), &E);
  Mat3 expected;
  expected << 1, 0, -0.1, 0, 1, -0.15, 0, 0, 1;
  EXPECT_LT(max_abs_diff(L, expected), 1e-15);
  EXPECT_LT(max_abs_diff(L * E, Mat3::Identity()), 1e-15);
}

}  // namespace
}  // namespace rhap::gp::se2
