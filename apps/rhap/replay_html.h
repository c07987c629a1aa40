#pragma once
// The one-file HTML replay of simulated runs (viewer/replay.html with the runs embedded as JSON).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/io/scenario.h"
#include "rhap/sim/episode.h"

namespace rhap::cli {

// Writes `path`; throws rhap::Error when it cannot.
void write_replay_html(const std::string& path, const std::vector<io::Scenario>& scenarios,
                       const std::vector<sim::EpisodeResult>& runs, const nlohmann::json& summary);

// The replay data alone (what the HTML embeds).
nlohmann::json replay_json(const std::vector<io::Scenario>& scenarios,
                           const std::vector<sim::EpisodeResult>& runs,
                           const nlohmann::json& summary);

}  // namespace rhap::cli
