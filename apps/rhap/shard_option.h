#pragma once
// The --shard k/N option of commands whose work splits into N interleaved parts.
#include <string>
#include <utility>

namespace rhap::cli {

// "k/N" → (k, N) with 0 <= k < N; throws rhap::Error naming --shard otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace rhap::cli
