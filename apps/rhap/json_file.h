#pragma once
// JSON files that commands hand to each other (shards, sweep parts). Writing goes to a temporary
// file beside the target and renames it into place, so a killed job never leaves a half-written
// part that a merge would read.
#include <nlohmann/json.hpp>
#include <string>

namespace rhap::cli {

// Throws rhap::Error naming the path: cannot open, or not JSON (with the parser's message).
nlohmann::json read_json_file(const std::string& path);
// Throws rhap::Error naming the path when it cannot be written (the target is left as it was).
void write_json_file(const std::string& path, const nlohmann::json& j, int indent = 1);

}  // namespace rhap::cli
