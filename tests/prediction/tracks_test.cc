#include "rhap/prediction/tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

TEST(Tracks, AddKeepsOrderAndPrunes) {
  TrackParams p;
  p.window_s = 2.0;
  TrackHistory h(p, 7);
  EXPECT_TRUE(h.empty());
  for (int k = 0; k <= 10; ++k) EXPECT_TRUE(h.add(0.5 * k, Vec2(k, 0)));
  // Latest t = 5; window 2 s keeps t >= 3: 3, 3.5, 4, 4.5, 5.
  EXPECT_EQ(h.size(), 5u);
  EXPECT_EQ(h.samples().front().t_s, 3.0);
  EXPECT_EQ(h.latest().p_m, Vec2(10, 0));
  h.prune(6.5);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.id(), 7);
}

TEST(Tracks, OutOfOrderDuplicateAndNaNPolicy) {
  TrackHistory h;
  h.add(1.0, Vec2(0, 0));
  h.add(2.0, Vec2(1, 0));
  EXPECT_THROW(h.add(1.5, Vec2(0.5, 0)), Error);  // older than the latest
  EXPECT_FALSE(h.add(2.0, Vec2(1, 0)));           // exact duplicate: ignored, counted
  EXPECT_EQ(h.duplicates_ignored(), 1);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_THROW(h.add(2.0, Vec2(1.2, 0)), Error);  // same time, another position
  EXPECT_THROW(h.add(3.0, Vec2(std::nan(""), 0)), Error);
  EXPECT_THROW(h.add(std::nan(""), Vec2(0, 0)), Error);
  EXPECT_THROW(h.add(INFINITY, Vec2(0, 0)), Error);
  EXPECT_EQ(h.size(), 2u);
  try {
    h.add(0.5, Vec2(0, 0));
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("increasing time"), std::string::npos) << e.what();
  }
}

TEST(Tracks, VelocityOfAStraightLineIsExact) {
  TrackHistory h;
  const Vec2 v(1.2, -0.4);
  for (int k = 0; k < 20; ++k) h.add(0.1 * k, Vec2(3, 4) + 0.1 * k * v);
  const VelocityEstimate e = h.velocity();
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR((e.velocity_mps - v).norm(), 0.0, 1e-9);
  EXPECT_EQ(e.samples_used, 13);  // t in [0.7, 1.9] (1.2 s window, 0.1 s apart)
  // Constant velocity carries the line on, forwards and (for a query in the past) backwards.
  const std::vector<Vec2> ahead = h.extrapolate(1.0, 0.5, 9);  // t = 1.0 … 5.0
  ASSERT_EQ(ahead.size(), 9u);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR((ahead[k] - (Vec2(3, 4) + (1.0 + 0.5 * k) * v)).norm(), 0.0, 1e-9) << k;
  EXPECT_THROW(TrackHistory().extrapolate(0.0, 0.5, 1), Error);
}

TEST(Tracks, VelocityRobustToJitterAndDropouts) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::bernoulli_distribution drop(0.3);
  const Vec2 v(0.9, 0.3);
  double worst = 0.0, worst_last_step = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    TrackHistory h;
    Vec2 prev_p = Vec2::Zero();
    double prev_t = -1.0, last_step_err = 0.0;
    for (int k = 0; k < 40; ++k) {
      if (k != 39 && drop(rng)) continue;  // dropouts (keep the last sample)
      const double t = 0.1 * k;
      const Vec2 p = t * v + Vec2(noise(rng), noise(rng));
      if (prev_t >= 0.0) last_step_err = ((p - prev_p) / (t - prev_t) - v).norm();
      h.add(t, p);
      prev_p = p;
      prev_t = t;
    }
    const VelocityEstimate e = h.velocity();
    ASSERT_TRUE(e.ok());
    worst = std::max(worst, (e.velocity_mps - v).norm());
    worst_last_step = std::max(worst_last_step, last_step_err);
  }
  EXPECT_LT(worst, 0.25);
  EXPECT_LT(worst, 0.5 * worst_last_step);  // much better than differencing the last step
}

TEST(Tracks, VelocityWithTooFewSamplesIsZeroWithStatus) {
  TrackHistory h;
  EXPECT_EQ(h.velocity().status, VelocityEstimate::Status::kTooFewSamples);
  h.add(0.0, Vec2(1, 1));
  VelocityEstimate e = h.velocity();
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.velocity_mps, Vec2::Zero());
  EXPECT_EQ(e.samples_used, 1);
  h.add(0.1, Vec2(1.1, 1));
  EXPECT_FALSE(h.velocity().ok());  // 2 < min_velocity_samples = 3
  h.add(0.2, Vec2(1.2, 1));
  EXPECT_TRUE(h.velocity().ok());
  // Old samples outside the window do not count.
  TrackHistory g;
  g.add(0.0, Vec2(0, 0));
  g.add(1.0, Vec2(1, 0));
  g.add(5.0, Vec2(2, 0));
  EXPECT_FALSE(g.velocity().ok());
}

TEST(Tracks, StandingStillHasZeroVelocity) {
  TrackHistory h;
  for (int k = 0; k < 10; ++k) h.add(0.1 * k, Vec2(2, 2));
  const VelocityEstimate e = h.velocity();
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e.velocity_mps.norm(), 0.0, 1e-12);
}

TEST(Tracks, ResampleInterpolatesAndRefusesToExtrapolate) {
  TrackHistory h;
  h.add(0.0, Vec2(0, 0));
  h.add(0.3, Vec2(3, 0));
  h.add(1.0, Vec2(3, 7));
  const ResampledTrack r = h.resample(1.0, 0.4, 3);  // t = 0.2, 0.6, 1.0
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.positions_m.size(), 3u);
  EXPECT_NEAR((r.positions_m[0] - Vec2(2, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.positions_m[1] - Vec2(3, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.positions_m[2] - Vec2(3, 7)).norm(), 0.0, 1e-12);
  EXPECT_EQ(h.resample(1.0, 0.4, 4).status, ResampledTrack::Status::kTooShort);  // t = −0.2
  EXPECT_EQ(h.resample(1.2, 0.4, 1).status, ResampledTrack::Status::kTooShort);  // after the end
  const ResampledTrack a = h.resample_available(1.0, 0.4, 10);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a.positions_m.size(), 3u);
  EXPECT_THROW(h.resample(1.0, 0.0, 3), Error);
  EXPECT_THROW(h.resample(1.0, 0.4, 0), Error);
  EXPECT_EQ(TrackHistory().resample(1.0, 0.4, 2).status, ResampledTrack::Status::kEmpty);
}

TEST(Tracks, ResampleDoesNotBridgeLongGaps) {
  TrackParams p;
  p.max_gap_s = 1.0;
  TrackHistory h(p);
  h.add(0.0, Vec2(0, 0));
  h.add(3.0, Vec2(3, 0));
  h.add(3.4, Vec2(3.4, 0));
  EXPECT_EQ(h.resample(3.4, 0.4, 3).status, ResampledTrack::Status::kGap);
  const ResampledTrack a = h.resample_available(3.4, 0.4, 10);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a.positions_m.size(), 2u);  // 3.0 and 3.4 only
}

TEST(Tracks, BadParams) {
  TrackParams p;
  p.min_velocity_samples = 1;
  EXPECT_THROW(TrackHistory{p}, Error);
  p = TrackParams{};
  p.window_s = -1;
  EXPECT_THROW(TrackHistory{p}, Error);
  EXPECT_THROW(TrackHistory().latest(), Error);
}

}  // namespace
}  // namespace rhap::prediction
