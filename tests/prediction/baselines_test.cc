#include "rhap/prediction/baselines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rhap/core/error.h"
#include "rhap/io/datasets.h"
#include "rhap/prediction/protocol.h"

namespace rhap::prediction {
namespace {

PredictionScene cv_scene() {
  PredictionScene s;
  s.dt_s = 0.4;
  for (int id : {1, 2}) {
    ObservedTrack t;
    t.id = id;
    for (int k = 0; k < 8; ++k) t.positions_m.emplace_back(1.0 + 0.3 * k * id, -2.0 + 0.1 * k);
    s.people.push_back(t);
  }
  return s;
}

TEST(Baselines, ExactOnConstantVelocity) {
  const PredictionScene s = cv_scene();
  const CvmPredictor cvm;
  const LvmPredictor lvm;
  const AtlasCvmPredictor atlas;
  for (const Predictor* p : std::vector<const Predictor*>{&cvm, &lvm, &atlas}) {
    const Prediction out = p->predict(s, 5);
    ASSERT_EQ(out.size(), 2u) << p->name();
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(out[i].size(), 5u);
      for (int k = 0; k < 5; ++k) {
        const Vec2 truth(1.0 + 0.3 * (8 + k) * (i + 1), -2.0 + 0.1 * (8 + k));
        EXPECT_NEAR((out[i][k] - truth).norm(), 0.0, 1e-12) << p->name();
      }
    }
  }
}

TEST(Baselines, CvmUsesLastStepLvmTheMean) {
  PredictionScene s;
  s.people.push_back({7, {{0, 0}, {1, 0}, {2, 0}, {4, 0}}});
  const Prediction c = CvmPredictor().predict(s, 2);
  EXPECT_EQ(c[0][0], Vec2(6, 0));
  EXPECT_EQ(c[0][1], Vec2(8, 0));
  const Prediction l = LvmPredictor().predict(s, 2);
  EXPECT_NEAR(l[0][0].x(), 4 + 4.0 / 3, 1e-12);
  EXPECT_TRUE(CvmPredictor().predict(s, 0)[0].empty());
}

TEST(Baselines, AtlasGaussianWeights) {
  const AtlasCvmPredictor p;  // sigma 1.5
  const std::vector<double> w = p.weights(5);
  double total = 0;
  for (double v : w) total += v;
  EXPECT_NEAR(total, 1.0, 1e-15);
  for (size_t j = 1; j < w.size(); ++j) EXPECT_GT(w[j], w[j - 1]);  // latest step weighs most
  // scipy.signal.gaussian(10, 1.5)[:5] = exp(-0.5·((j − 4.5)/1.5)²), normalised.
  double z = 0;
  for (int j = 0; j < 5; ++j) z += std::exp(-0.5 * std::pow((j - 4.5) / 1.5, 2));
  EXPECT_NEAR(w[4], std::exp(-0.5 * std::pow(0.5 / 1.5, 2)) / z, 1e-15);
  EXPECT_THROW(AtlasCvmPredictor(AtlasCvmParams{0.0}), Error);
}

TEST(Baselines, BadInput) {
  PredictionScene s;
  s.people.push_back({3, {}});
  EXPECT_THROW(CvmPredictor().predict(s, 3), Error);
  s.people[0].positions_m = {{1, 2}};
  try {
    CvmPredictor().predict(s, 3);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("person 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("single observed position"), std::string::npos);
  }
  const Prediction still = LvmPredictor(SingleSample::kStationary).predict(s, 2);
  EXPECT_EQ(still[0][1], Vec2(1, 2));
  EXPECT_THROW(CvmPredictor().predict(cv_scene(), -1), Error);
  PredictionScene bad_dt = cv_scene();
  bad_dt.dt_s = 0.0;
  EXPECT_THROW(LvmPredictor().predict(bad_dt, 2), Error);
  PredictionScene nan = cv_scene();
  nan.people[1].positions_m[3].y() = std::nan("");
  EXPECT_THROW(AtlasCvmPredictor().predict(nan, 2), Error);
  EXPECT_TRUE(CvmPredictor().predict(PredictionScene{}, 4).empty());
}

// ATLAS's own unit test (EXPECTED.md): configs from atlas_cfg/, scenes extracted with observation
// 6 and prediction 3, CVM in v0_mode gaussian with v0_sigma 1.5, compared to 2 decimals as
// numpy.testing.assert_array_almost_equal(decimal=2) does (|Δ| < 1.5e-2).
class AtlasReproduction : public ::testing::Test {
 protected:
  std::vector<PredictionProblem> scenes(const std::string& config, const std::string& file) {
    const io::AtlasDatasetConfig cfg =
        io::read_atlas_dataset_config(data_ + "/atlas_cfg/" + config);
    ProtocolParams p = io::atlas_protocol(cfg);
    p.observation_steps = 6;  // the unit test overrides the config's lengths
    p.horizon_steps = {3};
    const ProtocolParams preset = ProtocolParams::atlas_test();
    EXPECT_EQ(p.describe(), preset.describe());
    const Dataset d =
        io::read_atlas_ndjson(data_ + "/atlas_synthetic/" + file, cfg.frame_period_s());
    return extract_problems(d, preset);
  }
  static void expect_close(const Prediction& got, const std::vector<std::vector<Vec2>>& steps) {
    ASSERT_EQ(got.size(), steps[0].size());
    for (size_t k = 0; k < steps.size(); ++k) {
      for (size_t i = 0; i < steps[k].size(); ++i) {
        ASSERT_GE(got[i].size(), k + 1);
        EXPECT_LT(std::abs(got[i][k].x() - steps[k][i].x()), 1.5e-2)
            << "step " << k << " person " << i;
        EXPECT_LT(std::abs(got[i][k].y() - steps[k][i].y()), 1.5e-2)
            << "step " << k << " person " << i;
        std::printf("  step %zu person %zu: (%.8f, %.8f) expected (%.8f, %.8f)\n", k + 1, i,
                    got[i][k].x(), got[i][k].y(), steps[k][i].x(), steps[k][i].y());
      }
    }
  }
  const std::string data_ = std::string(RHAP_SOURCE_DIR) + "/data";
};

TEST_F(AtlasReproduction, TestTrajScene32Cvm) {
  const auto pr = scenes("dataset_config_test_traj.yaml", "test_traj_data_test_traj.ndjson");
  ASSERT_GT(pr.size(), 32u);
  const PredictionProblem& s = pr[32];
  ASSERT_EQ(s.scene.people.size(), 3u);
  EXPECT_EQ(s.scene.people[0].id, 17);
  EXPECT_EQ(s.scene.people[1].id, 18);
  EXPECT_EQ(s.scene.people[2].id, 21);
  EXPECT_DOUBLE_EQ(s.scene.dt_s, 0.25);
  expect_close(AtlasCvmPredictor().predict(s.scene, 3),
               {{{6.25, 10.0}, {6.25, 8.0}, {3.56531754, 3.80870661}},
                {{6.00, 10.0}, {6.00, 8.0}, {3.47263509, 4.10541322}},
                {{5.75, 10.0}, {5.75, 8.0}, {3.37995263, 4.40211984}}});
}

TEST_F(AtlasReproduction, TestPointObstaclesScene0Cvm) {
  const auto pr = scenes("dataset_config_test_point_obstacles.yaml",
                         "test_point_obstacles_test_point_obstacles.ndjson");
  ASSERT_GT(pr.size(), 32u);  // the Sof check uses scene 32
  ASSERT_EQ(pr[0].scene.people.size(), 1u);
  expect_close(AtlasCvmPredictor().predict(pr[0].scene, 3),
               {{{1.5, 12.1}}, {{1.75, 12.1}}, {{2.0, 12.1}}});
}

}  // namespace
}  // namespace rhap::prediction
