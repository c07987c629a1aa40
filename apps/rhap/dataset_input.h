#pragma once
// Loading a pedestrian dataset and its context (goals, maps) the same way for every CLI command:
// `predict eval`, `goals discover`.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rhap/io/prediction_map.h"
#include "rhap/prediction/goals.h"
#include "rhap/prediction/protocol.h"

namespace rhap::cli {

struct DatasetOptions {
  std::string path, format;     // format: atlas | eth | csv (empty: from the extension)
  double frame_period_s = 0.0;  // seconds per file frame; 0 = infer (one median frame gap = step)
  double step_s = 0.4;          // the protocol step the inference assumes
  std::string goals_path;       // `x y` per line; empty = discover from the dataset
  // File goals farther than this outside the tracks' box are dropped (rows that are no real
  // destination, such as Hotel's (0, −2.7e5)); 0 = max(20 m, the box's diagonal).
  double goal_margin_m = 0.0;
  std::string map_path, homography_path, obstacles_path;
  double map_cell_m = 0.1;
  prediction::GoalMapParams goal_map;  // discovery (cell 0.5 m, v_thres 0.3 m/s, ½·N_max)
  void add_to(CLI::App* app, bool with_map);
};

struct DatasetInput {
  prediction::Dataset dataset;
  Vec2 min_m = Vec2::Zero(), max_m = Vec2::Zero();  // box of all track samples
  std::vector<Vec2> goals_m;                        // the goals used (file or discovered)
  std::vector<double> goal_prior;                   // their priors (uniform for file goals)
  std::vector<Vec2> dropped_goals_m;                // file goals outside the margin
  bool goals_discovered = false;
  std::optional<prediction::GoalMap> goal_map;  // the discovery grid, when goals were discovered
  std::optional<io::PredictionMap> map;
  std::vector<prediction::PointObstacle> point_obstacles;
};

// Reads everything DatasetOptions names, reporting choices (inferred frame period, dropped goals,
// discovered goals) on stderr. Throws rhap::Error on bad input.
DatasetInput load_dataset_input(const DatasetOptions& o, bool with_map);

// Goal discovery over every sample of the dataset (GoalMap::covering the tracks' box).
prediction::GoalMap discover_goals(const prediction::Dataset& dataset, const Vec2& min_m,
                                   const Vec2& max_m, const prediction::GoalMapParams& params);

}  // namespace rhap::cli
