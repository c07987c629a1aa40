#include "rhap/core/memory_budget.h"

#include <gtest/gtest.h>

#include "rhap/core/memory_limit.h"
#include "support/error_text.h"

namespace rhap {
namespace {

// Restores the process-wide limit after a test.
struct LimitGuard {
  uint64_t old = memory_limit_bytes();
  ~LimitGuard() { set_memory_limit_bytes(old); }
};

TEST(MemoryBudget, SumsThePartsAndChecksTheTotal) {
  LimitGuard guard;
  set_memory_limit_bytes(1000);
  MemoryBudget b("scene.yaml: planning");
  b.add("occupancy", 400, 1).add("field", 100, 4);
  EXPECT_EQ(b.total_bytes(), 800u);
  EXPECT_NO_THROW(b.check());
  // Each part alone fits the limit; together they do not.
  b.add("copy", 100, 4);
  EXPECT_EQ(b.total_bytes(), 1200u);
  const std::string msg = test::error_of([&] { b.check(); });
  EXPECT_NE(msg.find("scene.yaml: planning: needs 1.2 KiB at once"), std::string::npos) << msg;
  EXPECT_NE(msg.find("occupancy 400 B, field 400 B, copy 400 B"), std::string::npos) << msg;
  EXPECT_NE(msg.find("more than the memory limit of 1000 B"), std::string::npos) << msg;
}

TEST(MemoryBudget, CopiesAndOverflowCount) {
  LimitGuard guard;
  set_memory_limit_bytes(8ull << 30);
  MemoryBudget b("runs");
  b.add("occupancy", 1ull << 30, 1, 4);  // four jobs of 1 GiB
  EXPECT_EQ(b.total_bytes(), 4ull << 30);
  EXPECT_NO_THROW(b.check());
  b.add("field", 1ull << 62, 8);  // overflows: saturates, refused
  EXPECT_ERROR_HAS(b.check(), "more than 2^64 bytes");
}

// The 80000 x 80000 scene: its occupancy (6.4e9 B) fits the default 8 GiB per allocation, but the
// occupancy and its distance field together do not.
TEST(MemoryBudget, AWideSceneIsRefusedInTotal) {
  LimitGuard guard;
  set_memory_limit_bytes(kDefaultMemoryLimitBytes);
  const uint64_t cells = 80000ull * 80000ull;
  EXPECT_NO_THROW(check_allocation(cells, 1, "occupancy"));
  MemoryBudget b("wide.yaml");
  b.add("occupancy", cells, 1).add("signed distance field", cells, 4);
  EXPECT_ERROR_HAS(b.check(), "wide.yaml: needs 29.8 GiB at once");
}

TEST(MemoryBudget, FormatsBytes) {
  EXPECT_EQ(format_bytes(900), "900 B");
  EXPECT_EQ(format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(format_bytes(3ull << 20), "3.0 MiB");
  EXPECT_EQ(format_bytes(8ull << 30), "8.0 GiB");
}

}  // namespace
}  // namespace rhap
