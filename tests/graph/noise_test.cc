#include "rhap/graph/noise.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"

namespace rhap::graph {
namespace {

MatX random_spd(int n, Rng& rng) {
  MatX A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = rng.normal();
  return A * A.transpose() + 0.5 * MatX::Identity(n, n);
}

TEST(GaussianNoise, IsotropicAndDiagonalWhitenByInverseSigma) {
  const GaussianNoise iso = GaussianNoise::isotropic(3, 0.5);
  EXPECT_EQ(iso.dim(), 3);
  EXPECT_TRUE(iso.is_diagonal());
  EXPECT_TRUE(iso.whiten(VecX(Vec3(1, 2, 3))).isApprox(VecX(Vec3(2, 4, 6))));
  VecX s(2);
  s << 0.1, 2.0;
  const GaussianNoise diag = GaussianNoise::diagonal(s);
  MatX M(2, 2);
  M << 1, 2, 3, 4;
  MatX expected(2, 2);
  expected << 10, 20, 1.5, 2;
  EXPECT_TRUE(diag.whiten(M).isApprox(expected));
}

TEST(GaussianNoise, FullCovarianceGivesUpperRWithRtRInverseSigma) {
  Rng rng(7);
  for (int n : {1, 2, 5, 8}) {
    const MatX S = random_spd(n, rng);
    const GaussianNoise g = GaussianNoise::covariance(S);
    const MatX& R = g.sqrt_information();
    EXPECT_TRUE(R.isUpperTriangular(1e-14));
    EXPECT_TRUE((R.transpose() * R).isApprox(S.inverse(), 1e-9)) << n;
    // ½‖Rv‖² = ½ vᵀΣ⁻¹v, and matrices whiten column by column.
    VecX v = VecX::Random(n);
    EXPECT_NEAR(g.whiten(v).squaredNorm(), v.dot(S.inverse() * v), 1e-9 * v.squaredNorm());
    MatX J = MatX::Random(n, 3);
    EXPECT_TRUE(g.whiten(J).isApprox(R * J, 1e-12));
    const GaussianNoise gi = GaussianNoise::information(S.inverse());
    EXPECT_TRUE(gi.sqrt_information().isApprox(R, 1e-8));
  }
}

TEST(GaussianNoise, RejectsBadSigmasAndNonSpdMatrices) {
  EXPECT_THROW(GaussianNoise::isotropic(2, 0.0), Error);
  EXPECT_THROW(GaussianNoise::isotropic(2, -1.0), Error);
  EXPECT_THROW(GaussianNoise::isotropic(2, std::numeric_limits<double>::infinity()), Error);
  EXPECT_THROW(GaussianNoise::isotropic(2, std::nan("")), Error);
  EXPECT_THROW(GaussianNoise::isotropic(0, 1.0), Error);
  EXPECT_THROW(GaussianNoise::diagonal(VecX(Vec2(1.0, 0.0))), Error);
  EXPECT_THROW(GaussianNoise::diagonal(VecX()), Error);
  MatX indefinite(2, 2);
  indefinite << 1, 2, 2, 1;
  EXPECT_THROW(GaussianNoise::covariance(indefinite), Error);
  MatX asym(2, 2);
  asym << 2, 1, 0, 2;
  EXPECT_THROW(GaussianNoise::covariance(asym), Error);
  EXPECT_THROW(GaussianNoise::covariance(MatX::Zero(2, 2)), Error);
  EXPECT_THROW(GaussianNoise::covariance(MatX::Identity(2, 3)), Error);
  try {
    GaussianNoise::covariance(indefinite);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rhap::graph
