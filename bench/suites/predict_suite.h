#pragma once
// The prediction benchmark behind `rhap bench predict`: per-person latency of the predictors for
// 8 s horizons on the same problems — windows of a generated Oxford-IHM-like recording in the
// built-in arena (sim/walker_dataset.h), with its goals and map — one core. The GP predictor
// (the paper's method) is compared with CVM and the Helbing social-force model in the same run.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rhap::bench {

struct PredictBenchOptions {
  bool quick = false;      // fewer problems (a smoke run)
  double minutes = 4.0;    // length of the generated recording
  double horizon_s = 8.0;  // prediction horizon
  int max_problems = 400;  // problems timed (quick: 60)
  std::function<void(const std::string&)> progress;
};

struct PredictBenchRow {
  std::string method;
  int people = 0;          // per-person predictions timed
  double median_ms = 0.0;  // per person
  double p99_ms = 0.0;
  double mean_iterations = 0.0;  // LM iterations per person, all hypotheses (GP predictor only)
  double ratio_vs_cvm = 0.0;     // median / CVM's median (same run)
};

struct PredictBenchReport {
  std::vector<PredictBenchRow> rows;
  double target_median_ms = 1.0;     // rhap-k1: ≤ 1 ms median per person
  double target_k3_median_ms = 3.0;  // rhap-k3: ≤ 3 ms
  bool target_met = false;
};

PredictBenchReport run_predict_bench(const PredictBenchOptions& options);
nlohmann::json to_json(const PredictBenchReport& report);
std::string format_table(const PredictBenchReport& report);

}  // namespace rhap::bench
