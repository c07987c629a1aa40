#pragma once
// One set of names for a simulated run's metrics (episode.h), shared by experiments' JSON
// (per-run rows and the per-method aggregates), their table and the HTML replay.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/sim/episode.h"

namespace rhap::sim {

// A run's metrics; timing fields (wall clock, not reproducible) only when with_timing.
nlohmann::json run_metrics_json(const EpisodeMetrics& m, bool with_timing);

// The aggregate of runs of one (scenario, method, sensing): counts summed, medians and extremes
// over runs, timing fields apart; with rgbd sensing also the camera frames, the share of visible
// people reported, perception and map-update medians and the static map's worst voxel counts.
struct RunSummary {
  std::string scenario, method, sensing;
  std::vector<EpisodeMetrics> runs;
  nlohmann::json json(bool with_timing) const;
};

}  // namespace rhap::sim
