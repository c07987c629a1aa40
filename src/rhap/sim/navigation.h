#pragma once
// Where a simulated walker goes next: the geodesic distance to one goal over the walkable cells of
// a 2-D floor grid, by Dijkstra on the 8-connected graph of free cells (edge lengths h, √2·h):
//   D(goal cell) = 0,  D(c) = min over neighbours n of D(n) + w(c)·‖c − n‖,
// with w = 1 on walkable cells (signed distance ≥ clearance_m, or, within approach_radius_m of the
// goal, ≥ approach_clearance_m: goals sit next to furniture and in doorways) and
// w = 1 + band_penalty·(clearance − d)/clearance on free cells closer to obstacles, so walkers keep
// their clearance but a walker pushed close to an obstacle still has a way out. Obstacle cells
// and cells not connected to the goal are +inf.
// A walker at p heads for the farthest cell, up to lookahead_m down the steepest descent of D from
// p's cell, that it can see without passing an obstacle: corners are cut smoothly, never through,
// and on open floor the walker goes straight to its goal (the 8-connected descent alone runs
// diagonally first and straight after, a grid artefact nobody walks).
#include <memory>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/grid/grid.h"

namespace rhap::sim {

struct NavigationParams {
  double clearance_m = 0.35;          // a cell is walkable when its SDF is at least this
  double lookahead_m = 10.0;          // how far down the descent the steering target lies
  double approach_radius_m = 0.8;     // near the goal ...
  double approach_clearance_m = 0.1;  // ... cells this far from obstacles are walkable too
  double band_penalty = 20.0;         // extra cost factor at an obstacle's surface
  template <class V>
  void visit(V& v) {
    v.field("clearance_m", clearance_m, "a cell is walkable when its SDF is at least this");
    v.field("lookahead_m", lookahead_m, "how far down the descent the steering target lies");
    v.field("approach_radius_m", approach_radius_m, "near the goal ...");
    v.field("approach_clearance_m", approach_clearance_m,
            "... cells this far from obstacles are walkable too");
    v.field("band_penalty", band_penalty, "extra cost factor at an obstacle's surface");
  }
};

class NavigationField {
 public:
  // sdf_m: the floor's signed distance field. rhap::Error when the goal is outside the grid or
  // closer to an obstacle than approach_clearance_m.
  NavigationField(const grid::Grid<float, 2>& sdf_m, const Vec2& goal_m,
                  const NavigationParams& params = {});
  const Vec2& goal() const { return goal_m_; }
  // Geodesic distance from p's cell to the goal plus ‖p − that cell's centre‖ (inf when the cell
  // is unreachable or outside the grid).
  double distance_m(const Vec2& p_m) const;
  // Unit direction to walk from p (zero at the goal's cell; the direction straight to the goal
  // when p's cell is unreachable, so a walker pushed off the walkable set finds its way back).
  Vec2 direction(const Vec2& p_m) const;
  const grid::Grid<float, 2>& geodesic_m() const { return dist_; }

 private:
  NavigationParams params_;
  Vec2 goal_m_;
  grid::Grid<float, 2> sdf_;
  grid::Grid<float, 2> dist_;
};

}  // namespace rhap::sim
