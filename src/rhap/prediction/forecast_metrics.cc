#include "rhap/prediction/forecast_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rhap/core/error.h"

namespace rhap::prediction {

ForecastError forecast_error(const PersonForecast& f, const std::vector<Vec2>& truth,
                             int horizon_steps, double dt_s, const ForecastScoreParams& params) {
  const std::string where = "forecast_error";
  check(horizon_steps >= 1, where, "horizon_steps must be >= 1");
  check(params.k >= 1, where, "k must be >= 1");
  check(params.nll_sigma0_m > 0.0 && params.nll_sigma_growth_mps >= 0.0, where,
        "nll_sigma0_m must be > 0 and nll_sigma_growth_mps >= 0");
  check(!f.hypotheses_m.empty() && f.hypotheses_m.size() == f.probabilities.size(), where,
        "the forecast needs hypotheses with one probability each");
  check(static_cast<int>(truth.size()) >= horizon_steps, where, "the truth is shorter than H");
  const size_t n = std::min<size_t>(params.k, f.hypotheses_m.size());
  double total = 0.0;
  for (size_t h = 0; h < n; ++h) {
    check(std::isfinite(f.probabilities[h]) && f.probabilities[h] >= 0.0, where,
          "a probability is negative or not finite");
    check(static_cast<int>(f.hypotheses_m[h].size()) >= horizon_steps, where,
          "a hypothesis is shorter than the horizon");
    total += f.probabilities[h];
  }
  check(total > 0.0, where, "the probabilities sum to 0");
  ForecastError e;
  double last = 0.0;
  for (int k = 0; k < horizon_steps; ++k) {
    const double sigma = params.nll_sigma0_m + params.nll_sigma_growth_mps * (k + 1) * dt_s;
    double best = std::numeric_limits<double>::infinity();
    double density = 0.0;
    for (size_t h = 0; h < n; ++h) {
      const double r = (f.hypotheses_m[h][k] - truth[k]).norm();
      best = std::min(best, r);
      density += f.probabilities[h] / total * std::exp(-0.5 * r * r / (sigma * sigma)) /
                 (2.0 * M_PI * sigma * sigma);
    }
    e.kade_m += best;
    last = best;
    e.nll += -std::log(std::max(density, 1e-300));
  }
  e.kade_m /= horizon_steps;
  e.kfde_m = last;
  e.nll /= horizon_steps;
  return e;
}

}  // namespace rhap::prediction
