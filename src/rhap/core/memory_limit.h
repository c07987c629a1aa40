#pragma once
// A process-wide ceiling on single allocations of grids and arrays, checked *before* allocating so
// a typo in a map size gives a clear error instead of an out-of-memory kill. Default 8 GiB.
#include <cstdint>
#include <string>

namespace rhap {

constexpr uint64_t kDefaultMemoryLimitBytes = 8ull << 30;

uint64_t memory_limit_bytes();
void set_memory_limit_bytes(uint64_t bytes);

// Throws rhap::Error naming `what` when `count * element_bytes` overflows or exceeds the limit.
void check_allocation(uint64_t count, uint64_t element_bytes, const std::string& what);

}  // namespace rhap
