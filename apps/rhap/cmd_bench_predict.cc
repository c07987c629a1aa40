// rhap bench predict [--json] [--quick]: per-person latency of the GP predictor vs CVM and Sof.
#include <iostream>

#include "commands.h"
#include "print_report.h"
#include "suites/predict_suite.h"

namespace rhap::cli {

Command add_bench_predict(CLI::App& root) {
  CLI::App* bench = root.get_subcommand("bench");
  auto o = std::make_shared<bench::PredictBenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* app = bench->add_subcommand(
      "predict", "Per-person latency of the GP predictor vs CVM and social forces (one core)");
  app->add_flag("--json", *json, "print the results as JSON on stdout");
  app->add_flag("--quick", o->quick, "60 problems only");
  return {app, [o, json] {
            o->progress = [](const std::string& w) { std::cerr << "bench: " << w << "\n"; };
            const bench::PredictBenchReport r = bench::run_predict_bench(*o);
            return print_report(r, *json);
          }};
}

}  // namespace rhap::cli
