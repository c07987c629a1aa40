// rhap sim --scenario NAME|FILE | --all  [--method none|cvm|rhap|true-future|all] [--seeds N]
//          [--people yield-late|give-way|ignore] [--json] [--html OUT.html] [--plot OUT.png]
// The paper's experiments in simulation: a method × metric table per scenario over seeds.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "bar_plot.h"
#include "commands.h"
#include "output_path.h"
#include "replay_html.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/io/scenario.h"
#include "rhap/perception/segmenter.h"
#include "rhap/sim/episode.h"
#include "sim_metrics.h"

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
  bool people_ignore_robot = false;  // the older spelling of --people ignore
  std::string people = "yield-late";
  double yield_distance_m = 0.5;
  int candidates = 4;
  double radius_growth_mps = sim::EpisodeParams{}.radius_growth_mps;
  double speed_prior_s = sim::EpisodeParams{}.speed_prior.full_history_s;
  double person_radius_m = sim::EpisodeParams{}.planning_person_radius_m;
  bool robot_factor = sim::EpisodeParams{}.predictor_robot_factor;
  std::string plot;
  std::string sensing = "oracle";  // rgbd: run oracle and rgbd sensing side by side
  std::string backend = "truth";
  int detect_every = 1;
  double camera_hz = 10.0;
  std::string record_frames;  // rgbd, one run: write its camera frames here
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

// The rgbd sensing columns of a row (perception and map quality).
struct RgbdSummary {
  int camera_frames = 0, person_frames_visible = 0, person_frames_reported = 0;
  std::vector<double> perception_ms, map_ms;
  int64_t map_spurious_max = 0, map_missing_max = 0;
};

double med(std::vector<double> v) { return v.empty() ? NAN : median(v); }

nlohmann::json row_json(const RunSummary& s, const RgbdSummary& g) {
  nlohmann::json j = s.json(true);
  j["camera_frames"] = g.camera_frames;
  j["visible_people_reported_fraction"] =
      g.person_frames_visible ? double(g.person_frames_reported) / g.person_frames_visible : NAN;
  j["perception_median_ms"] = med(g.perception_ms);
  j["map_update_median_ms"] = med(g.map_ms);
  j["map_spurious_voxels_max"] = g.map_spurious_max;
  j["map_missing_voxels_max"] = g.map_missing_max;
  return j;
}

