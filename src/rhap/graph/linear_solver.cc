#include "rhap/graph/linear_solver.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::graph {

const char* to_string(LinearSolverType type) {
  switch (type) {
    case LinearSolverType::kAuto:
      return "auto";
    case LinearSolverType::kBanded:
      return "banded";
    case LinearSolverType::kSparse:
      return "sparse";
    case LinearSolverType::kDense:
      return "dense";
  }
  return "?";
}

LinearSolverType parse_linear_solver(const std::string& name) {
  for (LinearSolverType t : {LinearSolverType::kAuto, LinearSolverType::kBanded,
                             LinearSolverType::kSparse, LinearSolverType::kDense})
    if (name == to_string(t)) return t;
  throw Error("linear solver '" + name + "' is unknown; use auto, banded, sparse or dense");
}

void LinearSolver::prepare(const NormalEquations& ne, LinearSolverType type) {
  const int n = ne.num_vars();
  const int b = ne.bandwidth();
  const long dim = ne.dim();
  if (type == LinearSolverType::kAuto) {
    long band_nnz = 0;
    for (int i = 0; i < n; ++i) {
      band_nnz += static_cast<long>(ne.var_dim(i)) * (ne.var_dim(i) + 1) / 2;
      for (int j = std::max(0, i - b); j < i; ++j) {
        band_nnz += static_cast<long>(ne.var_dim(i)) * ne.var_dim(j);
      }
    }
    const double nnz = static_cast<double>(ne.structural_nonzeros());
    if (band_nnz <= kMaxBandFill * nnz) {
      type = LinearSolverType::kBanded;
    } else if (dim <= kDenseMaxDim || nnz >= kDenseFill * 0.5 * dim * (dim + 1)) {
      type = LinearSolverType::kDense;
    } else {
      type = LinearSolverType::kSparse;
    }
  }
  method_ = type;
  switch (method_) {
    case LinearSolverType::kBanded:
      band_.resize(ne.var_dims(), b);
      break;
    case LinearSolverType::kDense:
      dense_.setZero(dim, dim);
      break;
    case LinearSolverType::kSparse: {
      // Pattern of tril(H); value k of the triplets is the running index of the scalar in block
      // order, so after compression value_index_[k] is where that scalar lives.
      std::vector<Eigen::Triplet<double>> trip;
      trip.reserve(ne.structural_nonzeros());
      for (int s = 0; s < ne.num_blocks(); ++s) {
        const auto [r, c] = ne.entry(s);
        for (int cc = 0; cc < ne.var_dim(c); ++cc) {
          for (int rr = (r == c ? cc : 0); rr < ne.var_dim(r); ++rr) {
            trip.emplace_back(ne.var_offset(r) + rr, ne.var_offset(c) + cc,
                              static_cast<double>(trip.size()));
          }
        }
      }
      sparse_.resize(dim, dim);
      sparse_.setFromTriplets(trip.begin(), trip.end());
      sparse_.makeCompressed();
      value_index_.assign(trip.size(), 0);
      for (int p = 0; p < sparse_.nonZeros(); ++p) {
        value_index_[static_cast<size_t>(sparse_.valuePtr()[p])] = p;
      }
      ldlt_.analyzePattern(sparse_);
      break;
    }
    case LinearSolverType::kAuto:
      break;
  }
}

void LinearSolver::damping(const NormalEquations& ne, bool diagonal_damping, double min_diagonal) {
  diagH_.resize(ne.dim());
  for (int k = 0; k < ne.num_vars(); ++k) {
    diagH_.segment(ne.var_offset(k), ne.var_dim(k)) = ne.block(ne.diagonal_slot(k)).diagonal();
  }
  if (diagonal_damping) {
    D_ = diagH_.cwiseMax(min_diagonal);
  } else {
    D_.setOnes(ne.dim());
  }
}

int LinearSolver::var_of_row(const NormalEquations& ne, int r) const {
  int k = 0;
  while (k + 1 < ne.num_vars() && ne.var_offset(k + 1) <= r) ++k;
  return k;
}

bool LinearSolver::solve(const NormalEquations& ne, double lambda, bool diagonal_damping,
                         double min_diagonal, VecX* delta) {
  message_.clear();
  damping(ne, diagonal_damping, min_diagonal);
  *delta = -ne.gradient();
  switch (method_) {
    case LinearSolverType::kBanded: {
      band_.set_zero();
      for (int s = 0; s < ne.num_blocks(); ++s) {
        const auto [r, c] = ne.entry(s);
        band_.block(r, c) = ne.block(s);
      }
      for (int k = 0; k < ne.num_vars(); ++k) {
        band_.block(k, k).diagonal() += lambda * D_.segment(ne.var_offset(k), ne.var_dim(k));
      }
      if (!banded_.factorize(&band_)) {
        message_ = "banded Cholesky: " + banded_.message();
        return false;
      }
      banded_.solve_in_place(band_, delta);
      break;
    }
    case LinearSolverType::kDense: {
      for (int s = 0; s < ne.num_blocks(); ++s) {
        const auto [r, c] = ne.entry(s);
        dense_.block(ne.var_offset(r), ne.var_offset(c), ne.var_dim(r), ne.var_dim(c)) =
            ne.block(s);
      }
      dense_.diagonal() += lambda * D_;
      llt_.compute(dense_);  // reads the lower triangle only
      bool ok = llt_.info() == Eigen::Success;
      int bad = -1;
      for (int i = 0; ok && i < dense_.rows(); ++i) {
        const double l = llt_.matrixLLT()(i, i);
        if (!(l * l > BandedCholesky::kRelativePivotTol * std::abs(dense_(i, i)))) {
          ok = false;
          bad = i;
        }
      }
      if (!ok) {
        message_ = "dense Cholesky: matrix is not positive definite";
        if (bad >= 0) message_ += " (at variable " + std::to_string(var_of_row(ne, bad)) + ")";
        return false;
      }
      llt_.solveInPlace(*delta);
      break;
    }
    case LinearSolverType::kSparse: {
      double* v = sparse_.valuePtr();
      size_t k = 0;
      for (int s = 0; s < ne.num_blocks(); ++s) {
        const auto [r, c] = ne.entry(s);
        const MatX& B = ne.block(s);
        for (int cc = 0; cc < ne.var_dim(c); ++cc) {
          for (int rr = (r == c ? cc : 0); rr < ne.var_dim(r); ++rr) {
            double x = B(rr, cc);
            if (r == c && rr == cc) x += lambda * D_[ne.var_offset(r) + rr];
            v[value_index_[k++]] = x;
          }
        }
      }
      ldlt_.factorize(sparse_);
      bool ok = ldlt_.info() == Eigen::Success;
      if (ok) {
        const VecX pd = ldlt_.permutationP() * (diagH_ + lambda * D_);
        const VecX& d = ldlt_.vectorD();
        for (int i = 0; ok && i < d.size(); ++i) {
          ok = d[i] > BandedCholesky::kRelativePivotTol * std::abs(pd[i]) && std::isfinite(d[i]);
        }
      }
      if (!ok) {
        message_ = "sparse LDLT: matrix is not positive definite";
        return false;
      }
      tmp_ = ldlt_.solve(*delta);
      delta->swap(tmp_);
      break;
    }
    case LinearSolverType::kAuto:
      message_ = "LinearSolver::solve called before prepare()";
      return false;
  }
  if (!delta->allFinite()) {
    message_ = std::string(to_string(method_)) + " solve produced a non-finite step";
    return false;
  }
  dDd_ = delta->dot(D_.cwiseProduct(*delta));
  return true;
}

}  // namespace rhap::graph
