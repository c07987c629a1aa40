#include "rhap/prediction/social_force.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "rhap/core/error.h"
#include "rhap/distance/primitives.h"
#include "rhap/io/datasets.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/protocol.h"

namespace rhap::prediction {
namespace {

ObservedTrack track(int id, std::vector<Vec2> positions) {
  ObservedTrack t;
  t.id = id;
  t.positions_m = std::move(positions);
  return t;
}

// A straight walk ending at `last` with velocity v (n samples, dt apart).
ObservedTrack walk(int id, const Vec2& last, const Vec2& v, double dt, int n = 6) {
  std::vector<Vec2> p;
  for (int k = n - 1; k >= 0; --k) p.push_back(last - k * dt * v);
  return track(id, p);
}

void expect_near(const Vec2& a, const Vec2& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x(), b.x(), tol) << what;
  EXPECT_NEAR(a.y(), b.y(), tol) << what;
}

// --- ATLAS's own unit-test outputs (data/atlas_synthetic/EXPECTED.md) ------- ---------------
// The observed windows are ATLAS's scene 32 of each file (observation 6, horizon 3) after its
// processing (linear gap filling, 5-point moving average of whole tracks), as its Dataset class
// produces them from the ndjson files; ATLAS's delta_T is 1 / `frequency` = 0.25 s.

// test_traj: ids 17, 18, 21, frames 198..208. Id 21 has a gap (204 -> 210) filled and smoothed.
PredictionScene atlas_test_traj_scene32() {
  PredictionScene s;
  s.dt_s = 0.25;
  s.people.push_back(
      track(17, {{7.75, 10.0}, {7.5, 10.0}, {7.25, 10.0}, {7.0, 10.0}, {6.75, 10.0}, {6.5, 10.0}}));
  s.people.push_back(
      track(18, {{7.75, 8.0}, {7.5, 8.0}, {7.25, 8.0}, {7.0, 8.0}, {6.75, 8.0}, {6.5, 8.0}}));
  s.people.push_back(track(21, {{4.0, 2.0},
                                {3.98, 2.31},
                                {3.9166666666666665, 2.616666666666667},
                                {3.85, 2.9199999999999995},
                                {3.7659999999999996, 3.2199999999999998},
                                {3.658, 3.5120000000000005}}));
  // The grid map (ETH's picture through its homography) is left out: its nearest obstacle pixel
  // is 2.7 m from the nearest person, where ATLAS's obstacle term is < 1e-7 N (checked against a
  // re-run of ATLAS's pipeline with the map; it changes no digit below).
  return s;
}

// test_point_obstacles: id 8, frames 114..124, and obstacles.txt (x y radius).
PredictionScene atlas_point_obstacles_scene32() {
  PredictionScene s;
  s.dt_s = 0.25;
  s.people.push_back(track(
      8, {{8.0, 12.1}, {8.24, 12.12}, {8.47, 12.16}, {8.67, 12.23}, {8.84, 12.33}, {8.98, 12.46}}));
  s.point_obstacles = {{{10, 11.5}, 1}, {{8, 8}, 0.5}, {{8, 5}, 2}, {{8, 12.7}, 0.2}};
  s.goals_m = {{14, 14}, {14, 8}, {16, 12}};  // destinations.txt (unused: load_goal false)
  return s;
}

TEST(SocialForce, ReproducesAtlasSofOnTestTrajScene32) {
  const Prediction pred = SofPredictor().predict(atlas_test_traj_scene32(), 3);
  const std::vector<std::vector<Vec2>> expected = {
      {{6.25067904, 10.00774943}, {6.00174829, 10.01952913}, {5.75306199, 10.03346008}},
      {{6.2513521, 7.99593593}, {6.00350349, 7.99000172}, {5.756194, 7.98332546}},
      {{3.56336148, 3.80517187}, {3.46757221, 4.09628361}, {3.37102044, 4.38605525}}};
  ASSERT_EQ(pred.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(pred[i].size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      const std::string what = "person " + std::to_string(i) + " step " + std::to_string(k + 1);
      expect_near(pred[i][k], expected[i][k], 0.005, what);  // ATLAS's test: 2 decimals
      expect_near(pred[i][k], expected[i][k], 1e-7, what);   // we match its printed digits
    }
  }
}

TEST(SocialForce, ReproducesAtlasSofOnPointObstaclesScene32) {
  const Prediction pred = SofPredictor().predict(atlas_point_obstacles_scene32(), 3);
  const std::vector<Vec2> expected = {
      {9.14670775, 12.56724914}, {9.312401, 12.67495912}, {9.4763887, 12.78308141}};
  ASSERT_EQ(pred.size(), 1u);
  ASSERT_EQ(pred[0].size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    expect_near(pred[0][k], expected[k], 0.005, "step " + std::to_string(k + 1));
    expect_near(pred[0][k], expected[k], 1e-7, "step " + std::to_string(k + 1));
  }
  // ATLAS picks the circle with the nearest centre (8, 12.7); by surface distance the nearest is
  // (10, 11.5, r 1), which gives a different answer.
  SofParams surface = SofParams::atlas_default();
  surface.common.point_obstacle_choice = PointObstacleChoice::kNearestSurface;
  const Prediction other = SofPredictor(surface).predict(atlas_point_obstacles_scene32(), 3);
  EXPECT_GT((other[0][2] - expected[2]).norm(), 0.01);
}

// The same two checks end to end: the ndjson read by io and cut by the ATLAS protocol.
TEST(SocialForce, ReproducesAtlasSofThroughTheProtocol) {
  const std::string data = std::string(RHAP_SOURCE_DIR) + "/data";
  const std::string traj = data + "/atlas_synthetic/test_traj_data_test_traj.ndjson";
  const std::string pts =
      data + "/atlas_synthetic/test_point_obstacles_test_point_obstacles.ndjson";
  const ProtocolParams protocol = ProtocolParams::atlas_test();
  // ATLAS frequency 4, annotation interval 2: a file frame is 1/8 s, a step 0.25 s.
  const auto a = extract_problems(io::read_atlas_ndjson(traj, 0.125), protocol);
  ASSERT_GT(a.size(), 32u);
  const PredictionScene& sa = a[32].scene;
  const PredictionScene ha = atlas_test_traj_scene32();
  ASSERT_EQ(sa.people.size(), ha.people.size());
  for (size_t i = 0; i < ha.people.size(); ++i)
    for (size_t k = 0; k < 6; ++k)
      expect_near(sa.people[i].positions_m.at(k), ha.people[i].positions_m[k], 1e-9,
                  "protocol window, person " + std::to_string(i));
  const Prediction pa = SofPredictor().predict(sa, 3);
  expect_near(pa[0][2], Vec2(5.75306199, 10.03346008), 1e-7, "test_traj person 0 step 3");
  expect_near(pa[2][2], Vec2(3.37102044, 4.38605525), 1e-7, "test_traj person 2 step 3");

  auto b = extract_problems(io::read_atlas_ndjson(pts, 0.125), protocol);
  ASSERT_GT(b.size(), 32u);
  PredictionScene sb = b[32].scene;
  sb.point_obstacles =
      io::read_point_obstacles(data + "/atlas_synthetic/test_point_obstacles_obstacles.txt");
  const Prediction pb = SofPredictor().predict(sb, 3);
  expect_near(pb[0][0], Vec2(9.14670775, 12.56724914), 1e-7, "point obstacles step 1");
  expect_near(pb[0][2], Vec2(9.4763887, 12.78308141), 1e-7, "point obstacles step 3");
}

TEST(SocialForce, GaussianWindowMatchesAtlas) {
  // scipy.signal.gaussian(10, 1.5)[:5], normalised: the weights ATLAS gives 5 step velocities.
  const std::vector<double> w = velocity_window_weights(VelocityWindow::kGaussian, 1.5, 5);
  std::vector<double> raw;
  for (int k = 0; k < 5; ++k) raw.push_back(std::exp(-0.5 * std::pow((k - 4.5) / 1.5, 2)));
  double sum = 0;
  for (double r : raw) sum += r;
  ASSERT_EQ(w.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(w[k], raw[k] / sum, 1e-15);
  EXPECT_GT(w[4], w[3]);
  EXPECT_EQ(velocity_window_weights(VelocityWindow::kLast, 1.5, 3), (std::vector<double>{0, 0, 1}));
  EXPECT_THROW(velocity_window_weights(VelocityWindow::kLinear, 1.5, 0), Error);
}

// --- Properties, for all three models ------------------------------------------------------------
std::vector<std::shared_ptr<Predictor>> all_models() {
  return {std::make_shared<SofPredictor>(), std::make_shared<ZanPredictor>(),
          std::make_shared<KaraPredictor>()};
}

TEST(SocialForce, LonePersonWithoutObstaclesKeepsConstantVelocity) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back(walk(1, {2.0, 1.0}, {1.1, -0.3}, s.dt_s));
  for (const auto& model : all_models()) {
    const Prediction p = model->predict(s, 20);
    ASSERT_EQ(p[0].size(), 20u);
    for (int k = 0; k < 20; ++k)
      expect_near(p[0][k], Vec2(2.0, 1.0) + (k + 1) * s.dt_s * Vec2(1.1, -0.3), 1e-9,
                  model->name() + " step " + std::to_string(k));
  }
}

TEST(SocialForce, HeadOnWalkersDeflectApart) {
  PredictionScene s;
  s.dt_s = 0.4;
  // Walking towards each other along x, 0.2 m apart laterally, 4 m apart.
  s.people.push_back(walk(1, {0.0, 0.1}, {1.2, 0.0}, s.dt_s));
  s.people.push_back(walk(2, {4.0, -0.1}, {-1.2, 0.0}, s.dt_s));
  for (const auto& model : all_models()) {
    const Prediction p = model->predict(s, 8);
    // Person 1 (above) drifts up, person 2 (below) drifts down.
    EXPECT_GT(p[0][4].y(), 0.1 + 1e-4) << model->name();
    EXPECT_LT(p[1][4].y(), -0.1 - 1e-4) << model->name();
    // Symmetric scene, symmetric answer.
    expect_near(p[0][4], Vec2(4.0, 0.0) - p[1][4], 1e-9, model->name() + " symmetry");
  }
}

TEST(SocialForce, PersonIsRepelledByPointObstacleAndField) {
  for (int kind = 0; kind < 2; ++kind) {
    PredictionScene s;
    s.dt_s = 0.4;
    s.people.push_back(walk(1, {0.0, 0.0}, {1.0, 0.0}, s.dt_s));
    // An obstacle ahead, slightly to the left: the person should veer right (y < 0).
    const Vec2 centre(2.0, 0.5);
    if (kind == 0) {
      s.point_obstacles = {{centre, 0.3}};
    } else {
      s.obstacles = std::make_shared<distance::DiscField>(Disc{centre, 0.3});
    }
    for (const auto& model : all_models()) {
      const Prediction p = model->predict(s, 6);
      EXPECT_LT(p[0][5].y(), -1e-3) << model->name() << (kind == 0 ? " circle" : " field");
    }
  }
}

TEST(SocialForce, OnlyTheNearestObstacleRepels) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back(walk(1, {0.0, 0.0}, {1.0, 0.0}, s.dt_s));
  s.point_obstacles = {{{1.0, 0.8}, 0.2}};
  const Prediction one = SofPredictor().predict(s, 1);
  s.point_obstacles.push_back({{1.0, -3.0}, 0.2});  // farther: must change nothing
  const Prediction two = SofPredictor().predict(s, 1);
  expect_near(one[0][0], two[0][0], 1e-15, "farther obstacle ignored");
}

