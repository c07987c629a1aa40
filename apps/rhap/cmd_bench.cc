// rhap bench distance [--json] [--quick] [--threads N]: benchmarks against peers in one run.
#include <iostream>

#include "commands.h"
#include "suites/distance_suite.h"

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
  dist->add_flag("--quick", o->quick, "small sizes only (a smoke run, seconds)");
  dist->add_option("--threads", o->threads, "threads for the parallel rows (0 = all)")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  dist->add_option("--only", o->only, "run one group: edt3d, edt2d or composite");
  dist->add_option("--budget-ms", o->budget_ms, "time spent per case (>= 3 repetitions)")
      ->default_val(800.0)
      ->check(CLI::PositiveNumber);
  return {app, [o, json] {
            o->progress = [](const std::string& what) { std::cerr << "bench: " << what << "\n"; };
            const bench::DistanceBenchReport report = bench::run_distance_bench(*o);
            if (*json) {
              std::cout << bench::to_json(report).dump(2) << "\n";
            } else {
              std::cout << bench::format_table(report);
            }
            return 0;
          }};
}

}  // namespace rhap::cli
