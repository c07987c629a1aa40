#include "rhap/prediction/intention.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

void IntentionParams::validate(const std::string& where) const {
  check(std::isfinite(lambda_per_rad) && lambda_per_rad >= 0.0, where,
        "lambda_per_rad = " + format_number(lambda_per_rad) + " must be finite and >= 0");
  check(history_steps >= 1, where,
        "history_steps = " + std::to_string(history_steps) + " must be >= 1");
  check(std::isfinite(min_speed_mps) && min_speed_mps >= 0.0, where,
        "min_speed_mps = " + format_number(min_speed_mps) + " must be finite and >= 0");
  check(std::isfinite(min_probability) && min_probability >= 0.0 && min_probability <= 1.0, where,
        "min_probability = " + format_number(min_probability) + " must be in [0, 1]");
}

IntentionRecogniser::IntentionRecogniser(IntentionParams params) : params_(params) {
  params_.validate("IntentionRecogniser");
}

IntentionEstimate IntentionRecogniser::estimate(const std::vector<Vec2>& x, double dt_s,
                                                const std::vector<Vec2>& goals,
                                                const std::vector<double>& prior_in) const {
  const std::string where = "IntentionRecogniser::estimate";
  check(std::isfinite(dt_s) && dt_s > 0.0, where, "dt_s = " + format_number(dt_s) + " must be > 0");
  for (size_t i = 0; i < x.size(); ++i)
    check(finite(x[i]), where, "position " + std::to_string(i) + " is not finite");
  for (size_t k = 0; k < goals.size(); ++k)
    check(finite(goals[k]), where, "goal " + std::to_string(k) + " is not finite");
  const size_t K = goals.size();
  std::vector<double> prior(K, K > 0 ? 1.0 / static_cast<double>(K) : 0.0);
  if (!prior_in.empty()) {
    check(prior_in.size() == K, where,
          "prior has " + std::to_string(prior_in.size()) + " values for " + std::to_string(K) +
              " goals; give one per goal or none (uniform)");
    double sum = 0.0;
    for (size_t k = 0; k < K; ++k) {
      check(std::isfinite(prior_in[k]) && prior_in[k] >= 0.0, where,
            "prior[" + std::to_string(k) + "] = " + format_number(prior_in[k]) +
                " must be finite, >= 0");
      sum += prior_in[k];
    }
    check(sum > 0.0, where, "the prior sums to 0; at least one goal needs a positive prior");
    for (size_t k = 0; k < K; ++k) prior[k] = prior_in[k] / sum;
  }

  IntentionEstimate est;
  if (K == 0) {
    est.status = IntentionEstimate::Status::kNoGoals;
    return est;
  }
  est.posterior = prior;
  if (x.size() < 2) {
    est.status = IntentionEstimate::Status::kTooShort;
    return est;
  }

  // Relative bearings of the last N steps that carry a heading.
  const size_t n = x.size();
  const size_t first = n - 1 >= static_cast<size_t>(params_.history_steps)
                           ? n - static_cast<size_t>(params_.history_steps)
                           : 1;
  std::vector<double> sum_sin(K, 0.0), sum_cos(K, 0.0), sum_lin(K, 0.0);
  for (size_t i = first; i < n; ++i) {
    const Vec2 step = x[i] - x[i - 1];
    if (step.norm() / dt_s < params_.min_speed_mps || step.norm() == 0.0) continue;
    const double heading = std::atan2(step.y(), step.x());
    for (size_t k = 0; k < K; ++k) {
      const Vec2 to = goals[k] - x[i];
      const double d = wrap_angle(std::atan2(to.y(), to.x()) - heading);
      sum_sin[k] += std::sin(d);
      sum_cos[k] += std::cos(d);
      sum_lin[k] += d;
    }
    ++est.steps_used;
  }
  if (est.steps_used == 0) {
    est.status = IntentionEstimate::Status::kNoHeading;
    return est;
  }

  est.mean_relative_bearing_rad.resize(K);
  est.likelihood.resize(K);
  // Softmax of −λ|δθ̄| (shifted by its maximum for stability).
  double best_exponent = -HUGE_VAL;
  for (size_t k = 0; k < K; ++k) {
    const double mean =
        params_.circular_mean ? std::atan2(sum_sin[k], sum_cos[k]) : sum_lin[k] / est.steps_used;
    est.mean_relative_bearing_rad[k] = mean;
    best_exponent = std::max(best_exponent, -params_.lambda_per_rad * std::abs(mean));
  }
  double z = 0.0;
  for (size_t k = 0; k < K; ++k) {
    est.likelihood[k] = std::exp(
        -params_.lambda_per_rad * std::abs(est.mean_relative_bearing_rad[k]) - best_exponent);
    z += est.likelihood[k];
  }
  for (double& l : est.likelihood) l /= z;
  // Posterior in log space so a large λ cannot underflow every goal with a positive prior.
  double best_log = -HUGE_VAL;
  for (size_t k = 0; k < K; ++k)
    if (prior[k] > 0.0)
      best_log =
          std::max(best_log, std::log(prior[k]) - params_.lambda_per_rad *
                                                      std::abs(est.mean_relative_bearing_rad[k]));
  double zp = 0.0;
  for (size_t k = 0; k < K; ++k) {
    est.posterior[k] =
        prior[k] > 0.0
            ? std::exp(std::log(prior[k]) -
                       params_.lambda_per_rad * std::abs(est.mean_relative_bearing_rad[k]) -
                       best_log)
            : 0.0;
    zp += est.posterior[k];
  }
  for (double& p : est.posterior) p /= zp;  // zp >= 1: the best goal contributes exp(0)

  const auto it = std::max_element(est.posterior.begin(), est.posterior.end());
  est.goal_probability = *it;
  if (est.goal_probability < params_.min_probability) {
    est.status = IntentionEstimate::Status::kLowConfidence;
    return est;
  }
  est.goal_index = static_cast<int>(it - est.posterior.begin());
  est.status = IntentionEstimate::Status::kOk;
  return est;
}

IntentionEstimate IntentionRecogniser::estimate(const PredictionScene& scene, size_t person) const {
  check(person < scene.people.size(), "IntentionRecogniser::estimate",
        "person " + std::to_string(person) + " is not in the scene (" +
            std::to_string(scene.people.size()) + " people)");
  return estimate(scene.people[person].positions_m, scene.dt_s, scene.goals_m, scene.goal_prior);
}

}  // namespace rhap::prediction
