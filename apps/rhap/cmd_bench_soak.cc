// rhap bench soak [--minutes M] [--people N] [--seed S] [--scenario NAME|FILE] [--sensing rgbd]
// [--json]: the closed loop for M simulated minutes (sim/soak.h) — resident memory at the start,
// the middle and the end, cycle time per simulated minute, and counts of NaN, exceptions, stops.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rhap/core/error.h"
#include "rhap/core/memory_budget.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/experiment.h"
#include "rhap/sim/scenario_bounds.h"
#include "rhap/sim/soak.h"

namespace rhap::cli {
namespace {

struct SoakOptions {
  double minutes = 2.0;
  int people = 6;
  uint64_t seed = 1;
  std::string scenario = "change_of_places";
  std::string sensing = "rgbd";
  std::string method = "rhap";
  bool json = false;
};

double mib(uint64_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

// Least-squares slope of y over x (0 for fewer than two points).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return 0.0;
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0.0;
}

int run_bench_soak(const SoakOptions& o) {
  check(std::isfinite(o.minutes) && o.minutes > 0 && o.minutes <= 1440, "--minutes",
        "is " + format_number(o.minutes) + "; it must lie in (0, 1440] simulated minutes");
  check(o.people >= 0 && o.people <= 8, "--people",
        "is " + std::to_string(o.people) + "; it must lie in [0, 8] (one start goal each)");
  sim::SoakParams p;
  p.minutes = o.minutes;
  p.people = o.people;
  p.seed = o.seed;
  p.mode = pipeline::parse_prediction_mode(o.method);
  sim::EpisodeParams ep;
  ep.sensing = sim::parse_sensing(o.sensing);
  const io::Scenario sc = io::read_scenario(sim::find_scenario(o.scenario, sim::scenario_dirs()));
  sim::check_scenario_bounds(sc, ep.sensing == sim::Sensing::kRgbd);
  std::cerr << "rhap bench soak: " << o.minutes << " simulated min of " << sc.name << ", "
            << o.people << " people, " << o.sensing << " sensing, " << o.method
            << " (about 0.5 to 1 min of wall time per simulated minute on one core)\n";
  const sim::SoakReport r = sim::run_soak(sc, p, ep, [&](const sim::SoakMinute& m) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "rhap bench soak: minute %d / %.0f: %d cycles, median %.1f ms, p99 %.1f ms, "
                  "max %.1f ms, RSS %.1f MiB, NaN %d, exceptions %d, stops %d\n",
                  m.minute, std::ceil(o.minutes), m.cycles, m.cycle_median_ms, m.cycle_p99_ms,
                  m.cycle_max_ms, mib(m.rss_bytes), m.nan, m.exceptions, m.stops);
    std::cerr << line;
  });
  // Memory after the first minute (the maps, fields and caches are built by then) to the end,
  // and the trend of the per-minute p99 over the full minutes after the first.
  const uint64_t rss_first = r.minutes.empty() ? r.rss_start_bytes : r.minutes.front().rss_bytes;
  const double growth =
      rss_first > 0 ? (static_cast<double>(r.rss_end_bytes) - rss_first) / rss_first : 0.0;
  std::vector<double> xs, p99s;
  for (const sim::SoakMinute& m : r.minutes)
    if (m.minute > 1 && m.simulated_s + 1e-6 >= 60.0 * m.minute) {
      xs.push_back(m.minute);
      p99s.push_back(m.cycle_p99_ms);
    }
  const double p99_slope = slope(xs, p99s);
  nlohmann::json minutes = nlohmann::json::array();
  for (const sim::SoakMinute& m : r.minutes)
    minutes.push_back({{"minute", m.minute},
                       {"simulated_s", m.simulated_s},
                       {"cycles", m.cycles},
                       {"cycle_median_ms", m.cycle_median_ms},
                       {"cycle_p99_ms", m.cycle_p99_ms},
                       {"cycle_max_ms", m.cycle_max_ms},
                       {"frame_median_ms", m.frame_median_ms},
                       {"rss_bytes", m.rss_bytes},
                       {"nan", m.nan},
                       {"exceptions", m.exceptions},
                       {"stops", m.stops},
                       {"robot_arrivals", m.robot_arrivals},
                       {"person_arrivals", m.person_arrivals}});
  const nlohmann::json j = {{"scenario", sc.name},
                            {"minutes", o.minutes},
                            {"people", o.people},
                            {"seed", o.seed},
                            {"sensing", o.sensing},
                            {"method", o.method},
                            {"simulated_s", r.simulated_s},
                            {"wall_s", r.wall_s},
                            {"rss_start_bytes", r.rss_start_bytes},
                            {"rss_middle_bytes", r.rss_middle_bytes},
                            {"rss_end_bytes", r.rss_end_bytes},
                            {"rss_growth_after_first_minute", growth},
                            {"cycle_p99_slope_ms_per_minute", p99_slope},
                            {"cycles", r.cycles},
                            {"camera_frames", r.camera_frames},
                            {"nan", r.nan},
                            {"exceptions", r.exceptions},
                            {"stops", r.stops},
                            {"robot_arrivals", r.robot_arrivals},
                            {"person_arrivals", r.person_arrivals},
                            {"collisions", r.collisions},
                            {"per_minute", minutes}};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("soak: %.1f simulated min of %s in %.0f s, %d people, %s sensing\n",
              r.simulated_s / 60.0, sc.name.c_str(), r.wall_s, o.people, o.sensing.c_str());
  std::printf(
      "  resident memory: start %.1f MiB, after minute 1 %.1f MiB, middle %.1f MiB, end "
      "%.1f MiB (%+.2f %% after the first minute)\n",
      mib(r.rss_start_bytes), mib(rss_first), mib(r.rss_middle_bytes), mib(r.rss_end_bytes),
      100.0 * growth);
  std::printf(
      "  %d cycles, %d camera frames; NaN %d, exceptions %d, planner stops %d; robot "
      "arrivals %d, person arrivals %d, collisions %d\n",
      r.cycles, r.camera_frames, r.nan, r.exceptions, r.stops, r.robot_arrivals, r.person_arrivals,
      r.collisions);
  std::printf("  %6s  %6s  %9s  %9s  %9s  %9s\n", "minute", "cycles", "median ms", "p99 ms",
              "max ms", "RSS MiB");
  for (const sim::SoakMinute& m : r.minutes)
    std::printf("  %6d  %6d  %9.2f  %9.2f  %9.2f  %9.1f\n", m.minute, m.cycles, m.cycle_median_ms,
                m.cycle_p99_ms, m.cycle_max_ms, mib(m.rss_bytes));
  std::printf("  p99 trend over the full minutes after the first: %+.3f ms per minute\n",
              p99_slope);
  return 0;
}

}  // namespace

