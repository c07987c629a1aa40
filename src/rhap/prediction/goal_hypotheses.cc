#include "rhap/prediction/goal_hypotheses.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

void GoalHypothesisParams::validate(const std::string& where) const {
  check(std::isfinite(lambda_per_rad) && lambda_per_rad > 0.0, where,
        "lambda_per_rad = " + format_number(lambda_per_rad) + " must be finite and > 0");
  check(std::isfinite(none_prior) && none_prior >= 0.0 && none_prior <= 1.0, where,
        "none_prior = " + format_number(none_prior) + " must be in [0, 1]");
  check(history_steps >= 1, where, "history_steps must be >= 1");
  check(std::isfinite(min_speed_mps) && min_speed_mps >= 0.0, where,
        "min_speed_mps must be finite and >= 0");
}

GoalPosterior goal_posterior(const std::vector<double>& bearings, size_t K,
                             const std::vector<double>& prior, const GoalHypothesisParams& params) {
  params.validate("goal_posterior");
  const std::string where = "goal_posterior";
  check(bearings.empty() || bearings.size() == K, where, "one bearing per goal, or none");
  check(prior.empty() || prior.size() == K, where, "one prior per goal, or none");
  GoalPosterior out;
  out.bearings.mean_relative_bearing_rad = bearings;
  if (K == 0) return out;
  std::vector<double> pi(K, 1.0 / static_cast<double>(K));
  if (!prior.empty()) {
    double sum = 0.0;
    for (double p : prior) {
      check(std::isfinite(p) && p >= 0.0, where, "a prior is negative or not finite");
      sum += p;
    }
    check(sum > 0.0, where, "the prior sums to 0");
    for (size_t k = 0; k < K; ++k) pi[k] = prior[k] / sum;
  }
  const double rho = params.none_prior;
  out.goal.assign(K, 0.0);
  if (bearings.empty()) {
    for (size_t k = 0; k < K; ++k) out.goal[k] = (1.0 - rho) * pi[k];
    out.none = rho;
    return out;
  }
  // Log space: λ may be large.
  const double lambda = params.lambda_per_rad;
  const double log_norm = std::log(lambda) - std::log(2.0 * (1.0 - std::exp(-lambda * M_PI)));
  std::vector<double> logs(K + 1, -HUGE_VAL);
  for (size_t k = 0; k < K; ++k) {
    check(std::isfinite(bearings[k]), where, "a bearing is not finite");
    if (pi[k] > 0.0 && rho < 1.0)
      logs[k] = std::log((1.0 - rho) * pi[k]) + log_norm - lambda * std::abs(bearings[k]);
  }
  if (rho > 0.0) logs[K] = std::log(rho) - std::log(2.0 * M_PI);
  const double best = *std::max_element(logs.begin(), logs.end());
  double z = 0.0;
  for (double& l : logs) {
    l = std::isfinite(l) ? std::exp(l - best) : 0.0;
    z += l;
  }
  for (size_t k = 0; k < K; ++k) out.goal[k] = logs[k] / z;
  out.none = logs[K] / z;
  return out;
}

GoalPosterior goal_posterior(const std::vector<Vec2>& x, double dt_s,
                             const std::vector<Vec2>& goals, const std::vector<double>& prior,
                             const GoalHypothesisParams& params) {
  params.validate("goal_posterior");
  IntentionParams ip;
  ip.history_steps = params.history_steps;
  ip.min_speed_mps = params.min_speed_mps;
  // Validates positions, goals and the prior; gives the mean bearings.
  const IntentionEstimate bearings = IntentionRecogniser(ip).estimate(x, dt_s, goals, prior);
  GoalPosterior out =
      goal_posterior(bearings.mean_relative_bearing_rad, goals.size(), prior, params);
  out.bearings = bearings;
  return out;
}

bool mean_heading(const std::vector<Vec2>& x, double dt_s, int steps, double min_speed_mps,
                  double* heading) {
  double s = 0.0, c = 0.0;
  int used = 0;
  for (int j = 0; j < steps && static_cast<int>(x.size()) - 2 - j >= 0; ++j) {
    const Vec2 d = x[x.size() - 1 - j] - x[x.size() - 2 - j];
    if (d.norm() == 0.0 || d.norm() / dt_s < min_speed_mps) continue;
    s += d.y() / d.norm();
    c += d.x() / d.norm();
    ++used;
  }
  if (used == 0) return false;
  *heading = std::atan2(s, c);
  return true;
}

}  // namespace rhap::prediction
