#pragma once
// A person's speed keeps changing the way it was changing, for about a second: setting off,
// slowing for a turn or a stop and speeding up after it take several steps. With s_0 the last
// step's speed and a = (s_0 − s_{−(k−1)}) / ((k − 1)·dt) the change over the last k steps,
//   s(t) = s_0 + a·τ·(1 − e^{−t/τ}),   held in [0, max(s_max, s_0)],
// and a path predicted at the observed speed is re-timed: its position at t is the one it had at
//   w(t) = ∫_0^t s(u) / s_0 du   (w(t) = t without a trend).
// The change carries on for τ and then fades: a speed change seen over a second moves the
// prediction by at most a·τ² per second of horizon, and a constant speed changes nothing.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::prediction {

struct SpeedTrendParams {
  double tau_s = 1.0;          // τ: how long an observed speed change carries on (0: off)
  int steps = 3;               // k: steps over which the change a is measured (>= 2)
  double max_speed_mps = 1.5;  // s_max: an accelerating person is not predicted faster
  template <class V>
  void visit(V& v) {
    v.field("tau_s", tau_s, "how long an observed speed change carries on (0: off)");
    v.field("steps", steps, "steps over which the speed change is measured");
    v.field("max_speed_mps", max_speed_mps, "an accelerating person is not predicted faster");
  }
  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

// The trend of one person: s(t) and w(t) above.
class SpeedTrend {
 public:
  SpeedTrend() = default;  // no trend: s(t) = s_0, w(t) = t
  // s_0 > 0, a and τ >= 0 finite, s_max >= 0 (else rhap::Error).
  SpeedTrend(double speed_mps, double accel_mps2, double tau_s, double max_speed_mps);
  bool active() const { return accel_mps2_ != 0.0 && tau_s_ > 0.0; }
  double accel_mps2() const { return accel_mps2_; }
  double speed_mps(double t_s) const;  // s(t), t >= 0
  double warped_s(double t_s) const;   // w(t), t >= 0: non-decreasing, w(0) = 0

 private:
  double unclamped_warp(double t_s) const;
  double speed_mps_ = 0.0, accel_mps2_ = 0.0, tau_s_ = 0.0;
  double bound_mps_ = 0.0;       // the speed s(t) is held at once it gets there
  double t_bound_s_ = INFINITY;  // when it gets there
};

// The trend of positions x (oldest first, dt_s apart): none (inactive) when off, with fewer than
// k + 1 positions, or when the last step is slower than min_speed_mps.
SpeedTrend observe_speed_trend(const std::vector<Vec2>& x, double dt_s, double min_speed_mps,
                               const SpeedTrendParams& params);

}  // namespace rhap::prediction
