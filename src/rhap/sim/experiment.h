#pragma once
// An experiment: every (scenario, method, sensing, seed) episode (episode.h) of a grid, run on
// `jobs` threads and aggregated in the grid's order, so the table depends only on the scenarios,
// the parameters and the seeds — never on the thread count or the order the runs finish in.
// Seeds first_seed … first_seed + seeds − 1; each episode is reproducible from its seed alone.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/io/scenario.h"
#include "rhap/sim/episode.h"
#include "rhap/sim/run_summary.h"

namespace rhap::sim {

struct ExperimentParams {
  std::vector<io::Scenario> scenarios;
  std::vector<pipeline::PredictionMode> modes = {pipeline::PredictionMode::kRhap};
  std::vector<Sensing> sensings = {Sensing::kOracle};
  int seeds = 5;
  int first_seed = 0;
  int jobs = 0;                    // runs in parallel (0: all cores); each run is single-threaded
  EpisodeParams episode;           // every run's parameters (its sensing comes from `sensings`)
  bool record_first_seed = false;  // keep the replay frames of each grid cell's first seed
  // An rgbd run's camera log (EpisodeParams::record_frames_dir): only for a grid of one run.
  std::string record_frames_dir;
  // Called after each run (under a lock; runs may finish in any order).
  std::function<void(const EpisodeResult&, Sensing, int done, int total)> progress;

  // Left out: the scenarios (scene data, not settings), the camera log folder (an output path)
  // and the progress callback.
  template <class V>
  void visit(V& v) {
    v.choices(
        "modes", modes, [](pipeline::PredictionMode m) { return pipeline::to_string(m); },
        pipeline::parse_prediction_mode, "prediction modes, each of none, cvm, rhap, true-future");
    v.choices(
        "sensings", sensings, [](Sensing s) { return to_string(s); }, parse_sensing,
        "sensings, each oracle or rgbd");
    v.field("seeds", seeds, "seeds first_seed … first_seed + seeds − 1");
    v.field("first_seed", first_seed, "");
    v.field("jobs", jobs, "runs in parallel (0: all cores)");
    v.group("episode", episode, "every run's parameters (its sensing from sensings)");
    v.field("record_first_seed", record_first_seed,
            "keep the replay frames of each grid cell's first seed");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct ExperimentResult {
  std::vector<RunSummary> rows;  // per (scenario, method, sensing), in the grid's order
  nlohmann::json runs = nlohmann::json::array();  // one row per run, without timing
  std::vector<EpisodeResult> recorded;            // the runs that kept replay frames
  double wall_s = 0.0;
};

// Throws rhap::Error for bad parameters, and rethrows the first run's error (naming the scenario).
ExperimentResult run_experiment(const ExperimentParams& params);

// One run of the grid: the scenario's index, the method, the sensing and the seed's offset k
// (seed first_seed + k).
struct ExperimentTask {
  size_t scenario = 0;
  pipeline::PredictionMode mode = pipeline::PredictionMode::kRhap;
  Sensing sensing = Sensing::kOracle;
  int k = 0;
};
// The grid in its order: scenarios, then methods, then sensings, then seeds.
std::vector<ExperimentTask> experiment_tasks(const ExperimentParams& params);

// Shard `index` of `count` of an experiment: the runs of tasks index, index + count, … Each run
// depends only on its task (its seed), never on the shard, the count or the thread count.
struct ExperimentShard {
  int index = 0, count = 1;
  int tasks = 0;                                    // runs in the whole grid
  std::vector<std::pair<int, EpisodeResult>> runs;  // (task index, its run), ascending
};
ExperimentShard run_experiment_shard(const ExperimentParams& params, int index, int count);
// The whole grid's rows, runs and recordings from every task's run (results[t] for task t).
ExperimentResult aggregate_experiment(const ExperimentParams& params,
                                      std::vector<EpisodeResult> results);

// {"seeds", "people", "rows": [RunSummary::json(true)…], "runs": […]}.
nlohmann::json to_json(const ExperimentResult& result, const ExperimentParams& params);
// The method × metric table per scenario, as `rhap sim` prints it.
std::string format_table(const ExperimentResult& result, const ExperimentParams& params);

// The paper's five experiments, by name (examples/scenarios/).
const std::vector<std::string>& paper_scenarios();
// Where names are looked up: $RHAP_SCENARIO_DIR when set, the installed data folder
// (share/rhap/scenarios), then the source tree's examples/scenarios when it exists.
std::vector<std::string> scenario_dirs();
// The scenario `name_or_path`: a YAML file, or a name looked up as NAME.yaml in each folder of
// scenario_dirs() in turn. rhap::Error lists where it looked and the known names.
std::string find_scenario(const std::string& name_or_path,
                          const std::vector<std::string>& dirs = scenario_dirs());

}  // namespace rhap::sim
