#include "rhap/core/memory_budget.h"

#include <cstdio>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"

namespace rhap {

namespace {

constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();

uint64_t saturating_mul(uint64_t a, uint64_t b) { return a != 0 && b > kMax / a ? kMax : a * b; }
uint64_t saturating_add(uint64_t a, uint64_t b) { return b > kMax - a ? kMax : a + b; }

}  // namespace

MemoryBudget& MemoryBudget::add(const std::string& part, uint64_t count, uint64_t element_bytes,
                                uint64_t times) {
  const uint64_t bytes = saturating_mul(saturating_mul(count, element_bytes), times);
  parts_.emplace_back(part, bytes);
  total_ = saturating_add(total_, bytes);
  return *this;
}

void MemoryBudget::check() const {
  const uint64_t limit = memory_limit_bytes();
  if (total_ <= limit) return;
  std::string parts;
  for (const auto& [part, bytes] : parts_) {
    if (!parts.empty()) parts += ", ";
    parts +=
        part + " " + (bytes == kMax ? std::string("more than 2^64 bytes") : format_bytes(bytes));
  }
  throw Error(what_ + ": needs " +
              (total_ == kMax ? std::string("more than 2^64 bytes") : format_bytes(total_)) +
              " at once (" + parts + "), more than the memory limit of " + format_bytes(limit) +
              "; use fewer or larger voxels (or raise the limit: --max-memory-gib)");
}

std::string format_bytes(uint64_t bytes) {
  char buf[64];
  const double b = static_cast<double>(bytes);
  if (bytes >= (1ull << 30)) {
    std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1ull << 30));
  } else if (bytes >= (1ull << 20)) {
    std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1ull << 20));
  } else if (bytes >= (1ull << 10)) {
    std::snprintf(buf, sizeof buf, "%.1f KiB", b / (1ull << 10));
  } else {
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  }
  return buf;
}

}  // namespace rhap
