#pragma once
// Shards of an experiment as files, and their exact merge. `rhap sim --shard k/N --out PART.json`
// writes, beside its runs (episode_json.h), the experiment's fingerprint: everything its results
// depend on (the parameter tree without the thread count, the config sections, each scenario's
// file with a hash of its bytes). Merging checks that every part has the same fingerprint and
// that shards 0 … N−1 are each there once, then aggregates the runs in the grid's order: the
// same rows, runs and replay as one process running the whole grid.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/sim/experiment.h"

namespace rhap::sim {

// The fingerprint of `params` (its scenarios' files are read for their hashes).
nlohmann::json experiment_fingerprint(const ExperimentParams& params);
// {"format": "rhap-sim-shard", "version": 1, "shard": [k, N], "tasks", "experiment", "runs"}.
nlohmann::json shard_to_json(const ExperimentShard& shard, const ExperimentParams& params);

struct MergedExperiment {
  ExperimentParams params;  // from the fingerprint; scenarios only after load_scenarios()
  ExperimentResult result;
  nlohmann::json fingerprint;
};
// `parts[i]` came from the file `names[i]` (for messages). Throws rhap::Error naming the file:
// not a shard, a different experiment (and the first key that differs), a shard missing, given
// twice or of a different count, a run outside its shard.
MergedExperiment merge_shards(const std::vector<nlohmann::json>& parts,
                              const std::vector<std::string>& names);
// Reads the merged experiment's scenario files (for the replay), refusing one whose bytes are no
// longer those the shards ran.
void load_scenarios(MergedExperiment* merged);

// Parameter trees (core/params.h) as JSON objects of strings and objects, and back.
nlohmann::json param_tree_json(const ParamTree& tree);
ParamTree param_tree_from_json(const nlohmann::json& j, const std::string& where);

// FNV-1a (64 bit) of a file's bytes, as 16 hex digits. Throws rhap::Error when unreadable.
std::string file_hash(const std::string& path);

}  // namespace rhap::sim