// Collisions and forced yields per method per scenario, as grouped bars.
void write_outcome_plot(const std::string& path, const std::vector<RunSummary>& rows,
                        const std::string& people) {
  std::vector<std::string> groups, methods;
  for (const auto& r : rows) {
    if (std::find(groups.begin(), groups.end(), r.scenario) == groups.end())
      groups.push_back(r.scenario);
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  BarChart collisions{"runs with a collision (" + people + " people)", "runs", groups, methods, {}};
  BarChart yields{"runs with a forced yield", "runs", groups, methods, {}};
  collisions.values.assign(methods.size(), std::vector<double>(groups.size(), NAN));
  yields.values = collisions.values;
  for (const auto& r : rows) {
    const size_t g = std::find(groups.begin(), groups.end(), r.scenario) - groups.begin();
    const size_t m = std::find(methods.begin(), methods.end(), r.method) - methods.begin();
    const nlohmann::json j = r.json(false);
    collisions.values[m][g] = j["runs_with_collision"].get<double>();
    yields.values[m][g] = j["runs_with_forced_yield"].get<double>();
  }
  write_bar_charts(path, {collisions, yields});
}

int run_sim(const SimOptions& o) {
  std::vector<std::string> names = o.scenarios;
  if (o.all) names = kScenarios;
  check(!names.empty(), "rhap sim", "pass --scenario NAME|FILE (repeatable) or --all");
  check(o.seeds >= 1, "--seeds", "must be >= 1");
  std::vector<pipeline::PredictionMode> modes;
  if (o.method == "all") {
    modes = {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm,
             pipeline::PredictionMode::kRhap, pipeline::PredictionMode::kTrueFuture};
  } else {
    modes = {pipeline::parse_prediction_mode(o.method)};
  }
  std::vector<io::Scenario> scenarios;
  for (const auto& n : names) scenarios.push_back(io::read_scenario(resolve(n, o.scenario_dir)));
  const sim::RobotResponse people =
      o.people_ignore_robot ? sim::RobotResponse::kIgnore : sim::parse_robot_response(o.people);
  check(std::isfinite(o.yield_distance_m) && o.yield_distance_m > 0.05, "--yield-distance",
        "must be > 0.05 m (the stopping distance)");
  check(o.candidates >= 1, "--candidates", "must be >= 1");
  check(std::isfinite(o.person_radius_m) && o.person_radius_m > 0, "--person-radius",
        "must be > 0 m");
  check(std::isfinite(o.radius_growth_mps) && o.radius_growth_mps >= 0, "--radius-growth",
        "must be >= 0 m/s");
  check(std::isfinite(o.speed_prior_s) && o.speed_prior_s >= 0, "--speed-prior",
        "must be >= 0 s (0: off)");
  check(o.jobs >= 0, "--jobs", "must be >= 0 (0: all cores)");
  check(o.detect_every >= 1, "--detect-every", "must be >= 1");
  check(std::isfinite(o.camera_hz) && o.camera_hz > 0, "--camera-hz", "must be > 0");
  check_output_folder(o.html, "--html");
  check_output_folder(o.plot, "--plot");
  std::vector<RunSummary> rows;
  std::vector<RgbdSummary> rgbd_rows;
  std::vector<sim::EpisodeResult> recorded;
  nlohmann::json run_rows = nlohmann::json::array();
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
  if (!o.record_frames.empty())
    check(sensings.size() > 1 && scenarios.size() == 1 && modes.size() == 1 && o.seeds == 1,
          "--record-frames", "needs --sensing rgbd and exactly one scenario, method and seed");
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
      ep.people = people;
      ep.yield_distance_m = o.yield_distance_m;
      ep.candidates = o.candidates;
      ep.radius_growth_mps = o.radius_growth_mps;
      ep.speed_prior.full_history_s = o.speed_prior_s;
      ep.planning_person_radius_m = o.person_radius_m;
      ep.predictor_robot_factor = o.robot_factor;
      ep.sensing = task.sensing;
      ep.backend = o.backend;
      ep.detect_every = o.detect_every;
      ep.camera_hz = o.camera_hz;
      if (task.sensing == sim::Sensing::kRgbd) ep.record_frames_dir = o.record_frames;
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
      rgbd_rows.emplace_back();
      rows.back().scenario = r.scenario;
      rows.back().method = r.method;
      rows.back().sensing = sensing;
    }
    const sim::EpisodeMetrics& m = r.metrics;
    rows.back().runs.push_back(m);
    RgbdSummary& g = rgbd_rows.back();
    g.camera_frames += m.camera_frames;
    g.person_frames_visible += m.person_frames_visible;
    g.person_frames_reported += m.person_frames_reported;
    if (m.camera_frames) g.perception_ms.push_back(m.perception_median_ms);
    if (m.map_frames) g.map_ms.push_back(m.map_median_ms);
    g.map_spurious_max = std::max(g.map_spurious_max, m.map_spurious_voxels_max);
    g.map_missing_max = std::max(g.map_missing_max, m.map_missing_voxels_max);
    nlohmann::json run = {
        {"scenario", r.scenario}, {"method", r.method}, {"sensing", sensing}, {"seed", r.seed}};
    run.update(run_metrics_json(m, false));
    run_rows.push_back(std::move(run));
    if (!r.frames.empty()) recorded.push_back(std::move(r));
  }
  std::cerr << "\nrhap sim: " << total << " runs in " << clock.elapsed_ms() / 1000.0 << " s\n";
  if (o.json) {
    nlohmann::json j;
    j["seeds"] = o.seeds;
    j["people"] = sim::to_string(people);
    for (size_t i = 0; i < rows.size(); ++i) j["rows"].push_back(row_json(rows[i], rgbd_rows[i]));
    j["runs"] = run_rows;  // per run, without timing: reproducible from the seeds
    std::cout << j.dump(2) << "\n";
  } else {
    std::string current;
    std::printf("\npeople: %s (yield distance %.2f m), %d candidates per re-plan\n",
                sim::to_string(people), o.yield_distance_m, o.candidates);
    for (size_t i = 0; i < rows.size(); ++i) {
      const RunSummary& s = rows[i];
      const RgbdSummary& g = rgbd_rows[i];
      if (s.scenario != current) {
        current = s.scenario;
        std::printf("\n%s (%d seeds)\n", current.c_str(), o.seeds);
        std::printf(
            "  method       sensing  collisions (runs) r→p/p→r  forced yields (runs)  goal   "
            "t_goal s  min clear m (median)  mean dist m  intimate  path m  irreg rad/m  "
            "evasions  stops  cycle ms med / p99\n");
      }
      const nlohmann::json r = row_json(s, g);
      std::printf(
          "  %-11s  %-7s  %4d (%2d/%2d)     %3d/%-3d  %4d (%2d/%2d)         %3.0f%%  %7.1f   "
          "%6.2f (%5.2f)        %6.2f     %5.1f%%  %6.2f  %7.2f      %6d  %5d  %6.2f / %6.2f\n",
          s.method.c_str(), s.sensing.c_str(), r["collisions"].get<int>(),
          r["runs_with_collision"].get<int>(), r["runs"].get<int>(),
          r["robot_into_person"].get<int>(), r["person_into_robot"].get<int>(),
          r["forced_yields"].get<int>(), r["runs_with_forced_yield"].get<int>(),
          r["runs"].get<int>(), 100.0 * r["goal_reached_fraction"].get<double>(),
          r["time_to_goal_median_s"].get<double>(), r["min_person_clearance_m"].get<double>(),
          r["median_min_person_clearance_m"].get<double>(),
          r["mean_person_distance_m"].get<double>(), 100.0 * r["intimate_share"].get<double>(),
          r["path_length_median_m"].get<double>(), r["path_irregularity_rad_per_m"].get<double>(),
          r["evasions"].get<int>(), r["stops"].get<int>(), r["cycle_median_ms"].get<double>(),
          r["cycle_p99_ms"].get<double>());
      if (g.camera_frames)
        std::printf(
            "          rgbd: %d camera frames, visible people reported %.1f%%, perception %.1f ms "
            "median; map update %.1f ms median, at most %lld spurious / %lld missing voxels\n",
            g.camera_frames, 100.0 * r["visible_people_reported_fraction"].get<double>(),
            r["perception_median_ms"].get<double>(), r["map_update_median_ms"].get<double>(),
            static_cast<long long>(g.map_spurious_max), static_cast<long long>(g.map_missing_max));
    }
  }
  if (!o.plot.empty()) {
    write_outcome_plot(o.plot, rows, sim::to_string(people));
    std::cerr << "rhap sim: wrote " << o.plot << "\n";
  }
  if (!o.html.empty()) {
    nlohmann::json summary = nlohmann::json::array();
    for (size_t i = 0; i < rows.size(); ++i) summary.push_back(row_json(rows[i], rgbd_rows[i]));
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
  app->add_option("--method", o->method,
                  "none, cvm, rhap, true-future (the planner is handed the people's true "
                  "unobstructed futures: the bound of prediction) or all")
      ->default_val("all");
  app->add_option("--seeds", o->seeds, "runs per scenario and method")->default_val(5);
  app->add_option("--first-seed", o->first_seed, "seed of the first run")->default_val(0);
  app->add_option("--jobs", o->jobs, "runs in parallel (0 = all cores; 1 for timing)")
      ->default_val(0);
  app->add_option("--scenarios-dir", o->scenario_dir, "where scenario names are looked up")
      ->capture_default_str();
  app->add_option("--people", o->people,
                  "how people respond to the robot: yield-late (walk their route, only brake "
                  "for a robot in their way), give-way (also step around it) or ignore")
      ->capture_default_str();
  app->add_option("--yield-distance", o->yield_distance_m,
                  "yield-late: people brake for a robot closer than this (m, surface to surface)")
      ->capture_default_str();
  app->add_flag("--people-ignore-robot", o->people_ignore_robot, "the same as --people ignore");
  app->add_option(
         "--candidates", o->candidates,
         "initialisations optimised per re-plan (1: warm start only, the release's policy)")
      ->capture_default_str();
  app->add_option("--radius-growth", o->radius_growth_mps,
                  "growth of the composited person radius per second of prediction time (m/s)")
      ->capture_default_str();
  app->add_option("--speed-prior", o->speed_prior_s,
                  "rhap: a person seen for less than this (s) walks towards 1.3 m/s, the typical "
                  "walking speed (0: off)")
      ->capture_default_str();
  app->add_option("--person-radius", o->person_radius_m,
                  "radius of the person cylinder the planner keeps out of (m; bodies are 0.3 m)")
      ->capture_default_str();
  app->add_flag("--robot-factor", o->robot_factor,
                "rhap: predict people with the paper's robot factor (they bend around the robot's "
                "current position; off by default)");
  app->add_option("--plot", o->plot, "write a PNG of collisions and forced yields per method");
  app->add_option("--sensing", o->sensing,
                  "oracle (true positions + noise), or rgbd: rendered head-camera frames → "
                  "segmentation → tracks, run side by side with oracle")
      ->capture_default_str();
  app->add_option("--backend", o->backend, "rgbd segmentation back-end: truth, dnn or hog")
      ->capture_default_str();
  app->add_option("--detect-every", o->detect_every, "rgbd: segment every N-th camera frame")
      ->capture_default_str();
  app->add_option("--record-frames", o->record_frames,
                  "rgbd, one run: also write its camera frames and robot states to this folder "
                  "(frames.csv + PNGs; replay with rhap_driver)");
  app->add_option("--camera-hz", o->camera_hz, "rgbd: camera frames per second")
      ->capture_default_str();
  app->add_flag("--json", o->json, "print JSON rows (scenario, method, collisions, …)");
  app->add_option("--html", o->html, "write a self-contained replay of seed 0 of each run");
  return {app, [o] { return run_sim(*o); }};
}

}  // namespace rhap::cli
