#include "rhap/prediction/forecast_metrics.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

std::vector<Vec2> line(double y, int n) {
  std::vector<Vec2> p;
  for (int k = 1; k <= n; ++k) p.push_back(Vec2(0.5 * k, y));
  return p;
}

TEST(ForecastMetrics, BestOfKAndNllOfAMixture) {
  const std::vector<Vec2> truth = line(0.0, 4);
  PersonForecast f{line(0.5, 4), {line(1.0, 4), line(0.0, 4)}, {0.7, 0.3}};
  const ForecastError e = forecast_error(f, truth, 4, 0.4, ForecastScoreParams{});
  EXPECT_NEAR(e.kade_m, 0.0, 1e-12);
  EXPECT_NEAR(e.kfde_m, 0.0, 1e-12);
  // k = 1: only the wrong hypothesis counts.
  ForecastScoreParams one;
  one.k = 1;
  const ForecastError w = forecast_error(f, truth, 4, 0.4, one);
  EXPECT_NEAR(w.kade_m, 1.0, 1e-12);
  EXPECT_GT(w.nll, e.nll);
  // More mass on the right hypothesis: lower NLL.
  PersonForecast g = f;
  g.probabilities = {0.3, 0.7};
  EXPECT_LT(forecast_error(g, truth, 4, 0.4, {}).nll, e.nll);
}

TEST(ForecastMetrics, BadInputIsAnError) {
  const std::vector<Vec2> truth = line(0.0, 4);
  PersonForecast empty{line(0, 4), {}, {}};
  EXPECT_THROW(forecast_error(empty, truth, 4, 0.4, {}), Error);
  PersonForecast zero{line(0, 4), {line(0, 4)}, {0.0}};
  EXPECT_THROW(forecast_error(zero, truth, 4, 0.4, {}), Error);
  PersonForecast shorter{line(0, 4), {line(0, 2)}, {1.0}};
  EXPECT_THROW(forecast_error(shorter, truth, 4, 0.4, {}), Error);
  PersonForecast ok{line(0, 4), {line(0, 4)}, {1.0}};
  EXPECT_THROW(forecast_error(ok, truth, 5, 0.4, {}), Error);
}

}  // namespace
}  // namespace rhap::prediction
