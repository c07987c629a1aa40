#pragma once
// Ceres as an independent oracle and peer for rhap's solvers: every rhap Factor becomes a
// ceres::CostFunction (dynamic parameter block sizes; Jacobians copied into Ceres' row-major
// buffers) over parameter blocks that are copies of the Values. Ceres minimises ½Σ‖r‖², the same
// cost as rhap. Tests and benchmarks only (src/ never depends on Ceres).
#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "rhap/graph/factor_graph.h"
#include "rhap/graph/values.h"

namespace rhap::testing {

class FactorCostFunction : public ceres::CostFunction {
 public:
  FactorCostFunction(std::shared_ptr<const graph::Factor> factor, const graph::Values& values)
      : factor_(std::move(factor)) {
    set_num_residuals(factor_->dim());
    for (int k : factor_->keys()) {
      mutable_parameter_block_sizes()->push_back(static_cast<int32_t>(values.at(k).size()));
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    std::vector<VecX> x(sizes.size());
    std::vector<const VecX*> ptrs(sizes.size());
    for (size_t j = 0; j < sizes.size(); ++j) {
      x[j] = Eigen::Map<const VecX>(parameters[j], sizes[j]);
      ptrs[j] = &x[j];
    }
    VecX e;
    std::vector<MatX> J;
    if (jacobians != nullptr) J.resize(sizes.size());
    factor_->evaluate(ptrs, &e, jacobians != nullptr ? &J : nullptr);
    if (e.size() != num_residuals() || !e.allFinite()) return false;
    Eigen::Map<VecX>(residuals, num_residuals()) = e;
    if (jacobians != nullptr) {
      using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
      for (size_t j = 0; j < sizes.size(); ++j) {
        if (jacobians[j] == nullptr) continue;
        Eigen::Map<RowMajor>(jacobians[j], num_residuals(), sizes[j]) = J[j];
      }
    }
    return true;
  }

 private:
  std::shared_ptr<const graph::Factor> factor_;
};

struct CeresOptions {
  // DENSE_QR is the careful default for small problems; SPARSE_NORMAL_CHOLESKY for larger ones.
  ceres::LinearSolverType linear_solver = ceres::DENSE_QR;
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-14;
  int max_num_iterations = 1000;
  double initial_trust_region_radius = 1e4;  // Ceres' default (= 1/λ₀)
};

// A rhap problem as a ceres::Problem whose parameter blocks live here. Build once, then
// set_values() / solve() as often as needed (benchmarks time only solve()).
class CeresProblem {
 public:
  CeresProblem(const graph::FactorGraph& graph, const graph::Values& values) : values_(values) {
    for (const auto& f : graph.factors()) {
      std::vector<double*> blocks;
      for (int k : f->keys()) blocks.push_back(values_.at(k).data());
      problem_.AddResidualBlock(new FactorCostFunction(f, values_), nullptr, blocks);
    }
  }
  CeresProblem(const CeresProblem&) = delete;
  CeresProblem& operator=(const CeresProblem&) = delete;

  // Overwrites the parameters (same shapes) without rebuilding the problem.
  void set_values(const graph::Values& values) {
    for (int k = 0; k < values.size(); ++k) values_.at(k) = values.at(k);
  }
  const graph::Values& values() const { return values_; }
  ceres::Problem& problem() { return problem_; }

  static ceres::Solver::Options solver_options(const CeresOptions& o) {
    ceres::Solver::Options opt;
    opt.minimizer_type = ceres::TRUST_REGION;
    opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    opt.linear_solver_type = o.linear_solver;
    opt.function_tolerance = o.function_tolerance;
    opt.gradient_tolerance = o.gradient_tolerance;
    opt.parameter_tolerance = o.parameter_tolerance;
    opt.max_num_iterations = o.max_num_iterations;
    opt.initial_trust_region_radius = o.initial_trust_region_radius;
    opt.num_threads = 1;
    opt.logging_type = ceres::SILENT;
    opt.minimizer_progress_to_stdout = false;
    return opt;
  }

  ceres::Solver::Summary solve(const CeresOptions& o = {}) {
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(o), &problem_, &summary);
    return summary;
  }

 private:
  graph::Values values_;  // parameter blocks (VecX storage never moves after construction)
  ceres::Problem problem_;
};

struct CeresSolution {
  graph::Values values;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool usable = false;  // summary.IsSolutionUsable()
  ceres::Solver::Summary summary;
};

// Solves the problem with Ceres from `initial` (carefully: tight tolerances, many iterations).
inline CeresSolution solve_with_ceres(const graph::FactorGraph& graph, const graph::Values& initial,
                                      const CeresOptions& options = {}) {
  CeresProblem p(graph, initial);
  CeresSolution s;
  s.summary = p.solve(options);
  s.values = p.values();
  s.initial_cost = s.summary.initial_cost;
  s.final_cost = s.summary.final_cost;
  s.usable = s.summary.IsSolutionUsable();
  return s;
}

}  // namespace rhap::testing
