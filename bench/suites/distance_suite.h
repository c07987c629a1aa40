#pragma once
// The distance benchmark behind `rhap bench distance`: on the same seeded scenes, rhap's EDT vs
// the straightforward baseline (bench/baselines/edt_baseline.h) and OpenCV's precise transform
// (2-D), and predicted composite fields (lazy, materialised) vs recomputing the field with the
// people voxelised (the paper's baseline), with a memcpy of the same bytes as the bandwidth peer.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rhap::bench {

struct DistanceBenchOptions {
  bool quick = false;    // small sizes only (seconds instead of minutes)
  int threads = 0;       // threads for the parallel runs; 0 = all available
  double budget_ms = 0;  // time budget per measured case (at least 3 repetitions);
                         // 0 = kDefaultBudgetMs, or kQuickBudgetMs with quick
  std::string only;      // run one group only: "edt3d", "edt2d" or "composite" ("" = all)
  std::function<void(const std::string&)> progress;  // called before each case (stderr)
};

inline constexpr double kDefaultBudgetMs = 800.0;
inline constexpr double kQuickBudgetMs = 100.0;  // --quick: the same rows in about 10 s

struct BenchRow {
  std::string group;   // "edt3d", "edt2d", "composite", "query"
  std::string scene;   // e.g. "random5 256x256x256"
  std::string method;  // e.g. "rhap", "baseline", "opencv", "materialised x20"
  int threads = 1;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  int reps = 0;
  double mvox_per_s = 0.0;  // voxels processed per second / 1e6 (0 when not meaningful)
  double gb_per_s = 0.0;    // bytes written per second / 1e9 (composites), 0 otherwise
  std::string reference;    // the method `speedup` compares against ("" for the reference)
  double speedup = 1.0;     // reference median / this median
};

struct BenchTarget {
  std::string what;
  double measured = 0.0;
  double required = 0.0;
  bool at_most = false;  // met when measured <= required (else measured >= required)
  bool met = false;

  static BenchTarget make(std::string what, double measured, double required, bool at_most) {
    return {std::move(what), measured, required, at_most,
            at_most ? measured <= required : measured >= required};
  }
};

struct DistanceBenchReport {
  std::vector<BenchRow> rows;
  std::vector<BenchTarget> targets;
  int threads = 1;
  bool quick = false;
  double budget_ms = 0.0;  // the budget per case that was used
};

DistanceBenchReport run_distance_bench(const DistanceBenchOptions& options);

std::string format_table(const DistanceBenchReport& report);
nlohmann::json to_json(const DistanceBenchReport& report);

}  // namespace rhap::bench