TEST(SocialForce, SofFieldTermMatchesHandComputation) {
  // One Euler step of Sof for a person at the origin, v = v0 = (1, 0), a disc field obstacle at
  // distance d below: F = w·ao·e^{−|r_o − d|/bo}·n + Ko·max(0, r_o − d)·n, n = (0, 1).
  PredictionScene s;
  s.dt_s = 0.25;
  s.people.push_back(walk(1, {0.0, 0.0}, {1.0, 0.0}, s.dt_s));
  s.obstacles = std::make_shared<distance::DiscField>(Disc{Vec2(0.0, -0.9), 0.5});
  const SofParams P = SofParams::atlas_default();
  const double d = 0.4, r_o = 0.5;
  const double w = P.anisotropy_lambda + (1 - P.anisotropy_lambda) * 0.5;  // cos φ = 0
  const double f = w * P.ao * std::exp(-std::abs(r_o - d) / P.bo) + P.Ko * (r_o - d);
  double vy = f / P.common.mass_kg * s.dt_s;
  const double cap = 1.3;
  Vec2 v(1.0, vy);
  if (v.norm() > cap) v *= cap / v.norm();
  const Prediction p = SofPredictor().predict(s, 1);
  expect_near(p[0][0], v * s.dt_s, 1e-12, "one step");
}

