#pragma once
// Solver for the damped normal equations (H + λD) δ = −g of a linearised factor graph, D = I or
// D = diag(H) (clamped below). Trajectory problems order variables along time and couple only
// near neighbours, so H is block banded and the banded Cholesky (block_banded.h) solves it in
// time linear in the number of variables; wide-band problems use a sparse LDLᵀ (AMD ordering)
// or a dense LLᵀ. Every path reports a matrix that is not positive definite instead of a step.
#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <string>
#include <vector>

#include "rhap/graph/block_banded.h"
#include "rhap/graph/factor_graph.h"

namespace rhap::graph {

enum class LinearSolverType {
  kAuto,    // banded when the band is not much larger than H's pattern, else dense or sparse
  kBanded,  // block-banded Cholesky (in place, O(n·b²·s³))
  kSparse,  // Eigen::SimplicialLDLT with AMD ordering
  kDense,   // Eigen::LLT on the dense matrix
};
const char* to_string(LinearSolverType type);
// "auto" | "banded" | "sparse" | "dense" (rhap::Error otherwise).
LinearSolverType parse_linear_solver(const std::string& name);

class LinearSolver {
 public:
  // kAuto picks banded when the band holds at most kMaxBandFill times the structural non-zeros
  // of tril(H); otherwise dense when dim ≤ kDenseMaxDim or tril(H) is at least kDenseFill full,
  // else sparse.
  static constexpr double kMaxBandFill = 4.0;
  static constexpr int kDenseMaxDim = 64;
  static constexpr double kDenseFill = 0.2;

  // Chooses the method and analyses the pattern of `ne` (call again when its structure changes).
  void prepare(const NormalEquations& ne, LinearSolverType type);
  // The method prepare() chose (never kAuto).
  LinearSolverType method() const { return method_; }

  // δ = −(H + λD)⁻¹ g with D = I, or D = diag(max(H_jj, min_diagonal)) when diagonal_damping.
  // Returns false (and sets message()) when H + λD is not numerically positive definite.
  bool solve(const NormalEquations& ne, double lambda, bool diagonal_damping, double min_diagonal,
             VecX* delta);
  // δᵀDδ of the last successful solve (for the model decrease ½(−gᵀδ + λ δᵀDδ)).
  double delta_D_delta() const { return dDd_; }
  const std::string& message() const { return message_; }

 private:
  // The damping D (length dim) for the current H.
  void damping(const NormalEquations& ne, bool diagonal_damping, double min_diagonal);
  // Index of the variable that owns scalar row r.
  int var_of_row(const NormalEquations& ne, int r) const;

  LinearSolverType method_ = LinearSolverType::kBanded;
  std::string message_;
  double dDd_ = 0.0;
  VecX D_;
  VecX diagH_;
  VecX tmp_;
  // banded
  BlockBandedMatrix band_;
  BandedCholesky banded_;
  // sparse
  Eigen::SparseMatrix<double> sparse_;
  std::vector<int> value_index_;  // per stored scalar of tril(H) in block order: slot in sparse_
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
  // dense
  MatX dense_;
  Eigen::LLT<MatX> llt_;
};

}  // namespace rhap::graph
