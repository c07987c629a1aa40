#pragma once
// A simulated run (episode.h) as JSON and back, exactly: every metric (timing included) and every
// recorded frame, numbers with 17 significant digits, NaN and ±∞ as the strings "nan", "inf",
// "-inf". What `rhap sim --shard … --out` writes per run, so that merged shards give the table,
// JSON and replay of the single run. The per-run cycle times (benchmarks only) are left out.
#include <nlohmann/json.hpp>
#include <string>

#include "rhap/sim/episode.h"

namespace rhap::sim {

nlohmann::json episode_to_json(const EpisodeResult& run);
// Throws rhap::Error naming `where` and the key for a missing key or a value of the wrong kind.
EpisodeResult episode_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace rhap::sim
