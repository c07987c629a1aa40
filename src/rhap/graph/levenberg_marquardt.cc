#include "rhap/graph/levenberg_marquardt.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"

namespace rhap::graph {
namespace {

// A failed step whose linear model promised less than this fraction of the cost is rounding
// noise: the iterate is a minimum to working precision.
constexpr double kRoundingRelativeDecrease = 1e-12;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

void check_tol(double v, const std::string& where, const std::string& field) {
  check(std::isfinite(v) && v >= 0.0, where,
        field + " must be finite and >= 0, got " + std::to_string(v));
}

// What both solvers share; gauss_newton switches the damping off and stops at a cost increase.
struct Config {
  bool gauss_newton = false;
  double lambda_initial = 0.0, lambda_factor = 1.0, lambda_max = 0.0, lambda_min = 0.0;
  double relative_error_tol = 0.0, absolute_error_tol = 0.0, absolute_decrease_tol = 0.0;
  int max_iterations = 1;
  bool diagonal_damping = false;
  double min_diagonal = 1e-6;
  LinearSolverType linear_solver = LinearSolverType::kAuto;
};

// ws->trial = values ⊕ ws->delta, evaluated (residuals and Jacobians kept for accept_trial);
// its cost, *bad the first non-finite factor (or −1).
double evaluate_step(const FactorGraph& graph, const Values& values, SolverWorkspace* ws,
                     int* bad) {
  for (int k = 0; k < values.size(); ++k)
    ws->trial.at(k) = values.at(k) + ws->delta.segment(ws->ne.var_offset(k), ws->ne.var_dim(k));
  return graph.evaluate_trial(ws->trial, &ws->ne, bad);
}

// After an accepted step that lowered the cost from `before` to `after`: why the solve has
// converged (relative decrease, absolute cost, absolute decrease), or nothing.
std::optional<std::string> converged_after(double before, double after, const Config& c) {
  const double decrease = before - after;
  const double relative = decrease / before;
  if (relative < c.relative_error_tol)
    return "converged: relative decrease " + num(relative) + " < relative_error_tol";
  if (after == 0.0 || after < c.absolute_error_tol)
    return "converged: cost " + num(after) + " < absolute_error_tol";
  if (decrease < c.absolute_decrease_tol)
    return "converged: decrease " + num(decrease) + " < absolute_decrease_tol";
  return std::nullopt;
}

// The linear model's predicted decrease is below what the tolerances (or rounding) can measure.
bool promised_nothing(double predicted, double cost, const Config& c) {
  return predicted <= std::max(c.relative_error_tol, kRoundingRelativeDecrease) * cost ||
         predicted < c.absolute_decrease_tol;
}

SolveResult optimize(const FactorGraph& graph, Values* values, const Config& c,
                     SolverWorkspace* external) {
  Stopwatch total;
  check(values != nullptr, c.gauss_newton ? "solve_gauss_newton" : "solve_lm", "values is null");
  SolverWorkspace local;
  SolverWorkspace& ws = external ? *external : local;
  SolveResult res;
  const auto finish = [&](SolveStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.timings.set_total_ms(total.elapsed_ms());
    return res;
  };

  for (int k = 0; k < values->size(); ++k) {
    if (!values->at(k).allFinite()) {
      return finish(SolveStatus::kInvalidInput,
                    "initial value of variable " + std::to_string(k) + " is not finite");
    }
  }
  ws.ne.setup(graph, *values);
  ws.linear.prepare(ws.ne, c.linear_solver);
  res.linear_solver = ws.linear.method();
  ws.trial = *values;

  // Every evaluation also computes the Jacobians (evaluate_trial): the values of an accepted
  // step are the next linearisation point, so its factors are never evaluated twice.
  Stopwatch sw;
  int bad = -1;
  double cost = graph.evaluate_trial(*values, &ws.ne, &bad);
  graph.accept_trial(&ws.ne);
  res.timings.add("linearize", sw.elapsed_ms());
  res.initial_cost = res.final_cost = cost;
  if (bad >= 0) {
    return finish(SolveStatus::kNumericalFailure,
                  "residual of " + graph.describe(bad) + " is not finite at the initial values");
  }
  if (cost == 0.0 || cost < c.absolute_error_tol) {
    return finish(SolveStatus::kConverged,
                  "converged: initial cost " + num(cost) + " is below absolute_error_tol");
  }

  double lambda = c.gauss_newton ? 0.0 : c.lambda_initial;
  for (int it = 1; it <= c.max_iterations; ++it) {
    res.iterations = it;
    sw.restart();
    bad = graph.linearize_stored(*values, &ws.ne);
    res.timings.add("linearize", sw.elapsed_ms());
    if (bad >= 0) {
      return finish(SolveStatus::kNumericalFailure,
                    "residual or Jacobian of " + graph.describe(bad) +
                        " is not finite at iteration " + std::to_string(it) +
                        " (values kept at the best iterate)");
    }
    bool first_try = true;
    int rejected = 0;
    while (true) {
      sw.restart();
      const bool solved =
          ws.linear.solve(ws.ne, lambda, c.diagonal_damping, c.min_diagonal, &ws.delta);
      res.timings.add("solve", sw.elapsed_ms());
      if (!solved && c.gauss_newton) {
        return finish(
            SolveStatus::kNumericalFailure,
            "Gauss-Newton system at iteration " + std::to_string(it) + ": " + ws.linear.message());
      }
      if (solved) {
        const double predicted =
            0.5 * (-ws.ne.gradient().dot(ws.delta) + lambda * ws.linear.delta_D_delta());
        sw.restart();
        const double new_cost = evaluate_step(graph, *values, &ws, &bad);
        res.timings.add("linearize", sw.elapsed_ms());
        if (bad >= 0) {
          return finish(SolveStatus::kNumericalFailure,
                        "residual of " + graph.describe(bad) +
                            " is not finite at the step of iteration " + std::to_string(it) +
                            " (values kept at the best iterate)");
        }
        if (new_cost < cost) {
          res.log.push_back({it, new_cost, lambda, rejected});
          std::swap(*values, ws.trial);
          graph.accept_trial(&ws.ne);
          const std::optional<std::string> done = converged_after(cost, new_cost, c);
          cost = res.final_cost = new_cost;
          if (!c.gauss_newton) lambda = std::max(lambda / c.lambda_factor, c.lambda_min);
          if (done) return finish(SolveStatus::kConverged, *done);
          break;
        }
        // No decrease. If even the linear model promised nothing measurable, this is a minimum.
        if (first_try && promised_nothing(predicted, cost, c)) {
          return finish(SolveStatus::kConverged,
                        "converged: no step lowers the cost (predicted decrease " + num(predicted) +
                            " at cost " + num(cost) + ")");
        }
        if (c.gauss_newton) {
          return finish(SolveStatus::kCostIncreased,
                        "Gauss-Newton step at iteration " + std::to_string(it) +
                            " raised the cost from " + num(cost) + " to " + num(new_cost) +
                            "; returned the previous values");
        }
      }
      first_try = false;
      ++rejected;
      lambda *= c.lambda_factor;
      if (lambda > c.lambda_max) {
        std::string why = solved ? "no step lowered the cost" : ws.linear.message();
        return finish(SolveStatus::kLambdaOverflow,
                      "lambda exceeded lambda_max " + num(c.lambda_max) + " at iteration " +
                          std::to_string(it) + " (" + why + "); values kept at the best iterate");
      }
    }
  }
  return finish(SolveStatus::kMaxIterations,
                "stopped after max_iterations = " + std::to_string(c.max_iterations));
}

}  // namespace

LmParams LmParams::gpmp2_original() {
  LmParams p;
  p.lambda_initial = 100.0;
  p.lambda_max = 1e5;
  p.relative_error_tol = 1e-2;
  p.absolute_error_tol = 0.0;
  p.absolute_decrease_tol = 1e-5;
  p.max_iterations = 50;
  return p;
}

void LmParams::validate() const {
  const std::string w = "LmParams";
  check(std::isfinite(lambda_initial) && lambda_initial > 0.0, w,
        "lambda_initial must be finite and > 0, got " + std::to_string(lambda_initial));
  check(std::isfinite(lambda_factor) && lambda_factor > 1.0, w,
        "lambda_factor must be finite and > 1, got " + std::to_string(lambda_factor));
  check(std::isfinite(lambda_min) && lambda_min > 0.0 && lambda_min <= lambda_initial, w,
        "lambda_min must be finite and in (0, lambda_initial], got " + std::to_string(lambda_min));
  check(std::isfinite(lambda_max) && lambda_max >= lambda_initial, w,
        "lambda_max must be finite and >= lambda_initial, got " + std::to_string(lambda_max));
  check_tol(relative_error_tol, w, "relative_error_tol");
  check_tol(absolute_error_tol, w, "absolute_error_tol");
  check_tol(absolute_decrease_tol, w, "absolute_decrease_tol");
  check(std::isfinite(min_diagonal) && min_diagonal > 0.0, w,
        "min_diagonal must be finite and > 0, got " + std::to_string(min_diagonal));
  check(max_iterations >= 1, w,
        "max_iterations must be >= 1, got " + std::to_string(max_iterations));
}

void GnParams::validate() const {
  const std::string w = "GnParams";
  check_tol(relative_error_tol, w, "relative_error_tol");
  check_tol(absolute_error_tol, w, "absolute_error_tol");
  check_tol(absolute_decrease_tol, w, "absolute_decrease_tol");
  check(max_iterations >= 1, w,
        "max_iterations must be >= 1, got " + std::to_string(max_iterations));
}

std::string SolveResult::brief() const {
  std::string s = std::string(to_string(status)) + " after " + std::to_string(iterations) +
                  " iterations (" + std::to_string(log.size()) + " accepted steps): cost " +
                  num(initial_cost) + " -> " + num(final_cost) + ", " + to_string(linear_solver) +
                  ", " + num(timings.total_ms()) + " ms";
  return s;
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kMaxIterations:
      return "max_iterations";
    case SolveStatus::kLambdaOverflow:
      return "lambda_overflow";
    case SolveStatus::kNumericalFailure:
      return "numerical_failure";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
    case SolveStatus::kCostIncreased:
      return "cost_increased";
  }
  return "?";
}

