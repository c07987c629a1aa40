// rhap bench distance [--json] [--quick] [--threads N]: benchmarks against peers in one run.
#include <iostream>

#include "commands.h"
#include "print_report.h"
#include "suites/distance_suite.h"
#include "suites/plan_suite.h"

namespace rhap::cli {

Command add_bench(CLI::App& root) {
  CLI::App* app =
      root.add_subcommand("bench", "Benchmarks that run rhap and its peers in one process");
  app->require_subcommand(1);
  auto o = std::make_shared<bench::DistanceBenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* dist = app->add_subcommand(
      "distance", "EDT vs a plain baseline and OpenCV; composite fields vs full recomputes");
  dist->add_flag("--json", *json, "print the results as JSON on stdout");
  dist->add_flag("--quick", o->quick,
                 "small sizes, 100 ms per case: the same rows and peer ratios in about 10 s");
  dist->add_option("--threads", o->threads, "threads for the parallel rows (0 = all)")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  dist->add_option("--only", o->only, "run one group: edt3d, edt2d or composite");
  dist->add_option("--budget-ms", o->budget_ms,
                   "time spent per case (>= 3 repetitions; default 800, 100 with --quick)")
      ->check(CLI::PositiveNumber);
  auto po = std::make_shared<bench::PlanBenchOptions>();
  po->scenes_dir = std::string(RHAP_SOURCE_DIR) + "/examples/scenes";
  CLI::App* plan = app->add_subcommand(
      "plan", "GPMP2 solves with rhap's LM and with Ceres on identical problems (one core)");
  plan->add_flag("--json", *json, "print the results as JSON on stdout");
  plan->add_flag("--quick", po->quick, "N = 20 only");
  plan->add_option("--scenes", po->scenes_dir, "folder with the example scenes")
      ->capture_default_str();
  plan->add_option("--budget-ms", po->budget_ms, "time per case (>= 5 repetitions)")
      ->default_val(500.0)
      ->check(CLI::PositiveNumber);
  return {app, [o, po, json, plan] {
            if (plan->parsed()) {
              po->progress = [](const std::string& w) { std::cerr << "bench: " << w << "\n"; };
              const auto rows = bench::run_plan_bench(*po);
              return print_report(rows, *json);
            }
            std::cerr << (o->quick ? "bench distance --quick: 64^3 / 256^2 / 96x96x32 grids, "
                                     "about 10 s"
                                   : "bench distance: 256^3 / 2048^2 / 256x256x32 grids, a few "
                                     "minutes; --quick for a 10 s run")
                      << "\n";
            o->progress = [](const std::string& what) { std::cerr << "bench: " << what << "\n"; };
            const bench::DistanceBenchReport report = bench::run_distance_bench(*o);
            return print_report(report, *json);
          }};
}

}  // namespace rhap::cli
