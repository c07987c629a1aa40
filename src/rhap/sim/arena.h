#pragma once
// Built-in worlds. The Oxford-IHM-like arena: the enclosed room of the authors' released map
// (data/oxford_ihm_map: interior x ∈ [−2.6, 2.0], y ∈ [−3.2, 4.0] m, 4.6 × 7.2 m, cf. the
// paper's 7.1 × 4.2 m arena) redrawn as walls and furniture: a door at the top (x ∈ [−0.3, 0.7])
// into a closed vestibule, an opening at the lower right into a closed alcove, a sofa and a shelf
// on the left, a cabinet and a round table in the middle. Goals: the four-goal set of the authors'
// code, {0, 4} (door), {1.6, −3} (opening), {−0.73, −2.4} (round table), {−1.82, 0.62} (sofa nook).
#include <vector>

#include "rhap/core/types.h"
#include "rhap/io/scene.h"

namespace rhap::sim {

io::Scene oxford_ihm_arena();
std::vector<Vec2> oxford_ihm_goals();

}  // namespace rhap::sim