TEST(SocialForce, SpeedsNeverExceedTheCap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    PredictionScene s;
    s.dt_s = 0.4;
    std::vector<double> v0;
    for (int i = 0; i < 5; ++i) {
      const Vec2 v(vel(rng), vel(rng));
      s.people.push_back(walk(i, {pos(rng), pos(rng)}, v, s.dt_s));
      v0.push_back(v.norm());
    }
    s.point_obstacles = {{{pos(rng), pos(rng)}, 0.4}};
    s.obstacles = std::make_shared<distance::DiscField>(Disc{Vec2(pos(rng), pos(rng)), 0.5});
    for (const auto& model : all_models()) {
      const Prediction p = model->predict(s, 15);
      for (size_t i = 0; i < p.size(); ++i) {
        Vec2 prev = s.people[i].positions_m.back();
        for (const Vec2& q : p[i]) {
          ASSERT_LE((q - prev).norm() / s.dt_s, 1.3 * v0[i] + 1e-9) << model->name();
          prev = q;
        }
      }
    }
  }
}

TEST(SocialForce, GoalSourcesSteer) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back(walk(1, {0.0, 0.0}, {1.0, 0.0}, s.dt_s));
  s.goals_m = {{6.0, 4.0}, {-5.0, 0.0}};
  for (GoalSource src : {GoalSource::kNone, GoalSource::kExtrapolated, GoalSource::kSceneGoals}) {
    SofParams P;
    P.common.goal_source = src;
    const Prediction p = SofPredictor(P).predict(s, 10);
    if (src == GoalSource::kSceneGoals)
      EXPECT_GT(p[0][9].y(), 0.05);  // pulled towards (6, 4), the goal ahead
    else
      EXPECT_NEAR(p[0][9].y(), 0.0, 1e-12);  // straight on
  }
}

