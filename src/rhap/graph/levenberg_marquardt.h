#pragma once
// Levenberg–Marquardt and Gauss–Newton on a FactorGraph. Each iteration linearises at x and
// solves (H + λD) δ = −g (H = ΣJᵀJ, g = ΣJᵀe, D = I or diag(H); λ = 0 for Gauss–Newton). LM
// accepts x + δ only when it lowers cost = ½Σ‖e‖² and divides λ by lambda_factor, otherwise it
// multiplies λ and re-solves without relinearising (Marquardt 1963; GTSAM's LM with fixed lambda
// factor). Both always leave the best iterate seen in *values, never a worse one.
#include <string>

#include "rhap/core/timer.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/graph/linear_solver.h"
#include "rhap/graph/values.h"

namespace rhap::graph {

struct LmParams {
  double lambda_initial = 1e-5;  // λ₀, the damping of the first step (GTSAM's default)
  double lambda_factor =
      10.0;  // λ ← λ·factor after a rejected step, λ/factor after an accepted one
  double lambda_max = 1e10;   // give up (kLambdaOverflow) when λ would exceed this
  double lambda_min = 1e-12;  // λ never drops below this after accepted steps
  // Converged when an accepted step lowers the cost by less than this fraction of it,
  // (prev − new)/prev < relative_error_tol.
  double relative_error_tol = 1e-5;
  // Converged when the cost itself falls below this (GTSAM's errorTol; 0 disables).
  double absolute_error_tol = 1e-5;
  // Converged when an accepted step lowers the cost by less than this, prev − new <
  // absolute_decrease_tol (GTSAM's absoluteErrorTol; 0 disables).
  double absolute_decrease_tol = 0.0;
  int max_iterations = 100;  // linearisations (each with its inner λ retries); ≥ 1
  // false: D = I (GTSAM's default); true: D = diag(H), each entry clamped to ≥ min_diagonal.
  bool diagonal_damping = false;
  double min_diagonal = 1e-6;  // lower clamp of diag(H) under diagonal damping (GTSAM's value)
  LinearSolverType linear_solver = LinearSolverType::kAuto;  // see linear_solver.h

  // GPMP2's BatchTrajOptimizer with opt_type LM (original-release.md §2.6): λ₀ = 100,
  // relativeErrorTol = rel_thresh = 1e-2, max_iter = 50. GPMP2 does not set GTSAM's errorTol
  // (default 0) or absoluteErrorTol (default 1e-5, a bound on the absolute decrease), so here
  // absolute_error_tol = 0 and absolute_decrease_tol = 1e-5. GTSAM's lambdaUpperBound is 1e5.
  static LmParams gpmp2_original();

  template <class V>
  void visit(V& v) {
    v.field("lambda_initial", lambda_initial, "λ₀, the damping of the first step");
    v.field("lambda_factor", lambda_factor,
            "λ·factor after a rejected step, λ/factor after an accepted one");
    v.field("lambda_max", lambda_max, "give up (lambda_overflow) when λ would exceed this");
    v.field("lambda_min", lambda_min, "λ never drops below this");
    v.field("relative_error_tol", relative_error_tol, "converged: (prev − new)/prev below this");
    v.field("absolute_error_tol", absolute_error_tol, "converged: the cost below this (0: off)");
    v.field("absolute_decrease_tol", absolute_decrease_tol,
            "converged: prev − new below this (0: off)");
    v.field("max_iterations", max_iterations, "linearisations, each with its λ retries");
    v.field("diagonal_damping", diagonal_damping, "D = diag(H) instead of I");
    v.field("min_diagonal", min_diagonal, "lower clamp of diag(H) under diagonal damping");
    v.choice("linear_solver", linear_solver, to_string, parse_linear_solver,
             "auto, banded, sparse or dense");
  }

  // Throws rhap::Error naming the field unless λ₀ > 0, lambda_factor > 1,
  // 0 ≤ lambda_min ≤ λ₀ ≤ lambda_max (all finite), tolerances finite and ≥ 0,
  // min_diagonal > 0 and max_iterations ≥ 1.
  void validate() const;
};

struct GnParams {
  double relative_error_tol = 1e-5;    // as LmParams::relative_error_tol
  double absolute_error_tol = 1e-5;    // as LmParams::absolute_error_tol
  double absolute_decrease_tol = 0.0;  // as LmParams::absolute_decrease_tol
  int max_iterations = 100;            // ≥ 1
  LinearSolverType linear_solver = LinearSolverType::kAuto;

  template <class V>
  void visit(V& v) {
    v.field("relative_error_tol", relative_error_tol, "converged: (prev − new)/prev below this");
    v.field("absolute_error_tol", absolute_error_tol, "converged: the cost below this (0: off)");
    v.field("absolute_decrease_tol", absolute_decrease_tol,
            "converged: prev − new below this (0: off)");
    v.field("max_iterations", max_iterations, "linearisations (≥ 1)");
    v.choice("linear_solver", linear_solver, to_string, parse_linear_solver,
             "auto, banded, sparse or dense");
  }

  // Throws rhap::Error naming the field unless tolerances are finite and ≥ 0 and
  // max_iterations ≥ 1.
  void validate() const;
};

enum class SolveStatus {
  kConverged,         // a tolerance was met, or no step can lower the cost measurably
  kMaxIterations,     // max_iterations linearisations without meeting a tolerance
  kLambdaOverflow,    // LM: λ passed lambda_max without finding a step that lowers the cost
  kNumericalFailure,  // a residual or Jacobian was NaN/inf, or the (GN) system was not PD
  kInvalidInput,      // the initial values are not finite
  kCostIncreased,     // GN: the Gauss–Newton step raised the cost (more than rounding)
};
const char* to_string(SolveStatus status);

struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidInput;
  std::string message;  // what happened, naming the factor or variable on failures
  int iterations = 0;   // linearisations performed
  double initial_cost = 0.0;
  double final_cost = 0.0;                                   // cost of the returned (best) values
  LinearSolverType linear_solver = LinearSolverType::kAuto;  // the method used
  // "linearize": evaluating factors (linearisations and trial costs); "solve": forming and
  // factorising the damped system, substitution.
  Timings timings;

  // One entry per accepted step: its iteration, the cost after it, the λ it was taken with (0 for
  // Gauss–Newton) and how many trial steps were rejected (λ raised) before it.
  struct Step {
    int iteration = 0;
    double cost = 0.0;
    double lambda = 0.0;
    int rejected = 0;
  };
  std::vector<Step> log;

  bool ok() const { return status == SolveStatus::kConverged; }
  // One line, as Ceres' Summary::BriefReport: status, iterations, cost, linear solver, time.
  std::string brief() const;
};

// Allocations reused across iterations and across solves (keep one per receding-horizon loop).
class SolverWorkspace {
 public:
  NormalEquations ne;
  LinearSolver linear;
  VecX delta;
  Values trial;
};

// Minimises graph.cost over *values, starting from *values. Throws rhap::Error for invalid
// params, a null values pointer, or factors with bad keys or wrongly sized outputs; every other
// outcome is in the status. `workspace` (optional) keeps allocations between calls.
SolveResult solve_lm(const FactorGraph& graph, Values* values, const LmParams& params = {},
                     SolverWorkspace* workspace = nullptr);

// Gauss–Newton: δ = −H⁻¹g, stopping (status kCostIncreased, or kConverged when the increase is at
// rounding level) with the previous, best values when a step raises the cost.
SolveResult solve_gauss_newton(const FactorGraph& graph, Values* values,
                               const GnParams& params = {}, SolverWorkspace* workspace = nullptr);

}  // namespace rhap::graph
