#pragma once
// A parameter study: one experiment (experiment.h) per parameter point, each split into
// shards_per_point shards, numbered as tasks I = point · shards_per_point + shard. The spec
// (YAML; keys are the parameter tree's, as `rhap config defaults` prints them):
//   scenarios: [change_of_places, narrow_passage]   # names or files (relative to the spec)
//   methods: [rhap, cvm]                            # default [rhap]
//   seeds: 5                                        # default 5; first_seed: 0
//   shards_per_point: 1                             # tasks per point
//   config: base.yaml                               # optional, applied first
//   set: {episode.people: give-way}                 # optional, every point
//   grid: {episode.radius_growth_mps: [0, 0.1, 0.2], receding_horizon.candidates: [1, 4]}
//   # or points: [{episode.candidates: 1}, {episode.candidates: 4}]
// A key is a section of the simulation config (receding_horizon, predictor, composite, tracks,
// walkers, perception, static_map) and its key path, or a path into the experiment's own tree
// (episode.…: the run's settings; sensings). `grid` is the Cartesian product in key order, the
// last key fastest. Every point is built and checked when the spec is read.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/sim/experiment.h"
#include "rhap/sim/experiment_part.h"

namespace rhap::sim {

struct SweepSpec {
  std::string file;                              // the spec's path
  std::string hash;                              // its bytes' hash (experiment_part.h)
  std::vector<std::string> keys;                 // the swept keys, in order
  std::vector<std::vector<std::string>> points;  // per point, one value's text per key
  int shards_per_point = 1;
  std::vector<ExperimentParams> experiments;  // per point, ready to run
  int tasks() const { return static_cast<int>(points.size()) * shards_per_point; }
};

// Throws rhap::Error naming the file and key: unknown keys (of the spec or the parameter tree),
// values a parameter refuses, both or an empty grid / points, points with other keys.
SweepSpec read_sweep_spec(const std::string& path);

// Task `task` (0 … tasks()−1): its point's shard, with the sweep's point in the part file.
nlohmann::json run_sweep_task(const SweepSpec& spec, int task, int jobs = 0);

// One row per (point, scenario, method, sensing): the swept values and the run summary over
// seeds (RunSummary::json without timing).
struct SweepTable {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> points;
  struct Row {
    int point = 0;
    RunSummary summary;
  };
  std::vector<Row> rows;
  int seeds = 0;
};
// Merges task parts (any order) per point, as merge_shards does; throws rhap::Error naming the
// file: a part of another sweep (a different spec hash), a point's shard missing or repeated.
SweepTable merge_sweep(const std::vector<nlohmann::json>& parts,
                       const std::vector<std::string>& names);
nlohmann::json to_json(const SweepTable& table);
std::string format_table(const SweepTable& table);

}  // namespace rhap::sim
