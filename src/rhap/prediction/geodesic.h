#pragma once
// Walking paths around obstacles. The obstacle field is sampled on a grid of cell_m cells over a
// box; cells with d ≥ clearance_m are walkable. Per goal, Dijkstra on the 8-connected walkable
// cells (edge lengths h and √2·h) gives the walking distance D(c) to the goal's cell (the nearest
// walkable cell to the goal). A path from p descends D from p's cell (or the nearest walkable
// cell within 0.5 m) to the goal and is pulled taut: from each corner, the path is followed while
// its points stay in sight (every point of the segment walkable); the last one is the next corner.
// A person or goal off the grid, or a goal that cannot be reached, gets the straight segment.
// Distance grids are computed on first use per goal cell and kept (thread-safe).
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/distance/field.h"
#include "rhap/grid/grid.h"

namespace rhap::prediction {

struct GeodesicParams {
  double cell_m = 0.1;        // grid cell edge
  double clearance_m = 0.15;  // a cell is walkable when the field there is at least this

  template <class V>
  void visit(V& v) {
    v.field("cell_m", cell_m, "grid cell edge");
    v.field("clearance_m", clearance_m, "a cell is walkable when the field there is at least this");
  }
};

class GoalGeodesics {
 public:
  // rhap::Error for a null field, an empty box or bad params.
  GoalGeodesics(std::shared_ptr<const distance::DistanceField2> field, const Vec2& min_m,
                const Vec2& max_m, GeodesicParams params = {});
  // p, the corners, the goal (at least p and the goal).
  std::vector<Vec2> path(const Vec2& p_m, const Vec2& goal_m) const;
  static double length(const std::vector<Vec2>& path_m);
  const GeodesicParams& params() const { return params_; }

 private:
  using Distances = grid::Grid2<float>;
  std::shared_ptr<const Distances> distances_to(const Vec2i& goal_cell) const;
  bool walkable(const Vec2i& c) const;
  bool in_sight(const Vec2& a, const Vec2& b) const;
  bool nearest_walkable(const Vec2& p, Vec2i* cell) const;

  std::shared_ptr<const distance::DistanceField2> field_;
  GeodesicParams params_;
  grid::Grid2<float> clearance_;  // the field at each cell centre
  mutable std::mutex mutex_;
  mutable std::map<int64_t, std::shared_ptr<const Distances>> cache_;
};

}  // namespace rhap::prediction
