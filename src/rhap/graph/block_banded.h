#pragma once
// Symmetric positive-definite block-banded matrices and their in-place Cholesky factorisation.
// A is split into n×n blocks (block i has size s_i) with A_ij = 0 for |i − j| > b. Then A = LLᵀ
// keeps the band: L_ij = (A_ij − Σ_{k<j} L_ik L_jkᵀ) L_jj⁻ᵀ and L_ii = chol(A_ii − Σ_{k<i} L_ik
// L_ikᵀ), with k only over the band, so factorising costs O(n·b²·s³) — linear in n.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::graph {

class BlockBandedMatrix {
 public:
  BlockBandedMatrix() = default;
  // Zero matrix with the given block sizes and block bandwidth b ≥ 0.
  BlockBandedMatrix(std::vector<int> block_sizes, int bandwidth);

  // Re-shapes (allocating only when the shape changes) and sets every entry to zero.
  void resize(const std::vector<int>& block_sizes, int bandwidth);
  void set_zero();

  int num_blocks() const { return static_cast<int>(sizes_.size()); }
  int bandwidth() const { return bandwidth_; }
  int block_size(int i) const { return sizes_[i]; }
  int block_offset(int i) const { return offsets_[i]; }
  int dim() const { return dim_; }

  // Block (i, j) of the lower band, 0 ≤ i − j ≤ b (s_i × s_j). Diagonal blocks are stored in full.
  MatX& block(int i, int j) { return blocks_[index(i, j)]; }
  const MatX& block(int i, int j) const { return blocks_[index(i, j)]; }
  bool in_band(int i, int j) const { return i >= j && i - j <= bandwidth_; }

  // The symmetric matrix as dense (for tests and small fallbacks); reads the lower band.
  MatX to_dense() const;
  // The lower band of a dense symmetric matrix (entries outside the band are dropped).
  static BlockBandedMatrix from_dense(const MatX& A, const std::vector<int>& block_sizes,
                                      int bandwidth);

 private:
  int index(int i, int j) const { return i * (bandwidth_ + 1) + (i - j); }

  std::vector<int> sizes_;
  std::vector<int> offsets_;
  int bandwidth_ = 0;
  int dim_ = 0;
  std::vector<MatX> blocks_;  // row i holds (i, i), (i, i−1), …, (i, i−b); missing ones are 0×0
};

// In-place banded Cholesky of a BlockBandedMatrix.
class BandedCholesky {
 public:
  // A pivot d_c (the c-th Schur complement diagonal) counts as non-positive when
  // d_c ≤ kRelativePivotTol · A_cc (or is not finite): A is then not (numerically) positive
  // definite and factorize() fails.
  static constexpr double kRelativePivotTol = 1e-13;

  // Overwrites *A with its Cholesky factor L (lower band). Returns false when A is not positive
  // definite; message() then names the block and the pivot, and *A is garbage.
  bool factorize(BlockBandedMatrix* A);
  // Solves L Lᵀ x = rhs in place using the factor from the last successful factorize().
  void solve_in_place(const BlockBandedMatrix& L, VecX* rhs) const;

  const std::string& message() const { return message_; }
  // Block at which the last factorisation failed, −1 if it succeeded.
  int failed_block() const { return failed_block_; }

 private:
  std::string message_;
  int failed_block_ = -1;
  VecX diag_;  // original diagonal of the current block (scratch)
};

}  // namespace rhap::graph
