// rhap sim --scenario NAME|FILE | --all  [--method none|cvm|rhap|true-future|all] [--seeds N]
//          [--people yield-late|give-way|ignore] [--json] [--html OUT.html] [--plot OUT.png]
//          [--shard k/N --out PART.json]
// rhap sim merge PART.json… [--json] [--html OUT.html] [--plot OUT.png]
// The paper's experiments in simulation: a method × metric table per scenario over seeds; a
// shard runs every N-th episode of the grid, and merging the N parts gives the single run's output.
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
#include "config_sections.h"
#include "json_file.h"
#include "output_path.h"
#include "replay_html.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/io/output_files.h"
#include "rhap/io/scenario.h"
#include "rhap/perception/segmenter.h"
#include "rhap/sim/episode.h"
#include "rhap/sim/episode_mcap.h"
#include "rhap/sim/experiment.h"
#include "rhap/sim/experiment_part.h"
#include "shard_option.h"

namespace rhap::cli {
namespace {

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
  std::string config;         // receding_horizon and predictor sections
  std::string html;
  std::string mcap;          // MCAP file(s) for Foxglove of the recorded runs
  std::string scenario_dir;  // empty: sim::scenario_dirs()
  std::string shard;         // "k/N": run every N-th episode, write it to `out`
  std::string out;
};

// Collisions and forced yields per method per scenario, as grouped bars.
void write_outcome_plot(const std::string& path, const std::vector<sim::RunSummary>& rows,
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

// The table (or JSON), the outcome plot and the replay of a whole experiment.
int print_experiment(const sim::ExperimentResult& result, const sim::ExperimentParams& ep,
                     const SimOptions& o) {
  if (o.json) {
    std::cout << sim::to_json(result, ep).dump(2) << "\n";
  } else {
    std::cout << sim::format_table(result, ep);
  }
  // The plot, the replay and the MCAP files appear together, once all are written.
  io::OutputFiles files;
  if (!o.plot.empty())
    files.write(o.plot, [&](const std::string& t) {
      write_outcome_plot(t, result.rows, sim::to_string(ep.episode.people));
    });
  nlohmann::json summary = nlohmann::json::array();
  for (const sim::RunSummary& r : result.rows) summary.push_back(r.json(true));
  if (!o.html.empty())
    files.write(o.html, [&](const std::string& t) {
      write_replay_html(t, ep.scenarios, result.recorded, summary);
    });
  if (!o.mcap.empty()) {
    sim::SimMcapParams mp;
    mp.planning_person_radius_m = ep.episode.planning_person_radius_m;
    mp.radius_growth_mps = ep.episode.radius_growth_mps;
    mp.camera_images = std::count(ep.sensings.begin(), ep.sensings.end(), sim::Sensing::kRgbd) > 0;
    sim::write_sim_mcap(o.mcap, ep.scenarios, result.recorded, summary, mp, &files);
  }
  files.commit();
  for (const std::string& f : files.targets()) std::cerr << "rhap sim: wrote " << f << "\n";
  return 0;
}

// One shard of the grid to --out (a partial table would mislead: `rhap sim merge` prints it).
int run_shard(const SimOptions& o, const sim::ExperimentParams& ep) {
  const auto [k, n] = parse_shard(o.shard.empty() ? "0/1" : o.shard);
  check(!o.out.empty(), "--shard", "needs --out PART.json (merge the parts with rhap sim merge)");
  check(o.plot.empty() && !o.json, "--shard",
        "writes only --out; --plot and --json belong to rhap sim merge");
  check_output_folder(o.out, "--out");
  Stopwatch clock;
  const sim::ExperimentShard shard = sim::run_experiment_shard(ep, k, n);
  write_json_file(o.out, sim::shard_to_json(shard, ep));
  std::cerr << "\nrhap sim: shard " << k << "/" << n << ": " << shard.runs.size() << " of "
            << shard.tasks << " runs in " << clock.elapsed_ms() / 1000.0 << " s, wrote " << o.out
            << "\n";
  return 0;
}

int run_sim(const SimOptions& o) {
  std::vector<std::string> names = o.scenarios;
  if (o.all) names = sim::paper_scenarios();
  check(!names.empty(), "rhap sim", "pass --scenario NAME|FILE (repeatable) or --all");
  check(o.seeds >= 1, "--seeds", "must be >= 1");
  std::vector<pipeline::PredictionMode> modes;
  if (o.method == "all") {
    modes = {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm,
             pipeline::PredictionMode::kRhap, pipeline::PredictionMode::kTrueFuture};
  } else {
    for (size_t a = 0; a <= o.method.size();) {  // a comma-separated list
      const size_t b = std::min(o.method.find(',', a), o.method.size());
      modes.push_back(pipeline::parse_prediction_mode(o.method.substr(a, b - a)));
      a = b + 1;
    }
  }
  std::vector<io::Scenario> scenarios;
  const std::vector<std::string> dirs =
      o.scenario_dir.empty() ? sim::scenario_dirs() : std::vector<std::string>{o.scenario_dir};
  for (const auto& n : names) scenarios.push_back(io::read_scenario(sim::find_scenario(n, dirs)));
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
  check_output_folder(o.mcap, "--mcap");
  check_distinct_outputs({{"--html", o.html}, {"--plot", o.plot}, {"--mcap", o.mcap}});
  sim::ExperimentParams ep;
  ep.scenarios = scenarios;
  ep.modes = modes;
  ep.sensings = {sim::parse_sensing(o.sensing)};
  if (ep.sensings[0] == sim::Sensing::kRgbd) {
    ep.sensings = {sim::Sensing::kOracle, sim::Sensing::kRgbd};
    perception::make_segmenter(o.backend);  // fail early, clearly
  }
  ep.seeds = o.seeds;
  ep.first_seed = o.first_seed;
  ep.jobs = o.jobs;
  ep.record_first_seed = !o.html.empty() || !o.mcap.empty();
  ep.record_frames_dir = o.record_frames;
  sim::EpisodeParams& e = ep.episode;
  e.people = people;
  e.yield_distance_m = o.yield_distance_m;
  e.candidates = o.candidates;
  e.radius_growth_mps = o.radius_growth_mps;
  e.speed_prior.full_history_s = o.speed_prior_s;
  e.planning_person_radius_m = o.person_radius_m;
  e.predictor_robot_factor = o.robot_factor;
  e.backend = o.backend;
  e.detect_every = o.detect_every;
  e.camera_hz = o.camera_hz;
  if (!o.config.empty()) {
    const auto sections = io::read_params_yaml(o.config, config_section_names());
    sim::EpisodeConfig& c = e.config;
    c.source = o.config;
    c.receding_horizon = io::params_section(sections, "receding_horizon");
    c.predictor = io::params_section(sections, "predictor");
    c.composite = io::params_section(sections, "composite");
    c.tracks = io::params_section(sections, "tracks");
    c.walkers = io::params_section(sections, "walkers");
    c.perception = io::params_section(sections, "perception");
    c.static_map = io::params_section(sections, "static_map");
    c.check();  // fail before any run, naming the file
  }
  ep.progress = [](const sim::EpisodeResult& r, sim::Sensing sensing, int done, int total) {
    std::cerr << "\rrhap sim: " << done << " / " << total << " runs (" << r.scenario << ", "
              << r.method << ", " << sim::to_string(sensing) << ", seed " << r.seed << ": "
              << (r.metrics.collisions ? "COLLISION" : "no collision") << ", "
              << (r.metrics.goal_reached ? "goal" : "no goal") << ")        " << std::flush;
  };
  if (!o.shard.empty() || !o.out.empty()) return run_shard(o, ep);
  const sim::ExperimentResult result = sim::run_experiment(ep);
  std::cerr << "\nrhap sim: " << result.runs.size() << " runs in " << result.wall_s << " s\n";
  return print_experiment(result, ep, o);
}

// The run's outputs from merged shards, as the single run writes them.
int run_merge(const std::vector<std::string>& files, const SimOptions& o) {
  check_output_folder(o.html, "--html");
  check_output_folder(o.plot, "--plot");
  check_output_folder(o.mcap, "--mcap");
  check_distinct_outputs({{"--html", o.html}, {"--plot", o.plot}, {"--mcap", o.mcap}});
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const std::string& f : files) inputs.emplace_back("parts", f);
  for (const auto& [option, path] : {std::pair<std::string, std::string>{"--html", o.html},
                                     {"--plot", o.plot},
                                     {"--mcap", o.mcap}})
    check_not_input(path, option, inputs);
  std::vector<nlohmann::json> parts;
  for (const std::string& f : files) parts.push_back(read_json_file(f));
  sim::MergedExperiment merged = sim::merge_shards(parts, files);
  if (!o.html.empty() || !o.mcap.empty()) {
    check(merged.params.record_first_seed, o.html.empty() ? "--mcap" : "--html",
          "the shards kept no replay frames: run them with --html or --mcap too (any path)");
    sim::load_scenarios(&merged);
  }
  std::cerr << "rhap sim merge: " << merged.result.runs.size() << " runs from " << files.size()
            << " shards\n";
  return print_experiment(merged.result, merged.params, o);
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
                  "unobstructed futures: the bound of prediction), a comma-separated list of "
                  "them, or all")
      ->default_val("all");
  app->add_option("--seeds", o->seeds, "runs per scenario and method")->default_val(5);
  app->add_option("--first-seed", o->first_seed, "seed of the first run")->default_val(0);
  app->add_option("--jobs", o->jobs, "runs in parallel (0 = all cores; 1 for timing)")
      ->default_val(0);
  app->add_option("--scenarios-dir", o->scenario_dir,
                  "where scenario names are looked up (default: $RHAP_SCENARIO_DIR, the installed "
                  "share/rhap/scenarios, then the source tree's examples/scenarios)");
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
  app->add_option("--config", o->config,
                  "YAML whose receding_horizon and predictor sections change the closed loop's "
                  "settings, applied last (rhap config defaults)");
  app->add_flag("--json", o->json, "print JSON rows (scenario, method, collisions, …)");
  app->add_option("--html", o->html, "write a self-contained replay of seed 0 of each run");
  app->add_option("--mcap", o->mcap,
                  "write seed 0 of each run as an MCAP file for Foxglove (several runs: "
                  "OUT-<scenario>-<method>-<seed>.mcap; docs/mcap.md)");
  app->add_option("--shard", o->shard,
                  "run only episodes k, k+N, … of the grid (k/N; needs --out; combine the parts "
                  "with rhap sim merge)");
  app->add_option("--out", o->out, "write this run's episodes, mergeable, to this JSON file");
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* merge = app->add_subcommand(
      "merge", "Combine `rhap sim --shard k/N --out PART.json` parts into the single run's output");
  merge->add_option("parts", *files, "the N parts, any order")->required();
  merge->add_flag("--json", o->json, "print JSON rows, as rhap sim --json");
  merge->add_option("--html", o->html, "write the replay (the parts must have kept frames)");
  merge->add_option("--plot", o->plot, "write the PNG of collisions and forced yields");
  merge->add_option("--mcap", o->mcap, "write the MCAP file(s) (the parts must have kept frames)");
  return {app, [o, files, merge] { return merge->parsed() ? run_merge(*files, *o) : run_sim(*o); }};
}

}  // namespace rhap::cli
