#include "rhap/prediction/turn_trend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// Positions on a circle walked at `speed` with turn rate `omega`, dt apart (oldest first).
std::vector<Vec2> arc(double speed, double omega, double dt, int n) {
  std::vector<Vec2> x;
  Vec2 p(0.0, 0.0);
  double heading = 0.0;
  for (int k = 0; k < n; ++k) {
    x.push_back(p);
    p += speed * dt * Vec2(std::cos(heading), std::sin(heading));
    heading += omega * dt;
  }
  return x;
}

TEST(TurnTrend, MeasuresTheTurnRateOfTheLastSteps) {
  const TurnTrendParams p;  // τ 0.5 s, k = 3 steps, 0.3 m/s
  EXPECT_NEAR(observe_turn_rate(arc(1.0, 0.4, 0.4, 8), 0.4, p), 0.4, 1e-9);
  EXPECT_NEAR(observe_turn_rate(arc(1.0, -0.7, 0.4, 8), 0.4, p), -0.7, 1e-9);
  EXPECT_EQ(observe_turn_rate(arc(1.0, 0.0, 0.4, 8), 0.4, p), 0.0);
  // Too slow for a heading, too short a history, or off: no turn.
  EXPECT_EQ(observe_turn_rate(arc(0.2, 0.4, 0.4, 8), 0.4, p), 0.0);
  EXPECT_EQ(observe_turn_rate(arc(1.0, 0.4, 0.4, 3), 0.4, p), 0.0);
  TurnTrendParams off;
  off.tau_s = 0.0;
  EXPECT_EQ(observe_turn_rate(arc(1.0, 0.4, 0.4, 8), 0.4, off), 0.0);
}

TEST(TurnTrend, TurnsEachStepByTheFadingAngle) {
  // A straight path along +x at 1 m/s, 0.1 s steps: the turned path keeps every step's length
  // and its heading is φ at the step's midpoint, which tends to ω·τ.
  std::vector<Vec2> path;
  for (int k = 0; k <= 50; ++k) path.push_back(Vec2(0.1 * k, 0.0));
  const double omega = 0.8, tau = 0.5;
  std::vector<Vec2> turned = path;
  turn_path(turned, 0.1, omega, tau);
  EXPECT_EQ(turned.front(), path.front());
  for (size_t k = 1; k < turned.size(); ++k) {
    const Vec2 d = turned[k] - turned[k - 1];
    EXPECT_NEAR(d.norm(), 0.1, 1e-12);
    EXPECT_NEAR(std::atan2(d.y(), d.x()), turn_angle_rad(omega, tau, (k - 0.5) * 0.1), 1e-12);
  }
  EXPECT_NEAR(turn_angle_rad(omega, tau, 100.0), omega * tau, 1e-12);
  EXPECT_GT(turned.back().y(), 0.0);  // a left turn
  // No turn: unchanged.
  std::vector<Vec2> same = path;
  turn_path(same, 0.1, 0.0, tau);
  EXPECT_EQ(same, path);
}

TEST(TurnTrend, BadInput) {
  EXPECT_THROW(observe_turn_rate(arc(1.0, 0.4, 0.4, 8), 0.0, TurnTrendParams{}), Error);
  std::vector<Vec2> path = {Vec2(0, 0), Vec2(1, 0)};
  EXPECT_THROW(turn_path(path, 0.1, NAN, 0.5), Error);
  TurnTrendParams bad;
  bad.steps = 1;
  EXPECT_THROW(bad.validate("test"), Error);
  bad = TurnTrendParams{};
  bad.min_speed_mps = 0.0;
  EXPECT_THROW(bad.validate("test"), Error);
  bad = TurnTrendParams{};
  bad.tau_s = -1.0;
  EXPECT_THROW(bad.validate("test"), Error);
}

}  // namespace
}  // namespace rhap::prediction