TEST(SocialForce, EdgeCases) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back(track(1, {{1.0, 2.0}}));                          // one sample
  s.people.push_back(track(2, {{3.0, 3.0}, {3.0, 3.0}, {3.0, 3.0}}));  // standing still
  for (const auto& model : all_models()) {
    const Prediction p = model->predict(s, 3);
    for (int k = 0; k < 3; ++k) {
      expect_near(p[0][k], Vec2(1.0, 2.0), 0.0, model->name() + " one sample stays");
      expect_near(p[1][k], Vec2(3.0, 3.0), 0.0, model->name() + " standing still stays");
    }
    EXPECT_TRUE(model->predict(s, 0)[0].empty());
    EXPECT_TRUE(model->predict(PredictionScene{}, 5).empty());
  }
}

TEST(SocialForce, BadInputThrows) {
  PredictionScene ok;
  ok.people.push_back(walk(1, {0, 0}, {1, 0}, ok.dt_s));
  for (const auto& model : all_models()) {
    EXPECT_THROW(model->predict(ok, -1), Error);
    PredictionScene s = ok;
    s.dt_s = 0.0;
    EXPECT_THROW(model->predict(s, 3), Error);
    s = ok;
    s.people.push_back(track(2, {}));
    EXPECT_THROW(model->predict(s, 3), Error);
    s = ok;
    s.people[0].positions_m[2].x() = std::nan("");
    EXPECT_THROW(model->predict(s, 3), Error);
    s = ok;
    s.point_obstacles = {{{1, 1}, -0.5}};
    EXPECT_THROW(model->predict(s, 3), Error);
  }
  SofParams bad;
  bad.b = 0.0;
  EXPECT_THROW(SofPredictor{bad}, Error);
  ZanParams badz;
  badz.common.substeps = 0;
  EXPECT_THROW(ZanPredictor{badz}, Error);
  KaraParams badk;
  badk.d_max_offset_m = 0.0;
  EXPECT_THROW(KaraPredictor{badk}, Error);
  try {
    SofPredictor{bad};
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("b = 0"), std::string::npos) << e.what();
  }
}

TEST(SocialForce, PresetsHoldTheConfigValues) {
  EXPECT_EQ(SofParams::thor_tuned().K, 1156.8041061586553);
  EXPECT_EQ(ZanParams::thor_tuned().b_zo, 0.14228878063115163);
  EXPECT_EQ(KaraParams::thor_tuned().obstacle_scale, 48.65617142806604);
  EXPECT_EQ(SofParams::atlas_default().ao, 518.0);
  EXPECT_EQ(KaraParams::atlas_default().N, 4);
}

