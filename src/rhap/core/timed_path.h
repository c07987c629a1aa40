#pragma once
// Positions equally spaced in time, positions_m[k] at t0_s + k·dt_s, read by linear
// interpolation; before t0 the first position, after the end the last. What a person is predicted
// to walk (prediction's sampled paths) and what the planner passes (planning's moving obstacles).
#include <vector>

#include "rhap/core/types.h"

namespace rhap {

struct TimedPath {
  double t0_s = 0.0;
  double dt_s = 0.1;
  std::vector<Vec2> positions_m;
  // rhap::Error when there is no position.
  Vec2 at(double t_s) const;
};

}  // namespace rhap
