#pragma once
// What the pipeline learns about a person at one moment: an id (stable across frames, from a
// tracker or a simulator) and a floor position in the map frame.
#include "rhap/core/types.h"

namespace rhap::pipeline {

struct PersonObservation {
  int id = 0;
  double t_s = 0.0;
  Vec2 position_m = Vec2::Zero();
};

}  // namespace rhap::pipeline
