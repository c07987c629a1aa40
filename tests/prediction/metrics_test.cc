#include "rhap/prediction/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// [step][person] pairs as EXPECTED.md writes them, turned into Prediction[person][step].
Prediction from_steps(const std::vector<std::vector<Vec2>>& steps) {
  Prediction p(steps[0].size());
  for (const auto& step : steps) {
    for (size_t i = 0; i < step.size(); ++i) p[i].push_back(step[i]);
  }
  return p;
}

TEST(Metrics, AtlasMetricCheckFromExpectedMd) {
  const std::vector<std::vector<Vec2>> truth = {{{0, 0}, {1, 1}, {2, 2}, {3, 3}},
                                                {{10, 10}, {11, 11}, {12, 12}, {13, 13}}};
  const std::vector<Prediction> samples = {
      from_steps({{{0, 0.1}, {10, 10.1}},
                  {{1, 1}, {11, 11}},
                  {{1.9, 2.1}, {11.9, 12.1}},
                  {{3.1, 3}, {13.1, 13}}}),
      from_steps({{{0, 0}, {10, 10}}, {{1, 2}, {11, 12}}, {{3, 4}, {13, 14}}, {{5, 6}, {15, 16}}}),
      from_steps({{{0, -1}, {10, 9}}, {{1, 2}, {11, 12}}, {{2, 3}, {12, 13}}, {{5, 4}, {15, 14}}})};
  const DisplacementError e = mean_over_samples(samples, truth, 4);
  EXPECT_NEAR(e.ade_m, 1.0349257155584066, 1e-12);
  EXPECT_NEAR(e.fde_m, 1.9805397509879263, 1e-12);
  const DisplacementError k = best_of_k(samples, truth, 4);
  EXPECT_NEAR(k.ade_m, 0.0603553390593273, 1e-12);
  EXPECT_NEAR(k.fde_m, 0.09999999999999987, 1e-12);
}

TEST(Metrics, PerPersonAndProblem) {
  const std::vector<Vec2> truth = {{0, 0}, {1, 0}, {2, 0}};
  const std::vector<Vec2> pred = {{0, 1}, {1, 2}, {2, 3}};
  const DisplacementError e = displacement_error(pred, truth, 3);
  EXPECT_DOUBLE_EQ(e.ade_m, 2.0);
  EXPECT_DOUBLE_EQ(e.fde_m, 3.0);
  const DisplacementError e2 = displacement_error(pred, truth, 2);  // prefix
  EXPECT_DOUBLE_EQ(e2.ade_m, 1.5);
  EXPECT_DOUBLE_EQ(e2.fde_m, 2.0);
  const ProblemError pe = problem_error({pred, truth}, {truth, truth}, 3);
  EXPECT_DOUBLE_EQ(pe.mean.ade_m, 1.0);
  EXPECT_DOUBLE_EQ(pe.mean.fde_m, 1.5);
  EXPECT_THROW(displacement_error(pred, truth, 4), Error);
  EXPECT_THROW(displacement_error(pred, truth, 0), Error);
  EXPECT_THROW(problem_error({pred}, {truth, truth}, 3), Error);
  EXPECT_THROW(problem_error({}, {}, 3), Error);
}

TEST(Metrics, RunningStatsMergeAndPopulationStd) {
  RunningStats a, b, all;
  const std::vector<double> v = {0.5, 1.5, 2.0, 7.25, 3.0};
  for (size_t i = 0; i < v.size(); ++i) {
    (i % 2 ? a : b).add(v[i]);
    all.add(v[i]);
  }
  a.merge(b);
  EXPECT_EQ(a.count, 5);
  EXPECT_NEAR(a.mean(), all.mean(), 1e-15);
  double m = 0, s = 0;
  for (double x : v) m += x / v.size();
  for (double x : v) s += (x - m) * (x - m) / v.size();
  EXPECT_NEAR(a.std(), std::sqrt(s), 1e-12);
  EXPECT_TRUE(std::isnan(RunningStats{}.mean()));
}

}  // namespace
}  // namespace rhap::prediction
