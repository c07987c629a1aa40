#include "rhap/prediction/turn_trend.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

void TurnTrendParams::validate(const std::string& where) const {
  check(std::isfinite(tau_s) && tau_s >= 0.0, where,
        "turn_trend.tau_s = " + format_number(tau_s) + " must be finite and >= 0 (0: off)");
  check(steps >= 2, where,
        "turn_trend.steps = " + std::to_string(steps) + " must be >= 2 (a turn needs two steps)");
  check(std::isfinite(min_speed_mps) && min_speed_mps > 0.0, where,
        "turn_trend.min_speed_mps = " + format_number(min_speed_mps) + " must be finite and > 0");
}

double observe_turn_rate(const std::vector<Vec2>& x, double dt_s, const TurnTrendParams& params) {
  check(std::isfinite(dt_s) && dt_s > 0.0, "observe_turn_rate", "dt_s must be > 0");
  const size_t k = static_cast<size_t>(params.steps);
  if (!(params.tau_s > 0.0) || x.size() < k + 1) return 0.0;
  const auto step = [&](size_t back) {
    return Vec2(x[x.size() - 1 - back] - x[x.size() - 2 - back]);
  };
  // Sum of the heading changes between consecutive steps, each wrapped to (−π, π].
  double turned = 0.0;
  for (size_t j = 0; j < k; ++j)
    if (!(step(j).norm() / dt_s >= params.min_speed_mps)) return 0.0;
  for (size_t j = 0; j + 1 < k; ++j) {
    const Vec2 a = step(j + 1), b = step(j);
    turned += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return turned / ((k - 1) * dt_s);
}

double turn_angle_rad(double omega_radps, double tau_s, double t_s) {
  if (!(tau_s > 0.0)) return 0.0;
  return omega_radps * tau_s * -std::expm1(-t_s / tau_s);
}

void turn_path(std::vector<Vec2>& path_m, double dt_s, double omega_radps, double tau_s) {
  check(std::isfinite(omega_radps), "turn_path", "the turn rate must be finite");
  if (omega_radps == 0.0 || !(tau_s > 0.0) || path_m.size() < 2) return;
  Vec2 previous = path_m.front();  // the original position before step k
  for (size_t k = 1; k < path_m.size(); ++k) {
    const Vec2 d = path_m[k] - previous;
    previous = path_m[k];
    const double phi = turn_angle_rad(omega_radps, tau_s, (k - 0.5) * dt_s);
    const double c = std::cos(phi), s = std::sin(phi);
    path_m[k] = path_m[k - 1] + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
  }
}

}  // namespace rhap::prediction
