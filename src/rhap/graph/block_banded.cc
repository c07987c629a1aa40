#include "rhap/graph/block_banded.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::graph {
namespace {

// In-place dense Cholesky of the lower triangle of S (Eigen's unblocked/blocked LLᵀ on a Ref, no
// copy); the strict upper triangle is not read. A pivot L_cc² must exceed kRelativePivotTol times
// the diagonal of the original matrix, `orig`. Returns the failing column or −1.
int dense_cholesky_lower(MatX& S, const VecX& orig, double* pivot) {
  Eigen::LLT<Eigen::Ref<MatX>, Eigen::Lower> llt(S);
  const int n = static_cast<int>(S.rows());
  for (int c = 0; c < n; ++c) {
    const double d = S(c, c) * S(c, c);
    if (llt.info() != Eigen::Success ||
        !(d > BandedCholesky::kRelativePivotTol * std::abs(orig[c])) || !std::isfinite(d)) {
      *pivot = llt.info() == Eigen::Success ? d : S(c, c);
      // Eigen stops at the first non-positive pivot and leaves S(c, c) as that pivot.
      if (llt.info() != Eigen::Success) {
        for (int k = 0; k < n; ++k) {
          if (!(S(k, k) > 0.0)) return k;
        }
      }
      return c;
    }
  }
  return -1;
}

}  // namespace

BlockBandedMatrix::BlockBandedMatrix(std::vector<int> block_sizes, int bandwidth) {
  resize(block_sizes, bandwidth);
}

void BlockBandedMatrix::resize(const std::vector<int>& block_sizes, int bandwidth) {
  check(bandwidth >= 0, "BlockBandedMatrix", "bandwidth must be >= 0");
  if (block_sizes != sizes_ || bandwidth != bandwidth_) {
    sizes_ = block_sizes;
    bandwidth_ = bandwidth;
    const int n = num_blocks();
    offsets_.assign(n + 1, 0);
    for (int i = 0; i < n; ++i) {
      check(sizes_[i] >= 1, "BlockBandedMatrix", "block sizes must be >= 1");
      offsets_[i + 1] = offsets_[i] + sizes_[i];
    }
    dim_ = offsets_[n];
    blocks_.assign(static_cast<size_t>(n) * (bandwidth_ + 1), MatX());
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - bandwidth_); j <= i; ++j) {
        blocks_[index(i, j)].resize(sizes_[i], sizes_[j]);
      }
    }
  }
  set_zero();
}

void BlockBandedMatrix::set_zero() {
  for (MatX& b : blocks_) b.setZero();
}

MatX BlockBandedMatrix::to_dense() const {
  MatX A = MatX::Zero(dim_, dim_);
  for (int i = 0; i < num_blocks(); ++i) {
    for (int j = std::max(0, i - bandwidth_); j <= i; ++j) {
      const MatX& B = block(i, j);
      if (i == j) {
        A.block(offsets_[i], offsets_[i], sizes_[i], sizes_[i]) = B.selfadjointView<Eigen::Lower>();
      } else {
        A.block(offsets_[i], offsets_[j], sizes_[i], sizes_[j]) = B;
        A.block(offsets_[j], offsets_[i], sizes_[j], sizes_[i]) = B.transpose();
      }
    }
  }
  return A;
}

BlockBandedMatrix BlockBandedMatrix::from_dense(const MatX& A, const std::vector<int>& block_sizes,
                                                int bandwidth) {
  BlockBandedMatrix M(block_sizes, bandwidth);
  check(A.rows() == M.dim() && A.cols() == M.dim(), "BlockBandedMatrix::from_dense",
        "matrix size does not match the block sizes");
  for (int i = 0; i < M.num_blocks(); ++i) {
    for (int j = std::max(0, i - bandwidth); j <= i; ++j) {
      M.block(i, j) = A.block(M.offsets_[i], M.offsets_[j], M.sizes_[i], M.sizes_[j]);
    }
  }
  return M;
}

bool BandedCholesky::factorize(BlockBandedMatrix* A) {
  const int n = A->num_blocks();
  const int b = A->bandwidth();
  failed_block_ = -1;
  message_.clear();
  for (int i = 0; i < n; ++i) {
    const int j0 = std::max(0, i - b);
    // Off-diagonal blocks of block row i, left to right.
    for (int j = j0; j < i; ++j) {
      MatX& Lij = A->block(i, j);
      for (int k = j0; k < j; ++k) Lij.noalias() -= A->block(i, k) * A->block(j, k).transpose();
      // Lij ← Lij · Ljj⁻ᵀ.
      A->block(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(
          Lij);
    }
    MatX& Lii = A->block(i, i);
    diag_ = Lii.diagonal();
    for (int k = j0; k < i; ++k) {
      const MatX& Lik = A->block(i, k);
      Lii.selfadjointView<Eigen::Lower>().rankUpdate(Lik, -1.0);
    }
    double pivot = 0.0;
    const int c = dense_cholesky_lower(Lii, diag_, &pivot);
    if (c >= 0) {
      failed_block_ = i;
      message_ = "matrix is not positive definite: pivot " + std::to_string(pivot) + " at block " +
                 std::to_string(i) + ", row " + std::to_string(c) + " (diagonal entry " +
                 std::to_string(diag_[c]) + ")";
      return false;
    }
  }
  return true;
}

void BandedCholesky::solve_in_place(const BlockBandedMatrix& L, VecX* rhs) const {
  assert(rhs->size() == L.dim());
  const int n = L.num_blocks();
  const int b = L.bandwidth();
  VecX& x = *rhs;
  // Forward: L y = rhs.
  for (int i = 0; i < n; ++i) {
    auto yi = x.segment(L.block_offset(i), L.block_size(i));
    for (int j = std::max(0, i - b); j < i; ++j) {
      yi.noalias() -= L.block(i, j) * x.segment(L.block_offset(j), L.block_size(j));
    }
    L.block(i, i).triangularView<Eigen::Lower>().solveInPlace(yi);
  }
  // Backward: Lᵀ x = y.
  for (int i = n - 1; i >= 0; --i) {
    auto xi = x.segment(L.block_offset(i), L.block_size(i));
    for (int k = i + 1; k <= std::min(n - 1, i + b); ++k) {
      xi.noalias() -= L.block(k, i).transpose() * x.segment(L.block_offset(k), L.block_size(k));
    }
    L.block(i, i).triangularView<Eigen::Lower>().transpose().solveInPlace(xi);
  }
}

}  // namespace rhap::graph
