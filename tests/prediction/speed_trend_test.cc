#include "rhap/prediction/speed_trend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// The oracle: s(t) = clamp(s_0 + a·τ·(1 − e^{−t/τ}), 0, max(s_max, s_0)) integrated by the
// trapezoid rule on a fine grid, divided by s_0.
double numeric_warp(double s0, double a, double tau, double cap, double t) {
  const int n = 200000;
  const double h = t / n;
  const auto s = [&](double u) {
    return std::clamp(s0 + a * tau * (1.0 - std::exp(-u / tau)), 0.0, std::max(cap, s0));
  };
  double sum = 0.5 * (s(0.0) + s(t));
  for (int i = 1; i < n; ++i) sum += s(i * h);
  return sum * h / s0;
}

TEST(SpeedTrend, WarpMatchesTheIntegratedSpeed) {
  // Speeding up (reaching the cap or not), slowing down (stopping or not), constant.
  for (const auto& [s0, a] : std::vector<std::pair<double, double>>{
           {0.3, 0.8}, {0.3, 2.0}, {1.0, 0.1}, {0.9, -0.3}, {0.9, -1.5}, {0.7, 0.0}}) {
    const SpeedTrend trend(s0, a, 1.0, 1.5);
    for (double t : {0.0, 0.4, 1.0, 2.3, 4.8, 8.0}) {
      SCOPED_TRACE("s0 " + std::to_string(s0) + " a " + std::to_string(a) + " t " +
                   std::to_string(t));
      EXPECT_NEAR(trend.warped_s(t), t > 0.0 ? numeric_warp(s0, a, 1.0, 1.5, t) : 0.0, 1e-6);
      EXPECT_NEAR(trend.speed_mps(t),
                  std::clamp(s0 + a * (1.0 - std::exp(-t)), 0.0, std::max(1.5, s0)), 1e-12);
    }
  }
}

TEST(SpeedTrend, ConstantSpeedAndOffChangeNothing) {
  const SpeedTrend none;
  const SpeedTrend constant(0.8, 0.0, 1.0, 1.5);
  const SpeedTrend no_tau(0.8, 1.0, 0.0, 1.5);
  for (double t : {0.0, 1.0, 4.8}) {
    EXPECT_DOUBLE_EQ(none.warped_s(t), t);
    EXPECT_DOUBLE_EQ(constant.warped_s(t), t);
    EXPECT_DOUBLE_EQ(no_tau.warped_s(t), t);
  }
  EXPECT_FALSE(constant.active());
  EXPECT_FALSE(no_tau.active());
}

TEST(SpeedTrend, BoundsHold) {
  // Speeding up: never beyond the cap (or s_0 when faster); slowing: stops, never goes back.
  const SpeedTrend up(1.0, 3.0, 1.0, 1.5);
  const SpeedTrend fast(1.8, 1.0, 1.0, 1.5);
  const SpeedTrend stop(0.6, -1.0, 1.0, 1.5);
  double last = 0.0;
  for (double t = 0.0; t <= 10.0; t += 0.1) {
    EXPECT_LE(up.speed_mps(t), 1.5 + 1e-12);
    EXPECT_DOUBLE_EQ(fast.speed_mps(t), 1.8);
    EXPECT_GE(stop.speed_mps(t), 0.0);
    EXPECT_GE(stop.warped_s(t), last - 1e-12);  // non-decreasing
    last = stop.warped_s(t);
  }
  EXPECT_DOUBLE_EQ(stop.speed_mps(10.0), 0.0);
  EXPECT_NEAR(stop.warped_s(10.0), stop.warped_s(5.0), 1e-12);  // stopped
}

TEST(SpeedTrend, ObservedFromTheLastSteps) {
  SpeedTrendParams p;  // τ 1 s, k = 3 steps
  // Steps of 0.1, 0.1, 0.2, 0.3 m every 0.4 s: s_0 = 0.75 m/s, a = (0.75 − 0.25) / 0.8 s.
  const std::vector<Vec2> x = {{0.0, 0.0}, {0.1, 0.0}, {0.2, 0.0}, {0.4, 0.0}, {0.7, 0.0}};
  const SpeedTrend t = observe_speed_trend(x, 0.4, 0.1, p);
  ASSERT_TRUE(t.active());
  EXPECT_NEAR(t.speed_mps(0.0), 0.75, 1e-12);
  EXPECT_NEAR(t.accel_mps2(), 0.5 / 0.8, 1e-12);
  // Too short a history, a standing person, or off: no trend.
  EXPECT_FALSE(observe_speed_trend({x.begin(), x.begin() + 3}, 0.4, 0.1, p).active());
  EXPECT_FALSE(observe_speed_trend({{0, 0}, {0, 0}, {0, 0}, {0.01, 0}}, 0.4, 0.1, p).active());
  SpeedTrendParams off;
  off.tau_s = 0.0;
  EXPECT_FALSE(observe_speed_trend(x, 0.4, 0.1, off).active());
}

TEST(SpeedTrend, BadInput) {
  EXPECT_THROW(SpeedTrend(0.0, 1.0, 1.0, 1.5), Error);
  EXPECT_THROW(SpeedTrend(NAN, 1.0, 1.0, 1.5), Error);
  EXPECT_THROW(SpeedTrend(1.0, INFINITY, 1.0, 1.5), Error);
  EXPECT_THROW(SpeedTrend(1.0, 1.0, -1.0, 1.5), Error);
  EXPECT_THROW(observe_speed_trend({{0, 0}, {1, 0}}, 0.0, 0.1, SpeedTrendParams{}), Error);
  SpeedTrendParams bad;
  bad.steps = 1;
  EXPECT_THROW(bad.validate("test"), Error);
  bad = SpeedTrendParams{};
  bad.tau_s = NAN;
  EXPECT_THROW(bad.validate("test"), Error);
  bad = SpeedTrendParams{};
  bad.max_speed_mps = -1.0;
  EXPECT_THROW(bad.validate("test"), Error);
}

}  // namespace
}  // namespace rhap::prediction
