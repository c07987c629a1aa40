#pragma once
// One set of names for a simulated run's metrics (sim/episode.h), shared by `rhap sim --json`
// (per-run rows and the per-method aggregates), its table and the HTML replay.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/sim/episode.h"

namespace rhap::cli {

// A run's metrics; timing fields (wall clock, not reproducible) only when with_timing.
nlohmann::json run_metrics_json(const sim::EpisodeMetrics& m, bool with_timing);

// The aggregate of runs of one (scenario, method, sensing): counts summed, medians and extremes
// over runs, timing fields apart.
struct RunSummary {
  std::string scenario, method, sensing;
  std::vector<sim::EpisodeMetrics> runs;
  nlohmann::json json(bool with_timing) const;
};

}  // namespace rhap::cli
