// rhap sim --scenario NAME|FILE | --all  [--method none|cvm|rhap|all] [--seeds N] [--json]
//          [--html OUT.html]
// The paper's experiments in simulation: a method × metric table per scenario over seeds.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.h"
#include "replay_html.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/io/scenario.h"
#include "rhap/perception/segmenter.h"
#include "rhap/sim/episode.h"

namespace rhap::cli {
namespace {

const std::vector<std::string> kScenarios = {"change_of_places", "change_of_places_obstacle",
                                             "multi_goal", "narrow_passage", "half_wall"};

struct SimOptions {
  std::vector<std::string> scenarios;
  bool all = false;
  std::string method = "all";
  int seeds = 5;
  int first_seed = 0;
  int jobs = 0;  // 0 = all cores
  bool json = false;
  bool people_ignore_robot = false;
  std::string sensing = "oracle";  // rgbd: run oracle and rgbd sensing side by side
  std::string backend = "truth";
  int detect_every = 1;
  double camera_hz = 10.0;
  std::string html;
  std::string scenario_dir = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios";
};

std::string resolve(const std::string& name, const std::string& dir) {
  if (std::filesystem::exists(name)) return name;
  const std::string p = dir + "/" + name + ".yaml";
  if (std::filesystem::exists(p)) return p;
  std::string known;
  for (const auto& s : kScenarios) known += " " + s;
  throw Error("--scenario: '" + name + "' is neither a file nor a scenario in " + dir +
              " (known:" + known + ")");
}

struct Summary {
  std::string scenario, method, sensing;
  int camera_frames = 0, person_frames_visible = 0, person_frames_reported = 0;
  std::vector<double> perception_ms, map_ms;
  int64_t map_spurious_max = 0, map_missing_max = 0;
  int runs = 0, runs_with_collision = 0, collisions = 0, goal_reached = 0;
  std::vector<double> time_to_goal, person_clearance, obstacle_clearance, path, cycle_med,
      cycle_p99;
  int replans = 0, recoveries = 0, stops = 0, budget_misses = 0;
};

double med(std::vector<double> v) { return v.empty() ? NAN : median(v); }
double minimum(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
}
double maximum(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

nlohmann::json row_json(const Summary& s) {
  return {
      {"scenario", s.scenario},
      {"method", s.method},
      {"sensing", s.sensing},
      {"camera_frames", s.camera_frames},
      {"visible_people_reported_fraction",
       s.person_frames_visible ? double(s.person_frames_reported) / s.person_frames_visible : NAN},
      {"perception_median_ms", med(s.perception_ms)},
      {"map_update_median_ms", med(s.map_ms)},
      {"map_spurious_voxels_max", s.map_spurious_max},
      {"map_missing_voxels_max", s.map_missing_max},
      {"runs", s.runs},
      {"collisions", s.collisions},
      {"runs_with_collision", s.runs_with_collision},
      {"goal_reached", s.goal_reached},
      {"goal_reached_fraction", s.runs ? static_cast<double>(s.goal_reached) / s.runs : 0.0},
      {"time_to_goal_median_s", med(s.time_to_goal)},
      {"min_person_clearance_m", minimum(s.person_clearance)},
      {"median_min_person_clearance_m", med(s.person_clearance)},
      {"min_obstacle_clearance_m", minimum(s.obstacle_clearance)},
      {"path_length_median_m", med(s.path)},
      {"replans", s.replans},
      {"recoveries", s.recoveries},
      {"stops", s.stops},
      {"budget_misses", s.budget_misses},
      {"cycle_median_ms", med(s.cycle_med)},
      {"cycle_p99_ms", maximum(s.cycle_p99)}};
}

int run_sim(const SimOptions& o) {
  std::vector<std::string> names = o.scenarios;
  if (o.all) names = kScenarios;
  check(!names.empty(), "rhap sim", "pass --scenario NAME|FILE (repeatable) or --all");
  check(o.seeds >= 1, "--seeds", "must be >= 1");
  std::vector<pipeline::PredictionMode> modes;
  if (o.method == "all") {
    modes = {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm,
             pipeline::PredictionMode::kRhap};
  } else {
    modes = {pipeline::parse_prediction_mode(o.method)};
  }
  std::vector<io::Scenario> scenarios;
  for (const auto& n : names) scenarios.push_back(io::read_scenario(resolve(n, o.scenario_dir)));
  std::vector<Summary> rows;
  std::vector<sim::EpisodeResult> recorded;
  int done = 0;
  Stopwatch clock;
  // Every (scenario, method, seed) run is independent: run them on `jobs` threads, then
  // aggregate in a fixed order (the table does not depend on the thread count).
  struct Task {
    size_t scenario;
    pipeline::PredictionMode mode;
    sim::Sensing sensing;
    int k;
  };
  std::vector<sim::Sensing> sensings = {sim::parse_sensing(o.sensing)};
  if (sensings[0] == sim::Sensing::kRgbd) sensings = {sim::Sensing::kOracle, sim::Sensing::kRgbd};
  if (sensings.size() > 1) perception::make_segmenter(o.backend);  // fail early, clearly
  std::vector<Task> tasks;
  for (size_t i = 0; i < scenarios.size(); ++i)
    for (pipeline::PredictionMode mode : modes)
      for (sim::Sensing sensing : sensings)
        for (int k = 0; k < o.seeds; ++k) tasks.push_back({i, mode, sensing, k});
  const int total = static_cast<int>(tasks.size());
  std::vector<sim::EpisodeResult> results(tasks.size());
  std::atomic<size_t> next{0};
  std::mutex report;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (size_t t = next++; t < tasks.size(); t = next++) {
      const Task& task = tasks[t];
      sim::EpisodeParams ep;
      ep.record = !o.html.empty() && task.k == 0;
      ep.people_give_way = !o.people_ignore_robot;
      ep.sensing = task.sensing;
      ep.backend = o.backend;
      ep.detect_every = o.detect_every;
      ep.camera_hz = o.camera_hz;
      try {
        results[t] = sim::run_episode(scenarios[task.scenario], task.mode,
                                      static_cast<uint64_t>(o.first_seed + task.k), ep);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = tasks.size();
        return;
      }
      std::lock_guard<std::mutex> lock(report);
      const sim::EpisodeResult& r = results[t];
      ++done;
      std::cerr << "\rrhap sim: " << done << " / " << total << " runs (" << r.scenario << ", "
                << r.method << ", " << sim::to_string(task.sensing) << ", seed " << r.seed << ": "
                << (r.metrics.collisions ? "COLLISION" : "no collision") << ", "
                << (r.metrics.goal_reached ? "goal" : "no goal") << ")        " << std::flush;
    }
  };
  const int jobs = std::max(
      1, std::min<int>(o.jobs > 0 ? o.jobs : num_threads(), static_cast<int>(tasks.size())));
  ScopedThreads one_thread_each(1);  // the runs are the parallelism
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  for (size_t t = 0; t < tasks.size(); ++t) {
    sim::EpisodeResult& r = results[t];
    const std::string sensing = sim::to_string(tasks[t].sensing);
    if (rows.empty() || rows.back().scenario != r.scenario || rows.back().method != r.method ||
        rows.back().sensing != sensing) {
      rows.emplace_back();
      rows.back().scenario = r.scenario;
      rows.back().method = r.method;
      rows.back().sensing = sensing;
    }
    Summary& s = rows.back();
    const sim::EpisodeMetrics& m = r.metrics;
    ++s.runs;
    s.collisions += m.collisions;
    s.runs_with_collision += m.collisions > 0;
    s.goal_reached += m.goal_reached;
    if (m.goal_reached) s.time_to_goal.push_back(m.time_to_goal_s);
    if (std::isfinite(m.min_person_clearance_m))
      s.person_clearance.push_back(m.min_person_clearance_m);
    s.obstacle_clearance.push_back(m.min_obstacle_clearance_m);
    s.path.push_back(m.path_length_m);
    s.cycle_med.push_back(m.cycle_median_ms);
    s.cycle_p99.push_back(m.cycle_p99_ms);
    s.replans += m.replans;
    s.recoveries += m.recoveries;
    s.stops += m.stops;
    s.budget_misses += m.budget_misses;
    s.camera_frames += m.camera_frames;
    s.person_frames_visible += m.person_frames_visible;
    s.person_frames_reported += m.person_frames_reported;
    if (m.camera_frames) s.perception_ms.push_back(m.perception_median_ms);
    if (m.map_frames) s.map_ms.push_back(m.map_median_ms);
    s.map_spurious_max = std::max(s.map_spurious_max, m.map_spurious_voxels_max);
    s.map_missing_max = std::max(s.map_missing_max, m.map_missing_voxels_max);
    if (!r.frames.empty()) recorded.push_back(std::move(r));
  }
  std::cerr << "\nrhap sim: " << total << " runs in " << clock.elapsed_ms() / 1000.0 << " s\n";
  if (o.json) {
    nlohmann::json j;
    j["seeds"] = o.seeds;
    for (const auto& s : rows) j["rows"].push_back(row_json(s));
    std::cout << j.dump(2) << "\n";
  } else {
    std::string current;
    for (const auto& s : rows) {
      if (s.scenario != current) {
        current = s.scenario;
        std::printf("\n%s (%d seeds)\n", current.c_str(), o.seeds);
        std::printf(
            "  method  sensing  collisions (runs)  goal   t_goal s  min clear person m (median)  "
            "min clear obst m  path m  replans  recov  stops  cycle ms med / p99\n");
      }
      const nlohmann::json r = row_json(s);
      std::printf(
          "  %-6s  %-7s  %4d (%2d/%2d)        %3.0f%%  %7.1f   %7.2f (%5.2f)               "
          "%6.2f        %6.2f  %7d  %5d  %5d  %6.2f / %6.2f\n",
          s.method.c_str(), s.sensing.c_str(), s.collisions, s.runs_with_collision, s.runs,
          100.0 * r["goal_reached_fraction"].get<double>(),
          r["time_to_goal_median_s"].get<double>(), r["min_person_clearance_m"].get<double>(),
          r["median_min_person_clearance_m"].get<double>(),
          r["min_obstacle_clearance_m"].get<double>(), r["path_length_median_m"].get<double>(),
          s.replans, s.recoveries, s.stops, r["cycle_median_ms"].get<double>(),
          r["cycle_p99_ms"].get<double>());
      if (s.camera_frames)
        std::printf(
            "          rgbd: %d camera frames, visible people reported %.1f%%, perception %.1f ms "
            "median; map update %.1f ms median, at most %lld spurious / %lld missing voxels\n",
            s.camera_frames, 100.0 * r["visible_people_reported_fraction"].get<double>(),
            r["perception_median_ms"].get<double>(), r["map_update_median_ms"].get<double>(),
            static_cast<long long>(s.map_spurious_max), static_cast<long long>(s.map_missing_max));
    }
  }
  if (!o.html.empty()) {
    nlohmann::json summary = nlohmann::json::array();
    for (const auto& s : rows) summary.push_back(row_json(s));
    write_replay_html(o.html, scenarios, recorded, summary);
    std::cerr << "rhap sim: wrote " << o.html << "\n";
  }
  return 0;
}

}  // namespace

Command add_sim(CLI::App& root) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* app = root.add_subcommand(
      "sim", "The paper's five experiments in simulation: none / cvm / rhap prediction");
  app->add_option("--scenario", o->scenarios,
                  "scenario name (change_of_places, change_of_places_obstacle, multi_goal, "
                  "narrow_passage, half_wall) or YAML file; repeatable");
  app->add_flag("--all", o->all, "run all five scenarios");
  app->add_option("--method", o->method, "none, cvm, rhap or all")->default_val("all");
  app->add_option("--seeds", o->seeds, "runs per scenario and method")->default_val(5);
  app->add_option("--first-seed", o->first_seed, "seed of the first run")->default_val(0);
  app->add_option("--jobs", o->jobs, "runs in parallel (0 = all cores; 1 for timing)")
      ->default_val(0);
  app->add_option("--scenarios-dir", o->scenario_dir, "where scenario names are looked up")
      ->capture_default_str();
  app->add_flag("--people-ignore-robot", o->people_ignore_robot,
                "people walk as if the robot were not there (default: they give way at close "
                "range)");
  app->add_option("--sensing", o->sensing,
                  "oracle (true positions + noise), or rgbd: rendered head-camera frames → "
                  "segmentation → tracks, run side by side with oracle")
      ->capture_default_str();
  app->add_option("--backend", o->backend, "rgbd segmentation back-end: truth, dnn or hog")
      ->capture_default_str();
  app->add_option("--detect-every", o->detect_every, "rgbd: segment every N-th camera frame")
      ->capture_default_str();
  app->add_option("--camera-hz", o->camera_hz, "rgbd: camera frames per second")
      ->capture_default_str();
  app->add_flag("--json", o->json, "print JSON rows (scenario, method, collisions, …)");
  app->add_option("--html", o->html, "write a self-contained replay of seed 0 of each run");
  return {app, [o] { return run_sim(*o); }};
}

}  // namespace rhap::cli
