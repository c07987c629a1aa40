// The predictor registry: every listed name builds a predictor that reports that name and
// predicts; unknown names and social-force sets are refused with the allowed ones listed.
#include "rhap/prediction/registry.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

PredictionScene walking_person() {
  PredictionScene s;
  s.dt_s = 0.4;
  ObservedTrack t;
  t.id = 7;
  for (int k = 0; k < 8; ++k) t.positions_m.push_back(Vec2(0.4 * k, 0.0));
  s.people.push_back(t);
  s.goals_m = {Vec2(6.0, 0.5), Vec2(0.0, 6.0)};
  return s;
}

TEST(PredictorRegistry, EveryNameBuildsAPredictorUnderThatName) {
  const PredictionScene scene = walking_person();
  for (const std::string& name : predictor_names()) {
    SCOPED_TRACE(name);
    const auto p = make_predictor(name);
    EXPECT_EQ(p->name(), name);
    const Prediction out = p->predict(scene, 5);
    ASSERT_EQ(out.size(), 1u);
    ASSERT_EQ(out[0].size(), 5u);
    // Everyone keeps walking roughly along +x at about 1 m/s.
    EXPECT_GT(out[0][4].x(), 3.0);
  }
}

TEST(PredictorRegistry, AblationsChangeTheirOneSwitch) {
  PredictorChoice c;
  c.rhap.qc = 0.07;
  const auto rhap = make_predictor("rhap", c);
  const auto no_intent = make_predictor("rhap-no-intent", c);
  const PredictionScene scene = walking_person();
  // Same person, same Qc: the goals move the prediction, the ablation without intent ignores them.
  const Vec2 a = rhap->predict(scene, 10)[0][9];
  const Vec2 b = no_intent->predict(scene, 10)[0][9];
  EXPECT_GT((a - b).norm(), 1e-6);
  PredictionScene no_goals = scene;
  no_goals.goals_m.clear();
  EXPECT_LT((no_intent->predict(no_goals, 10)[0][9] - b).norm(), 1e-12);
}

TEST(PredictorRegistry, RefusesUnknownNamesListingTheAllowedOnes) {
  try {
    make_predictor("kalman");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'kalman'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rhap-paper"), std::string::npos);
  }
  PredictorChoice c;
  c.social_force = "thor2";
  EXPECT_THROW(make_predictor("sof", c), Error);
  EXPECT_THROW(gp_predictor_preset("eth"), Error);
  EXPECT_EQ(gp_predictor_preset("thor").qc, GpPredictorParams::paper_thor().qc);
  PredictorChoice bad;
  bad.rhap.qc = -1.0;
  EXPECT_THROW(make_predictor("rhap", bad), Error);
}

}  // namespace
}  // namespace rhap::prediction
