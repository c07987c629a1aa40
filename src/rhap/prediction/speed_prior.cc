#include "rhap/prediction/speed_prior.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

void SpeedPriorParams::validate(const std::string& where) const {
  check(std::isfinite(preferred_speed_mps) && preferred_speed_mps >= 0.0, where,
        "speed_prior.preferred_speed_mps = " + format_number(preferred_speed_mps) +
            " must be finite and >= 0");
  check(std::isfinite(full_history_s) && full_history_s >= 0.0, where,
        "speed_prior.full_history_s = " + format_number(full_history_s) +
            " must be finite and >= 0 (0: off)");
}

double prior_adjusted_speed(double observed_mps, double history_s, const SpeedPriorParams& params) {
  const std::string where = "prior_adjusted_speed";
  check(std::isfinite(observed_mps) && observed_mps >= 0.0, where,
        "the observed speed " + format_number(observed_mps) + " must be finite and >= 0");
  check(std::isfinite(history_s) && history_s >= 0.0, where,
        "the history length " + format_number(history_s) + " s must be finite and >= 0");
  if (!(params.full_history_s > 0.0) || history_s >= params.full_history_s) return observed_mps;
  const double w = 1.0 - history_s / params.full_history_s;
  return w * std::max(observed_mps, params.preferred_speed_mps) + (1.0 - w) * observed_mps;
}

}  // namespace rhap::prediction
