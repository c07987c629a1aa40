#include "rhap/sim/experiment.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/sim/scenario_bounds.h"

namespace rhap::sim {

const std::vector<std::string>& paper_scenarios() {
  static const std::vector<std::string> names = {"change_of_places", "change_of_places_obstacle",
                                                 "multi_goal", "narrow_passage", "half_wall"};
  return names;
}

std::vector<std::string> scenario_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("RHAP_SCENARIO_DIR"); env && *env) dirs.push_back(env);
  dirs.push_back(RHAP_INSTALL_SCENARIO_DIR);
  if (std::filesystem::is_directory(RHAP_SOURCE_SCENARIO_DIR))
    dirs.push_back(RHAP_SOURCE_SCENARIO_DIR);
  return dirs;
}

std::string find_scenario(const std::string& name, const std::vector<std::string>& dirs) {
  if (std::filesystem::is_regular_file(name)) return name;
  std::string looked;
  for (const std::string& d : dirs) {
    const std::string p = d + "/" + name + ".yaml";
    if (std::filesystem::is_regular_file(p)) return p;
    looked += " " + d;
  }
  std::string known;
  for (const auto& s : paper_scenarios()) known += " " + s;
  throw Error("--scenario: '" + name + "' is neither a file nor a scenario in" + looked +
              " (known:" + known + ")");
}

void ExperimentParams::validate() const {
  const std::string where = "ExperimentParams";
  check(!scenarios.empty(), where, "no scenarios");
  check(!modes.empty() && !sensings.empty(), where, "no methods or no sensing");
  check(seeds >= 1, where, "seeds must be >= 1");
  check(jobs >= 0, where, "jobs must be >= 0 (0 = all cores)");
  episode.validate();
  // People, goals and the memory of the runs held at once, before any run starts.
  const bool rgbd = std::count(sensings.begin(), sensings.end(), Sensing::kRgbd) > 0;
  const size_t tasks =
      scenarios.size() * modes.size() * sensings.size() * static_cast<size_t>(seeds);
  const size_t workers = static_cast<size_t>(std::max(1, jobs > 0 ? jobs : num_threads()));
  for (const io::Scenario& sc : scenarios)
    check_scenario_bounds(sc, rgbd, static_cast<int>(std::min(workers, tasks)));
  if (!record_frames_dir.empty())
    check(std::count(sensings.begin(), sensings.end(), Sensing::kRgbd) == 1 &&
              scenarios.size() == 1 && modes.size() == 1 && seeds == 1,
          "--record-frames", "needs --sensing rgbd and exactly one scenario, method and seed");
}

std::vector<ExperimentTask> experiment_tasks(const ExperimentParams& params) {
  std::vector<ExperimentTask> tasks;
  for (size_t i = 0; i < params.scenarios.size(); ++i)
    for (pipeline::PredictionMode mode : params.modes)
      for (Sensing sensing : params.sensings)
        for (int k = 0; k < params.seeds; ++k) tasks.push_back({i, mode, sensing, k});
  return tasks;
}

ExperimentShard run_experiment_shard(const ExperimentParams& params, int index, int count) {
  params.validate();
  check(count >= 1 && index >= 0 && index < count, "--shard",
        std::to_string(index) + "/" + std::to_string(count) + " must be k/N with 0 <= k < N");
  const std::vector<ExperimentTask> grid = experiment_tasks(params);
  std::vector<int> mine;
  for (int t = index; t < static_cast<int>(grid.size()); t += count) mine.push_back(t);
  const int total = static_cast<int>(mine.size());
  std::vector<EpisodeResult> results(mine.size());
  std::atomic<size_t> next{0};
  std::mutex report;
  std::exception_ptr failure;
  int done = 0;
  const auto worker = [&] {
    for (size_t i = next++; i < mine.size(); i = next++) {
      const ExperimentTask& task = grid[mine[i]];
      EpisodeParams ep = params.episode;
      ep.record = params.record_first_seed && task.k == 0;
      ep.sensing = task.sensing;
      ep.record_frames_dir = task.sensing == Sensing::kRgbd ? params.record_frames_dir : "";
      try {
        results[i] = run_episode(params.scenarios[task.scenario], task.mode,
                                 static_cast<uint64_t>(params.first_seed + task.k), ep);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = mine.size();
        return;
      }
      std::lock_guard<std::mutex> lock(report);
      ++done;
      if (params.progress) params.progress(results[i], task.sensing, done, total);
    }
  };
  const int jobs =
      std::max(1, std::min<int>(params.jobs > 0 ? params.jobs : num_threads(), std::max(1, total)));
  ScopedThreads one_thread_each(1);  // the runs are the parallelism
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  ExperimentShard shard;
  shard.index = index;
  shard.count = count;
  shard.tasks = static_cast<int>(grid.size());
  for (size_t i = 0; i < mine.size(); ++i) shard.runs.emplace_back(mine[i], std::move(results[i]));
  return shard;
}

