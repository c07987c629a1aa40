#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "rhap/core/timer.h"

namespace rhap {
namespace {

TEST(Core, QuantileInterpolatesOrderStatistics) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 2, 3}), 2.5);
  EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.99), 9.9);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(Core, TimingsKeepStageOrderAndAccumulate) {
  Timings t;
  EXPECT_EQ(t.total_ms(), 0.0);
  EXPECT_EQ(t.brief(), "total 0 ms");
  t.add("solve", 2.0);
  t.add("check", 0.5);
  t.add("solve", 1.0);  // a stage that runs twice accumulates, keeping its place
  ASSERT_EQ(t.stages().size(), 2u);
  EXPECT_EQ(t.stages()[0].first, "solve");
  EXPECT_DOUBLE_EQ(t.ms("solve"), 3.0);
  EXPECT_EQ(t.ms("build"), 0.0);  // never ran
  EXPECT_FALSE(t.has("build"));
  EXPECT_DOUBLE_EQ(t.total_ms(), 3.5);  // no total set: the sum
  t.set_total_ms(4.0);                  // measured around the whole work
  EXPECT_DOUBLE_EQ(t.total_ms(), 4.0);
  EXPECT_EQ(t.brief(), "solve 3 ms, check 0.5 ms; total 4 ms");
  Timings outer;
  outer.add_all(t, "plan.");
  EXPECT_DOUBLE_EQ(outer.ms("plan.check"), 0.5);
  EXPECT_DOUBLE_EQ(outer.total_ms(), 3.5);  // stages only, not the inner total
  {
    StageTimer timer(&outer, "scoped");
    EXPECT_GE(timer.stop(), 0.0);
    EXPECT_EQ(timer.stop(), 0.0);  // once
  }
  EXPECT_TRUE(outer.has("scoped"));
}

TEST(Core, RngRepeatsForASeed) {
  Rng a(42), b(42), c(43);
  const double x = a.uniform();
  EXPECT_EQ(x, b.uniform());
  EXPECT_NE(x, c.uniform());
}

TEST(Core, MemoryLimitRefusesBeforeAllocating) {
  const uint64_t old = memory_limit_bytes();
  set_memory_limit_bytes(1000);
  EXPECT_NO_THROW(check_allocation(250, 4, "small"));
  try {
    check_allocation(251, 4, "big grid");
    FAIL() << "expected rhap::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("big grid"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("memory limit"), std::string::npos);
  }
  EXPECT_THROW(check_allocation(~0ull, 16, "overflow"), Error);
  set_memory_limit_bytes(old);
}

TEST(Core, ScopedThreadsRestores) {
  const int before = num_threads();
  {
    ScopedThreads t(1);
    EXPECT_EQ(num_threads(), 1);
  }
  EXPECT_EQ(num_threads(), before);
  EXPECT_THROW(set_num_threads(0), Error);
}

}  // namespace
}  // namespace rhap
