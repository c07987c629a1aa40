#include "rhap/prediction/speed_prior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

TEST(SpeedPrior, TheObservationTakesOverAsTheHistoryGrows) {
  const SpeedPriorParams p;                                  // 1.3 m/s, full from 1.6 s
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(0.5, 0.0, p), 1.3);  // no history: the prior
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(0.5, 0.8, p), 0.5 * 1.3 + 0.5 * 0.5);  // halfway
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(0.5, 1.6, p), 0.5);  // full history: observed
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(0.5, 3.2, p), 0.5);
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(1.8, 0.0, p), 1.8);  // faster than the prior: observed
  // Never slower than observed, and falling monotonically to it.
  double last = INFINITY;
  for (double h = 0.0; h <= 2.0; h += 0.1) {
    const double s = prior_adjusted_speed(0.7, h, p);
    EXPECT_GE(s, 0.7);
    EXPECT_LE(s, last + 1e-12);
    last = s;
  }
}

TEST(SpeedPrior, OffAndBadInput) {
  SpeedPriorParams off;
  off.full_history_s = 0.0;
  EXPECT_DOUBLE_EQ(prior_adjusted_speed(0.4, 0.0, off), 0.4);
  const SpeedPriorParams p;
  EXPECT_THROW(prior_adjusted_speed(NAN, 0.0, p), Error);
  EXPECT_THROW(prior_adjusted_speed(-0.1, 0.0, p), Error);
  EXPECT_THROW(prior_adjusted_speed(1.0, -1.0, p), Error);
  SpeedPriorParams bad;
  bad.preferred_speed_mps = -1.0;
  EXPECT_THROW(bad.validate("test"), Error);
  bad = SpeedPriorParams{};
  bad.full_history_s = NAN;
  EXPECT_THROW(bad.validate("test"), Error);
}

}  // namespace
}  // namespace rhap::prediction
