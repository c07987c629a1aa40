#include "rhap/prediction/speed_trend.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

void SpeedTrendParams::validate(const std::string& where) const {
  check(std::isfinite(tau_s) && tau_s >= 0.0, where,
        "speed_trend.tau_s = " + format_number(tau_s) + " must be finite and >= 0 (0: off)");
  check(
      steps >= 2, where,
      "speed_trend.steps = " + std::to_string(steps) + " must be >= 2 (a change needs two steps)");
  check(std::isfinite(max_speed_mps) && max_speed_mps >= 0.0, where,
        "speed_trend.max_speed_mps = " + format_number(max_speed_mps) + " must be finite and >= 0");
}

SpeedTrend::SpeedTrend(double speed_mps, double accel_mps2, double tau_s, double max_speed_mps)
    : speed_mps_(speed_mps), accel_mps2_(accel_mps2), tau_s_(tau_s) {
  const std::string where = "SpeedTrend";
  check(std::isfinite(speed_mps) && speed_mps > 0.0, where,
        "the speed " + format_number(speed_mps) + " m/s must be finite and > 0");
  check(std::isfinite(accel_mps2), where, "the acceleration must be finite");
  check(std::isfinite(tau_s) && tau_s >= 0.0, where, "tau_s must be finite and >= 0");
  check(std::isfinite(max_speed_mps) && max_speed_mps >= 0.0, where,
        "max_speed_mps must be finite and >= 0");
  if (!active()) return;
  // s(t) is monotone and tends to s_0 + a·τ; it reaches the bound (0 or the cap) at most once.
  bound_mps_ = accel_mps2 > 0.0 ? std::max(max_speed_mps, speed_mps) : 0.0;
  const double fraction = (bound_mps_ - speed_mps) / (accel_mps2 * tau_s);  // 1 − e^{−t/τ}
  if (fraction >= 0.0 && fraction < 1.0) t_bound_s_ = -tau_s * std::log1p(-fraction);
}

double SpeedTrend::speed_mps(double t_s) const {
  if (!active()) return speed_mps_;
  if (t_s >= t_bound_s_) return bound_mps_;
  return speed_mps_ + accel_mps2_ * tau_s_ * -std::expm1(-t_s / tau_s_);
}

double SpeedTrend::unclamped_warp(double t_s) const {
  // ∫_0^t s_0 + a·τ·(1 − e^{−u/τ}) du = s_0·t + a·τ·(t − τ·(1 − e^{−t/τ})).
  const double distance =
      speed_mps_ * t_s + accel_mps2_ * tau_s_ * (t_s + tau_s_ * std::expm1(-t_s / tau_s_));
  return distance / speed_mps_;
}

double SpeedTrend::warped_s(double t_s) const {
  if (!active()) return t_s;
  if (t_s <= t_bound_s_) return unclamped_warp(t_s);
  return unclamped_warp(t_bound_s_) + bound_mps_ / speed_mps_ * (t_s - t_bound_s_);
}

SpeedTrend observe_speed_trend(const std::vector<Vec2>& x, double dt_s, double min_speed_mps,
                               const SpeedTrendParams& params) {
  check(std::isfinite(dt_s) && dt_s > 0.0, "observe_speed_trend", "dt_s must be > 0");
  const size_t k = static_cast<size_t>(params.steps);
  if (!(params.tau_s > 0.0) || x.size() < k + 1) return {};
  const auto step_speed = [&](size_t back) {  // speed of the step ending `back` steps ago
    return (x[x.size() - 1 - back] - x[x.size() - 2 - back]).norm() / dt_s;
  };
  const double s0 = step_speed(0);
  if (!(s0 >= min_speed_mps) || !(s0 > 0.0)) return {};
  const double accel = (s0 - step_speed(k - 1)) / ((k - 1) * dt_s);
  return SpeedTrend(s0, accel, params.tau_s, params.max_speed_mps);
}

}  // namespace rhap::prediction