// Every preset equals ATLAS's method configs (data/atlas_cfg/method_config_*.yaml): `default` for
// atlas_default(), `optimal: thor1` / `thor3` for thor_tuned() / thor3_tuned().
TEST(SocialForce, PresetsEqualTheAtlasMethodConfigs) {
  const std::string cfg = std::string(RHAP_SOURCE_DIR) + "/data/atlas_cfg/method_config_";
  const auto common = [](const YAML::Node& d, const SocialForceCommon& c, const std::string& m) {
    EXPECT_EQ(c.mass_kg, d["m"].as<double>()) << m;
    EXPECT_EQ(c.relaxation_time_s, d["tau"].as<double>()) << m;
    EXPECT_EQ(c.person_radius_m, d["r_i"].as<double>()) << m;
    EXPECT_EQ(c.pair_radius_m, d["r_ij"].as<double>()) << m;
    EXPECT_EQ(c.future_horizon_steps, d["future_horizon"].as<int>()) << m;
  };
  const YAML::Node sof = YAML::LoadFile(cfg + "sof.yaml")["param"];
  const auto check_sof = [](const YAML::Node& n, const SofParams& p, const std::string& m) {
    EXPECT_EQ(p.K, n["K"].as<double>()) << m;
    EXPECT_EQ(p.Ko, n["Ko"].as<double>()) << m;
    EXPECT_EQ(p.a, n["a"].as<double>()) << m;
    EXPECT_EQ(p.ao, n["ao"].as<double>()) << m;
    EXPECT_EQ(p.b, n["b"].as<double>()) << m;
    EXPECT_EQ(p.bo, n["bo"].as<double>()) << m;
  };
  check_sof(sof["default"], SofParams::atlas_default(), "sof default");
  EXPECT_EQ(SofParams::atlas_default().anisotropy_lambda,
            sof["default"]["sf_anisotropic_lambda"].as<double>());
  EXPECT_EQ(SofParams::atlas_default().common.v0_sigma_steps, sof["meta"]["v0_sigma"].as<double>());
  common(sof["default"], SofParams::atlas_default().common, "sof");
  check_sof(sof["optimal"]["thor1"], SofParams::thor_tuned(), "sof thor1");
  check_sof(sof["optimal"]["thor3"], SofParams::thor3_tuned(), "sof thor3");

  const YAML::Node zan = YAML::LoadFile(cfg + "zan.yaml")["param"];
  const auto check_zan = [](const YAML::Node& n, const ZanParams& p, const std::string& m) {
    EXPECT_EQ(p.K, n["K"].as<double>()) << m;
    EXPECT_EQ(p.Ko, n["Ko"].as<double>()) << m;
    EXPECT_EQ(p.a_z, n["a_z"].as<double>()) << m;
    EXPECT_EQ(p.a_zo, n["a_zo"].as<double>()) << m;
    EXPECT_EQ(p.b_z, n["b_z"].as<double>()) << m;
    EXPECT_EQ(p.b_zo, n["b_zo"].as<double>()) << m;
  };
  check_zan(zan["default"], ZanParams::atlas_default(), "zan default");
  common(zan["default"], ZanParams::atlas_default().common, "zan");
  check_zan(zan["optimal"]["thor1"], ZanParams::thor_tuned(), "zan thor1");
  check_zan(zan["optimal"]["thor3"], ZanParams::thor3_tuned(), "zan thor3");

  const YAML::Node kara = YAML::LoadFile(cfg + "kara.yaml")["param"];
  const auto check_kara = [](const YAML::Node& n, const KaraParams& p, const std::string& m) {
    EXPECT_EQ(p.d_max_offset_m, n["d_max"].as<double>()) << m;
    EXPECT_EQ(p.d_mid_offset_m, n["d_mid"].as<double>()) << m;
    EXPECT_EQ(p.d_min_m, n["d_min"].as<double>()) << m;
    EXPECT_EQ(p.k, n["k"].as<double>()) << m;
    EXPECT_EQ(p.obstacle_scale, n["kara_scale"].as<double>()) << m;
  };
  check_kara(kara["default"], KaraParams::atlas_default(), "kara default");
  EXPECT_EQ(KaraParams::atlas_default().N, kara["default"]["N"].as<int>());
  EXPECT_EQ(KaraParams::atlas_default().safe_distance_m, kara["default"]["safe_di"].as<double>());
  common(kara["default"], KaraParams::atlas_default().common, "kara");
  check_kara(kara["optimal"]["thor1"], KaraParams::thor_tuned(), "kara thor1");
  check_kara(kara["optimal"]["thor3"], KaraParams::thor3_tuned(), "kara thor3");

  const YAML::Node cvm = YAML::LoadFile(cfg + "cvm.yaml")["param"];
  EXPECT_EQ(AtlasCvmParams{}.v0_sigma, cvm["meta"]["v0_sigma"].as<double>());
}

TEST(SocialForce, SubstepsConverge) {
  PredictionScene s;
  s.dt_s = 0.4;
  s.people.push_back(walk(1, {0.0, 0.1}, {1.2, 0.0}, s.dt_s));
  s.people.push_back(walk(2, {4.0, -0.1}, {-1.2, 0.0}, s.dt_s));
  SofParams fine, finer;
  fine.common.substeps = 8;
  finer.common.substeps = 16;
  const Prediction a = SofPredictor(fine).predict(s, 5);
  const Prediction b = SofPredictor(finer).predict(s, 5);
  expect_near(a[0][4], b[0][4], 1e-2, "substeps");
}

}  // namespace
}  // namespace rhap::prediction