SolveResult solve_lm(const FactorGraph& graph, Values* values, const LmParams& params,
                     SolverWorkspace* workspace) {
  params.validate();
  Config c;
  c.lambda_initial = params.lambda_initial;
  c.lambda_factor = params.lambda_factor;
  c.lambda_max = params.lambda_max;
  c.lambda_min = params.lambda_min;
  c.relative_error_tol = params.relative_error_tol;
  c.absolute_error_tol = params.absolute_error_tol;
  c.absolute_decrease_tol = params.absolute_decrease_tol;
  c.max_iterations = params.max_iterations;
  c.diagonal_damping = params.diagonal_damping;
  c.min_diagonal = params.min_diagonal;
  c.linear_solver = params.linear_solver;
  return optimize(graph, values, c, workspace);
}

SolveResult solve_gauss_newton(const FactorGraph& graph, Values* values, const GnParams& params,
                               SolverWorkspace* workspace) {
  params.validate();
  Config c;
  c.gauss_newton = true;
  c.relative_error_tol = params.relative_error_tol;
  c.absolute_error_tol = params.absolute_error_tol;
  c.absolute_decrease_tol = params.absolute_decrease_tol;
  c.max_iterations = params.max_iterations;
  c.linear_solver = params.linear_solver;
  return optimize(graph, values, c, workspace);
}

}  // namespace rhap::graph
