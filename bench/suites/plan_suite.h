#pragma once
// The planning benchmark behind `rhap bench plan`: GPMP2 solves on the example scenes with rhap's
// Levenberg–Marquardt and with Ceres (LM, sparse normal Cholesky) on the identical factor graph and
// initial values, in the same run: point2d_boxes (20/50/100 states, check_inter 5 and 0) and
// hsr_table_reach (20/40/80/160 states, 22 spheres, 256x256x32 field; static, and time-indexed
// with a walking person composited lazily), the latter at the scene's duration and at the released
// code's T = (N − 1)·0.5 s. Each row gives the duration the velocity limits need at least
// (planning::minimum_duration_s; shorter rows are flagged), the dense check's share and the
// thread CPU time beside the wall time. Iterations are outer LM iterations (linearisations; the
// damping trials of one iteration are not counted), GTSAM's unit.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rhap::bench {

struct PlanBenchOptions {
  bool quick = false;      // fewer sizes
  double budget_ms = 500;  // time per case (at least 5 repetitions)
  std::string scenes_dir;  // folder with point2d_boxes.yaml and hsr_table_reach.yaml
  std::function<void(const std::string&)> progress;
};

struct PlanBenchRow {
  std::string problem;  // e.g. "hsr_table_reach static"
  int states = 0;
  std::string settings;              // e.g. "original_release", "check_inter 5"
  double duration_s = 0;             // T of the request
  double min_duration_s = 0;         // the velocity limits' lower bound on T
  bool too_short = false;            // T < min_duration_s: no plan can respect the limits
  double rhap_ms = 0, ceres_ms = 0;  // rhap: plan() = build + solve + dense check
  double rhap_solve_ms = 0;          // median of build + solve alone (what Ceres' column times)
  double rhap_check_ms = 0;          // median of the dense check
  double rhap_cpu_ms = 0;            // median thread CPU time of plan() (compare across machines)
  int rhap_iterations = 0, ceres_iterations = 0;
  double rhap_cost = 0, ceres_cost = 0;
  bool collision_free = false;  // the dense check found no collision (velocities aside)
  std::string status;           // the planner's verdict (planner.h PlanStatus)
  double max_velocity_ratio = 0;
  double speedup_vs_ceres = 0;
};

std::vector<PlanBenchRow> run_plan_bench(const PlanBenchOptions& options);
std::string format_table(const std::vector<PlanBenchRow>& rows);
nlohmann::json to_json(const std::vector<PlanBenchRow>& rows);

}  // namespace rhap::bench
