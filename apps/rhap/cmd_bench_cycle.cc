// rhap bench cycle [--seeds N] [--json]: the closed loop's whole cycle (prediction + composite +
// keep test + re-plan) timed over every cycle of the five simulated experiments, with one re-plan
// candidate (the release's policy) and with K candidates on T threads, in the same process.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/episode.h"
#include "rhap/sim/experiment.h"

namespace rhap::cli {
namespace {

struct CycleBenchOptions {
  int seeds = 2;
  int candidates = 4;
  int threads = 2;
  bool json = false;
  std::string scenario_dir;  // empty: sim::scenario_dirs()
};

int run_bench_cycle(const CycleBenchOptions& o) {
  check(o.seeds >= 1, "--seeds", "must be >= 1");
  check(o.candidates >= 1, "--candidates", "must be >= 1");
  check(o.threads >= 1, "--threads", "must be >= 1");
  const std::vector<std::string>& names = sim::paper_scenarios();
  const std::vector<std::string> dirs =
      o.scenario_dir.empty() ? sim::scenario_dirs() : std::vector<std::string>{o.scenario_dir};
  struct Variant {
    std::string name;
    int candidates, threads;
  };
  const std::vector<Variant> variants = {
      {"K=1", 1, 1},
      {"K=" + std::to_string(o.candidates) + ", " + std::to_string(o.threads) + " threads",
       o.candidates, o.threads}};
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::vector<double>> all(variants.size());
  ScopedThreads one(1);
  for (const std::string& name : names) {
    const io::Scenario sc = io::read_scenario(sim::find_scenario(name, dirs));
    for (size_t v = 0; v < variants.size(); ++v) {
      std::vector<double> ms;
      for (int seed = 0; seed < o.seeds; ++seed) {
        sim::EpisodeParams ep;
        ep.candidates = variants[v].candidates;
        ep.candidate_threads = variants[v].threads;
        std::cerr << "bench cycle: " << name << ", " << variants[v].name << ", seed " << seed
                  << "\n";
        const sim::EpisodeResult r =
            sim::run_episode(sc, pipeline::PredictionMode::kRhap, seed, ep);
        ms.insert(ms.end(), r.cycle_ms.begin(), r.cycle_ms.end());
      }
      all[v].insert(all[v].end(), ms.begin(), ms.end());
      rows.push_back({{"scenario", name},
                      {"variant", variants[v].name},
                      {"cycles", ms.size()},
                      {"median_ms", median(ms)},
                      {"p99_ms", quantile(ms, 0.99)},
                      {"max_ms", *std::max_element(ms.begin(), ms.end())}});
    }
  }
  for (size_t v = 0; v < variants.size(); ++v)
    rows.push_back({{"scenario", "all"},
                    {"variant", variants[v].name},
                    {"cycles", all[v].size()},
                    {"median_ms", median(all[v])},
                    {"p99_ms", quantile(all[v], 0.99)},
                    {"max_ms", *std::max_element(all[v].begin(), all[v].end())}});
  const double ratio_median = median(all[1]) / median(all[0]);
  const double ratio_p99 = quantile(all[1], 0.99) / quantile(all[0], 0.99);
  if (o.json) {
    std::cout << nlohmann::json{{"rows", rows},
                                {"seeds", o.seeds},
                                {"ratio_median", ratio_median},
                                {"ratio_p99", ratio_p99}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("%-26s  %-20s  %7s  %9s  %9s  %9s\n", "scenario", "re-plan", "cycles", "median ms",
              "p99 ms", "max ms");
  for (const auto& r : rows)
    std::printf("%-26s  %-20s  %7d  %9.2f  %9.2f  %9.2f\n",
                r["scenario"].get<std::string>().c_str(), r["variant"].get<std::string>().c_str(),
                r["cycles"].get<int>(), r["median_ms"].get<double>(), r["p99_ms"].get<double>(),
                r["max_ms"].get<double>());
  std::printf("ratio %s / K=1 (same run): median %.2f×, p99 %.2f×\n", variants[1].name.c_str(),
              ratio_median, ratio_p99);
  return 0;
}

}  // namespace

Command add_bench_cycle(CLI::App& root) {
  CLI::App* bench = root.get_subcommand("bench");
  auto o = std::make_shared<CycleBenchOptions>();
  CLI::App* app = bench->add_subcommand(
      "cycle",
      "The closed loop's whole cycle (prediction + composite + keep test + re-plan) over every "
      "cycle of the five experiments: one candidate vs K candidates on T threads");
  app->add_option("--seeds", o->seeds, "runs per scenario and variant")->capture_default_str();
  app->add_option("--candidates", o->candidates, "K")->capture_default_str();
  app->add_option("--threads", o->threads, "threads for the K candidates")->capture_default_str();
  app->add_option("--scenarios-dir", o->scenario_dir,
                  "where the scenarios are (default: as rhap sim looks them up)");
  app->add_flag("--json", o->json, "print JSON");
  return {app, [o] { return run_bench_cycle(*o); }};
}

}  // namespace rhap::cli