Command add_bench_soak(CLI::App& root) {
  CLI::App* bench = root.get_subcommand("bench");
  auto o = std::make_shared<SoakOptions>();
  CLI::App* app = bench->add_subcommand(
      "soak",
      "The whole closed loop (rendered RGB-D frames, perception, prediction, composite fields, "
      "re-planning) for M simulated minutes with people walking goal to goal: memory and cycle "
      "time per minute, NaN, exceptions and planner stops");
  app->add_option("--minutes", o->minutes, "simulated minutes")->capture_default_str();
  app->add_option("--people", o->people, "people walking goal to goal (at most 8)")
      ->capture_default_str();
  app->add_option("--seed", o->seed, "random seed")->capture_default_str();
  app->add_option("--scenario", o->scenario,
                  "the hall, the robot's start and goal (it shuttles between them): a name or a "
                  "file, as for rhap sim")
      ->capture_default_str();
  app->add_option("--sensing", o->sensing, "rgbd (rendered frames) or oracle")
      ->capture_default_str();
  app->add_option("--method", o->method, "prediction: rhap, cvm, none or true-future")
      ->capture_default_str();
  app->add_flag("--json", o->json, "print the report as JSON");
  return {app, [o] { return run_bench_soak(*o); }};
}

}  // namespace rhap::cli
