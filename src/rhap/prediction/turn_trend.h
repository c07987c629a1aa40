#pragma once
// A person who is turning goes on turning for a moment. With ω the mean turn rate of the last k
// steps (heading change / ((k − 1)·dt), measured only when each of those steps is faster than
// min_speed_mps, so that a heading exists), the "none of these goals" path turns by
//   φ(t) = ω·τ·(1 − e^{−t/τ})
// on top of its own direction: each step p_k − p_{k−1} is rotated by φ at the step's midpoint.
// The turn fades after τ (a total of at most ω·τ), and a straight walk changes nothing.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::prediction {

struct TurnTrendParams {
  double tau_s = 0.5;          // τ: how long an observed turn carries on (0: off)
  int steps = 3;               // k: steps over which the turn rate is measured (>= 2)
  double min_speed_mps = 0.3;  // slower steps have no reliable heading: no turn
  template <class V>
  void visit(V& v) {
    v.field("tau_s", tau_s, "how long an observed turn carries on (0: off)");
    v.field("steps", steps, "steps over which the turn rate is measured");
    v.field("min_speed_mps", min_speed_mps, "slower steps give no turn");
  }
  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

// ω of positions x (oldest first, dt_s apart) in rad/s; 0 when off, with fewer than k + 1
// positions, or when one of the last k steps is slower than min_speed_mps.
double observe_turn_rate(const std::vector<Vec2>& x, double dt_s, const TurnTrendParams& params);

// φ(t) above (t >= 0).
double turn_angle_rad(double omega_radps, double tau_s, double t_s);

// Rotates the steps of `path_m` (positions dt_s apart from t = 0) by φ at their midpoints.
void turn_path(std::vector<Vec2>& path_m, double dt_s, double omega_radps, double tau_s);

}  // namespace rhap::prediction
