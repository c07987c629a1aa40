#include "rhap/prediction/diagnosis.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

// One person walking +x at 1 m/s from x = 0 to x = 10 (0.4 s samples).
Dataset walker() {
  Dataset d;
  TrackRecord t{7, {}, {}};
  for (int k = 0; k <= 25; ++k) {
    t.times_s.push_back(0.4 * k);
    t.positions_m.push_back(Vec2(0.4 * k, 0.0));
  }
  d.tracks = {t};
  return d;
}

TEST(Diagnosis, SortsPeopleByCause) {
  const Dataset d = walker();
  ProtocolParams protocol = ProtocolParams::atlas_causal();
  protocol.resampling = Resampling::kLinear;
  std::vector<PredictionProblem> problems = extract_problems(d, protocol, 12);
  ASSERT_FALSE(problems.empty());
  // Goal at the track's end: the right goal. Goals elsewhere only: not in the list.
  std::vector<PredictionProblem> right = problems, elsewhere = problems;
  for (auto& pb : right) pb.scene.goals_m = {Vec2(10.0, 0.0), Vec2(0.0, 8.0)};
  for (auto& pb : elsewhere) pb.scene.goals_m = {Vec2(0.0, 8.0)};
  const GpPredictor rhap;
  for (const DiagnosisRow& r : diagnose(d, right, rhap, 12)) {
    EXPECT_EQ(r.true_goal, 0);
    EXPECT_GT(r.true_goal_posterior, 0.3);
    EXPECT_TRUE(r.cause == ErrorCause::kFine || r.cause == ErrorCause::kWrongGoal);
    EXPECT_NEAR(r.true_arrival_s, 10.0 - r.t_now_s, 1e-6);
  }
  const std::vector<DiagnosisRow> rows = diagnose(d, elsewhere, rhap, 12);
  ASSERT_EQ(rows.size(), problems.size());
  for (const DiagnosisRow& r : rows) EXPECT_EQ(r.cause, ErrorCause::kNotInGoalList);
  EXPECT_NE(format_diagnosis(rows).find("destination not in the goal list"), std::string::npos);
  Dataset other = d;
  other.tracks[0].id = 8;
  EXPECT_THROW(diagnose(other, problems, rhap, 12), Error);
}

}  // namespace
}  // namespace rhap::prediction
