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