ExperimentResult aggregate_experiment(const ExperimentParams& params,
                                      std::vector<EpisodeResult> results) {
  const std::vector<ExperimentTask> tasks = experiment_tasks(params);
  check(results.size() == tasks.size(), "aggregate_experiment",
        std::to_string(results.size()) + " runs for a grid of " + std::to_string(tasks.size()));
  ExperimentResult out;
  for (size_t t = 0; t < tasks.size(); ++t) {
    EpisodeResult& r = results[t];
    const std::string sensing = to_string(tasks[t].sensing);
    if (out.rows.empty() || out.rows.back().scenario != r.scenario ||
        out.rows.back().method != r.method || out.rows.back().sensing != sensing) {
      out.rows.emplace_back();
      out.rows.back().scenario = r.scenario;
      out.rows.back().method = r.method;
      out.rows.back().sensing = sensing;
    }
    out.rows.back().runs.push_back(r.metrics);
    nlohmann::json run = {
        {"scenario", r.scenario}, {"method", r.method}, {"sensing", sensing}, {"seed", r.seed}};
    run.update(run_metrics_json(r.metrics, false));
    out.runs.push_back(std::move(run));
    if (!r.frames.empty()) out.recorded.push_back(std::move(r));
  }
  return out;
}

ExperimentResult run_experiment(const ExperimentParams& params) {
  Stopwatch clock;
  ExperimentShard all = run_experiment_shard(params, 0, 1);
  std::vector<EpisodeResult> results;
  for (auto& [t, run] : all.runs) results.push_back(std::move(run));
  ExperimentResult out = aggregate_experiment(params, std::move(results));
  out.wall_s = clock.elapsed_ms() / 1000.0;
  return out;
}

nlohmann::json to_json(const ExperimentResult& result, const ExperimentParams& params) {
  nlohmann::json j;
  j["seeds"] = params.seeds;
  j["people"] = to_string(params.episode.people);
  for (const RunSummary& r : result.rows) j["rows"].push_back(r.json(true));
  j["runs"] = result.runs;  // per run, without timing: reproducible from the seeds
  return j;
}

std::string format_table(const ExperimentResult& result, const ExperimentParams& params) {
  std::string out;
  char line[1024];
  std::snprintf(
      line, sizeof line, "\npeople: %s (yield distance %.2f m), %d candidates per re-plan\n",
      to_string(params.episode.people), params.episode.yield_distance_m, params.episode.candidates);
  out += line;
  std::string current;
  for (const RunSummary& s : result.rows) {
    if (s.scenario != current) {
      current = s.scenario;
      std::snprintf(line, sizeof line, "\n%s (%d seeds)\n", current.c_str(), params.seeds);
      out += line;
      out +=
          "  method       sensing  collisions (runs) r→p/p→r  forced yields (runs)  goal   "
          "t_goal s  min clear m (median)  mean dist m  intimate  path m  irreg rad/m  "
          "evasions  stops  cycle ms med / p99\n";
    }
    const nlohmann::json r = s.json(true);
    std::snprintf(
        line, sizeof line,
        "  %-11s  %-7s  %4d (%2d/%2d)     %3d/%-3d  %4d (%2d/%2d)         %3.0f%%  %7.1f   "
        "%6.2f (%5.2f)        %6.2f     %5.1f%%  %6.2f  %7.2f      %6d  %5d  %6.2f / %6.2f\n",
        s.method.c_str(), s.sensing.c_str(), r["collisions"].get<int>(),
        r["runs_with_collision"].get<int>(), r["runs"].get<int>(),
        r["robot_into_person"].get<int>(), r["person_into_robot"].get<int>(),
        r["forced_yields"].get<int>(), r["runs_with_forced_yield"].get<int>(), r["runs"].get<int>(),
        100.0 * r["goal_reached_fraction"].get<double>(), r["time_to_goal_median_s"].get<double>(),
        r["min_person_clearance_m"].get<double>(), r["median_min_person_clearance_m"].get<double>(),
        r["mean_person_distance_m"].get<double>(), 100.0 * r["intimate_share"].get<double>(),
        r["path_length_median_m"].get<double>(), r["path_irregularity_rad_per_m"].get<double>(),
        r["evasions"].get<int>(), r["stops"].get<int>(), r["cycle_median_ms"].get<double>(),
        r["cycle_p99_ms"].get<double>());
    out += line;
    if (r["camera_frames"].get<int>() > 0) {
      std::snprintf(
          line, sizeof line,
          "          rgbd: %d camera frames, visible people reported %.1f%%, perception %.1f ms "
          "median; map update %.1f ms median, at most %lld spurious / %lld missing voxels\n",
          r["camera_frames"].get<int>(),
          100.0 * r["visible_people_reported_fraction"].get<double>(),
          r["perception_median_ms"].get<double>(), r["map_update_median_ms"].get<double>(),
          static_cast<long long>(r["map_spurious_voxels_max"].get<int64_t>()),
          static_cast<long long>(r["map_missing_voxels_max"].get<int64_t>()));
      out += line;
    }
  }
  return out;
}

}  // namespace rhap::sim
