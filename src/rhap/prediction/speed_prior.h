#pragma once
// The walking speed of a person whose history is too short to show it. Someone who has just
// appeared or set off is still accelerating (gait initiation takes about a second), so the speed
// they were observed at, s_obs, underestimates the speed they will walk at. Over h seconds of
// history the predictor walks them at
//   ŝ = w·max(s_obs, s_pref) + (1 − w)·s_obs,   w = max(0, 1 − h / full_history_s),
// s_pref a typical adult's comfortable walking speed (1.3 m/s; 1.27–1.46 m/s in gait studies):
// with no history the prior decides unless they are faster, from full_history_s on the
// observation alone. The ATLAS protocol's full 3.2 s windows are never changed.
#include <string>

namespace rhap::prediction {

struct SpeedPriorParams {
  double preferred_speed_mps = 1.3;  // s_pref
  double full_history_s = 1.6;       // history from which s_obs alone counts (0: off)
  template <class V>
  void visit(V& v) {
    v.field("preferred_speed_mps", preferred_speed_mps, "s_pref");
    v.field("full_history_s", full_history_s,
            "history from which the observed speed alone counts (0: off)");
  }
  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

// ŝ above (s_obs, h finite and >= 0, else rhap::Error).
double prior_adjusted_speed(double observed_mps, double history_s, const SpeedPriorParams& params);

}  // namespace rhap::prediction
