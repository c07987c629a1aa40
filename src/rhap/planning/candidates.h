#pragma once
// Homotopy-diverse initialisations for a re-plan (the paper's "multiple trajectories in different
// homotopy classes"). A single GPMP2 trajectory meeting a person head-on has no gradient that picks
// a side; so besides the shifted previous plan and the straight line (or base path guess), the
// planner also starts from that path bent to pass each moving obstacle on its left and its right:
//   k* = argmin_k ‖b_k − c(t_k)‖ (b_k: the path's base position at support time t_k, c: the
//   obstacle's position), n = the path's left normal at k*, δ = s·D − (b_k* − c(t_k*))·n,
//   b_k ← b_k + w_k·δ·n,  s = ±1, D = r_obstacle + r_robot + margin,
// w_k = 1 over the states where the path comes within D + margin of the obstacle and, before
// them, from as early as the lateral speed allows (w_k = min(1, (t_k − t_0)·v_lat / |δ|)): get out
// of the way first, not just in time; w ramps back to 0 at the end state. Base velocities are
// re-derived from the bent positions.
#include <optional>
#include <vector>

#include "rhap/core/timed_path.h"
#include "rhap/core/types.h"
#include "rhap/planning/trajectory.h"

namespace rhap::planning {

// Something that moves: a disc of radius_m around its centre on `path` (before its start: the
// first position, after its end: the last).
struct MovingObstacle {
  TimedPath path{0.0, 0.5, {}};
  double radius_m = 0.3;
  // NaN for an obstacle without positions.
  Vec2 position_at(double t_s) const {
    return path.positions_m.empty() ? Vec2(NAN, NAN) : path.at(t_s);
  }
};

// The path `init` (an SE(2)-base trajectory: q = [x, y, θ, …], q̇ in the body frame) bent to pass
// `obstacle` on its left (side +1) or its right (side −1) at distance pass_distance_m; nothing when
// the path never comes within pass_distance_m + margin_m of it (no interaction).
std::optional<Trajectory> passing_initialisation(const Trajectory& init,
                                                 const MovingObstacle& obstacle, int side,
                                                 double pass_distance_m, double margin_m,
                                                 double lateral_speed_mps);

// Base velocities of an SE(2)-base trajectory re-derived from its positions (central differences,
// in each state's body frame); the first state's velocity is kept.
void set_base_velocities_from_positions(Trajectory* t);

}  // namespace rhap::planning
