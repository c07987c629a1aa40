#pragma once
// Goal discovery by occupancy analysis (paper, Sec. "Intention Recognition"): a grid over the area
// counts n_i, the observed positions in cell i whose speed is below v_thres; with N_max = max_i n_i
// the cells with n_i > goal_fraction·N_max (paper: ½) are goal cells; each 8-connected group of
// goal cells is one goal at the visit-weighted mean of its cell centres, with N_k = Σ n_i over the
// group, and prior p(G = g_k) = N_k / Σ_l N_l (uniform while nothing has been counted).
//
// Semantic goals (e.g. furniture and doors from perception) are merged in: one within
// semantic_merge_radius_m of a discovered goal is that goal (it adds no weight); the others are
// extra goals with weight N = semantic_relative_weight × (mean N_k of the discovered goals), or 1
// each when nothing has been discovered (so they share a uniform prior).
#include <string>
#include <vector>

#include "rhap/grid/grid.h"
#include "rhap/prediction/tracks.h"

namespace rhap::prediction {

struct GoalMapParams {
  double cell_size_m = 0.5;               // grid cell edge (used by GoalMap::covering)
  double speed_threshold_mps = 0.3;       // v_thres: only slower samples count as visits
  double goal_fraction = 0.5;             // a cell is a goal when n_i > goal_fraction·N_max
  double min_goal_visits = 1.0;           // ... and n_i >= this (guards against a near-empty grid)
  double semantic_merge_radius_m = 0.75;  // a semantic goal this close to a discovered one merges
  double semantic_relative_weight = 1.0;  // weight of an unmerged semantic goal (see above)

  template <class V>
  void visit(V& v) {
    v.field("cell_size_m", cell_size_m, "grid cell edge (GoalMap::covering)");
    v.field("speed_threshold_mps", speed_threshold_mps, "v_thres: only slower samples are visits");
    v.field("goal_fraction", goal_fraction, "a cell is a goal when n_i > this·N_max ...");
    v.field("min_goal_visits", min_goal_visits, "... and n_i >= this");
    v.field("semantic_merge_radius_m", semantic_merge_radius_m,
            "a semantic goal this close to a discovered one merges");
    v.field("semantic_relative_weight", semantic_relative_weight,
            "weight of an unmerged semantic goal (× mean discovered weight)");
  }

  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

struct Goal {
  Vec2 position_m = Vec2::Zero();
  double visits = 0.0;      // N_k (for a semantic-only goal: its assigned weight)
  double prior = 0.0;       // p(G = g_k)
  bool discovered = false;  // from the visit grid
  bool semantic = false;    // from the semantic list (both may be true after a merge)
};

class GoalMap {
 public:
  // Counts visits on a grid with this geometry (cells of any size; rhap::Error if invalid).
  GoalMap(const grid::GridGeometry2& area, GoalMapParams params = {});
  // A grid of params.cell_size_m cells covering the box [min_m, max_m] (rhap::Error if empty).
  static GoalMap covering(const Vec2& min_m, const Vec2& max_m, GoalMapParams params = {});

  // One observed sample with its speed: counted when speed_mps < v_thres and p_m is inside the
  // area (samples outside are counted in outside_samples()). Non-finite input → rhap::Error.
  void observe(const Vec2& p_m, double speed_mps);
  // Every sample of a recorded track once, with speeds from central differences of neighbouring
  // samples (one-sided at the ends); a lone sample has no speed and is skipped. Calling it twice
  // with the same track counts it twice: for online use feed new samples through observe().
  void observe(const std::vector<TrackSample>& samples);
  void observe(const TrackHistory& track);

  // Replaces the semantic goals (finite positions, else rhap::Error).
  void set_semantic_goals(const std::vector<Vec2>& goals_m);
  void clear_visits();

  // Current goals, discovered ones first (in cell order), then unmerged semantic ones.
  std::vector<Goal> goals() const;
  // goals() split for PredictionScene::goals_m / goal_prior.
  std::vector<Vec2> goal_positions() const;
  std::vector<double> goal_priors() const;

  // The visit-count grid n_i (render-ready; cell centres at the geometry's voxel centres).
  const grid::Grid2<float>& visits() const { return visits_; }
  double max_visits() const;
  long outside_samples() const { return outside_samples_; }
  long counted_samples() const { return counted_samples_; }
  const GoalMapParams& params() const { return params_; }

 private:
  GoalMapParams params_;
  grid::Grid2<float> visits_;
  std::vector<Vec2> semantic_;
  long outside_samples_ = 0;
  long counted_samples_ = 0;
};

}  // namespace rhap::prediction
