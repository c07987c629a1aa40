#pragma once
// The memory a piece of work will hold at once, summed before any of it is allocated, so the
// process-wide limit (core/memory_limit.h) holds for the total and not only for each allocation:
// a scene whose occupancy grid alone fits under the limit, but whose grid plus its distance
// fields do not, is refused with one message instead of running out of memory half-way.
//
//   MemoryBudget b("scene.yaml: planning on a grid of 80000x80000x1 voxels");
//   b.add("occupancy", cells, 1).add("signed distance field", cells, sizeof(float));
//   b.check();  // rhap::Error: needs … bytes in all (occupancy …, signed distance field …) …
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rhap {

class MemoryBudget {
 public:
  explicit MemoryBudget(std::string what) : what_(std::move(what)) {}
  // `count` elements of `element_bytes` each, held at the same time as the other parts;
  // `times` copies of it (e.g. one per parallel job). Overflow saturates (and fails check()).
  MemoryBudget& add(const std::string& part, uint64_t count, uint64_t element_bytes,
                    uint64_t times = 1);
  uint64_t total_bytes() const { return total_; }
  // rhap::Error naming what, each part with its bytes, the total and the limit, when the total
  // exceeds memory_limit_bytes().
  void check() const;

 private:
  std::string what_;
  std::vector<std::pair<std::string, uint64_t>> parts_;  // (part, bytes)
  uint64_t total_ = 0;
};

// "12.3 GiB", "512 MiB", "900 B": a byte count for messages.
std::string format_bytes(uint64_t bytes);

}  // namespace rhap
