#include "rhap/graph/block_banded.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "rhap/core/rng.h"

namespace rhap::graph {
namespace {

// A random SPD matrix with exact block bandwidth b: Σ_w J_wᵀJ_w over windows of b+1
// consecutive blocks, plus a small ridge.
MatX random_banded_spd(const std::vector<int>& sizes, int b, Rng& rng) {
  const int n = static_cast<int>(sizes.size());
  std::vector<int> off(n + 1, 0);
  for (int i = 0; i < n; ++i) off[i + 1] = off[i] + sizes[i];
  MatX A = MatX::Zero(off[n], off[n]);
  for (int w = 0; w < n; ++w) {
    const int last = std::min(n - 1, w + b);
    const int cols = off[last + 1] - off[w];
    MatX J(cols + 2, cols);
    for (int r = 0; r < J.rows(); ++r)
      for (int c = 0; c < J.cols(); ++c) J(r, c) = rng.normal();
    A.block(off[w], off[w], cols, cols) += J.transpose() * J;
  }
  A.diagonal().array() += 1e-3;
  return A;
}

struct Case {
  int n;
  int b;
  std::vector<int> sizes;
};

TEST(BandedCholesky, MatchesDenseLltOnRandomBandedSystems) {
  Rng rng(11);
  std::vector<Case> cases;
  for (int n : {1, 2, 3, 7, 25, 60}) {
    for (int b : {0, 1, 2}) {
      for (int s : {1, 3, 16}) cases.push_back({n, b, std::vector<int>(n, s)});
      std::vector<int> mixed(n);
      for (int i = 0; i < n; ++i) mixed[i] = 1 + (i * 7) % 5;
      cases.push_back({n, b, mixed});
    }
  }
  for (const Case& c : cases) {
    const MatX A = random_banded_spd(c.sizes, c.b, rng);
    BlockBandedMatrix M = BlockBandedMatrix::from_dense(A, c.sizes, c.b);
    ASSERT_TRUE(M.to_dense().isApprox(A)) << "band must hold all of A";
    const VecX rhs = VecX::Random(A.rows());
    const VecX expected = A.llt().solve(rhs);
    BandedCholesky chol;
    ASSERT_TRUE(chol.factorize(&M)) << chol.message();
    VecX x = rhs;
    chol.solve_in_place(M, &x);
    const double err = (x - expected).norm() / expected.norm();
    EXPECT_LT(err, 1e-9) << "n=" << c.n << " b=" << c.b << " s0=" << c.sizes[0];
    EXPECT_LT((A * x - rhs).norm(), 1e-8 * rhs.norm() * A.norm());
  }
}

TEST(BandedCholesky, FactorIsTheDenseCholeskyFactor) {
  Rng rng(3);
  const std::vector<int> sizes = {2, 3, 1, 4, 2};
  const MatX A = random_banded_spd(sizes, 2, rng);
  BlockBandedMatrix M = BlockBandedMatrix::from_dense(A, sizes, 2);
  BandedCholesky chol;
  ASSERT_TRUE(chol.factorize(&M));
  // Assemble L from the band (lower triangle of diagonal blocks only).
  MatX L = MatX::Zero(A.rows(), A.cols());
  for (int i = 0; i < M.num_blocks(); ++i)
    for (int j = std::max(0, i - 2); j <= i; ++j) {
      MatX B = M.block(i, j);
      if (i == j) B = MatX(B.triangularView<Eigen::Lower>());
      L.block(M.block_offset(i), M.block_offset(j), sizes[i], sizes[j]) = B;
    }
  const MatX Ld = A.llt().matrixL();
  EXPECT_TRUE(L.isApprox(Ld, 1e-10));
}

TEST(BandedCholesky, ReportsNonPositiveDefiniteMatrices) {
  Rng rng(5);
  const std::vector<int> sizes(6, 3);
  MatX A = random_banded_spd(sizes, 1, rng);
  // Indefinite: flip the sign of a late diagonal block's dominant part.
  MatX B = A;
  B.block(12, 12, 3, 3) -= 1e3 * MatX::Identity(3, 3);
  BlockBandedMatrix M = BlockBandedMatrix::from_dense(B, sizes, 1);
  BandedCholesky chol;
  EXPECT_FALSE(chol.factorize(&M));
  EXPECT_EQ(chol.failed_block(), 4);
  EXPECT_NE(chol.message().find("not positive definite"), std::string::npos) << chol.message();
  // Singular: a variable nobody constrains.
  MatX S = A;
  S.row(7).setZero();
  S.col(7).setZero();
  M = BlockBandedMatrix::from_dense(S, sizes, 1);
  EXPECT_FALSE(chol.factorize(&M));
  EXPECT_EQ(chol.failed_block(), 2);
  // NaN never passes.
  MatX N = A;
  N(0, 0) = std::nan("");
  M = BlockBandedMatrix::from_dense(N, sizes, 1);
  EXPECT_FALSE(chol.factorize(&M));
}

}  // namespace
}  // namespace rhap::graph
