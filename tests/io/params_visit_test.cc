// Every params struct's parameter list (visit): written as YAML and read back onto the defaults it
// gives the same tree, for non-default values and every name of every choice; a key the struct
// does not have is refused naming it; the list kinds (integers, names, uint64) and the new choice
// names refuse bad text naming the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/core/params.h"
#include "rhap/graph/levenberg_marquardt.h"
#include "rhap/grid/connectivity.h"
#include "rhap/io/params_yaml.h"
#include "rhap/perception/camera.h"
#include "rhap/perception/clear_mot.h"
#include "rhap/perception/depth_gate.h"
#include "rhap/perception/dnn_segmenter.h"
#include "rhap/perception/hog_segmenter.h"
#include "rhap/perception/static_map.h"
#include "rhap/pipeline/predictive_planner.h"
#include "rhap/pipeline/rgbd_front_end.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/diagnosis.h"
#include "rhap/prediction/evaluate.h"
#include "rhap/prediction/forecast_metrics.h"
#include "rhap/prediction/geodesic.h"
#include "rhap/prediction/goals.h"
#include "rhap/prediction/protocol.h"
#include "rhap/prediction/social_force.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/point_robot.h"
#include "rhap/sim/episode.h"
#include "rhap/sim/experiment.h"
#include "rhap/sim/perceived_walkers.h"
#include "rhap/sim/perception_eval.h"
#include "rhap/sim/perception_sequences.h"
#include "rhap/sim/person_body.h"
#include "rhap/sim/rgbd_renderer.h"
#include "rhap/sim/walker_dataset.h"
#include "support/param_trees.h"

namespace rhap::io {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  return test::write_params_file("visit_" + name, text);
}

using test::expect_same;

// The error message of reading `text` (section `name`) onto a P, or "" when none.
template <class P>
std::string refusal(const std::string& name, const std::string& text, const std::string& file) {
  const std::string path = write_file(file, text);
  try {
    P p{};
    from_tree(params_section(read_params_yaml(path, {name}), name), &p, path + ": " + name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// p written as section `name`, read back onto a default P: the same tree. The same file with one
// key more is refused, naming the key.
template <class P>
P round_trip(const P& p, const std::string& name, const std::string& file = "") {
  const std::string tag = file.empty() ? name : file;
  const ParamTree tree = to_tree(p);
  const std::string path = write_file(tag, params_to_yaml(name, tree));
  P back{};
  from_tree(params_section(read_params_yaml(path, {name}), name), &back, path);
  expect_same(to_tree(back), tree, name);
  // The text written again is the text read.
  EXPECT_EQ(params_to_yaml(name, to_tree(back)), params_to_yaml(name, tree)) << name;

  ParamTree extra = tree;
  extra.entries.push_back({"no_such_key", "1", "", nullptr});
  const std::string message = refusal<P>(name, params_to_yaml(name, extra), tag + "_unknown");
  EXPECT_NE(message.find(name + ": unknown key 'no_such_key'; allowed: "), std::string::npos)
      << message;
  EXPECT_NE(message.find(::testing::TempDir()), std::string::npos) << message;
  return back;
}

void expect_contains(const std::string& message, const std::string& fragment) {
  EXPECT_NE(message.find(fragment), std::string::npos)
      << "'" << message << "' lacks '" << fragment << "'";
}

TEST(ParamsVisit, RobotsRoundTrip) {
  robot::PointRobotParams point;
  point.dim = 3;
  point.radius_m = 0.25;
  point.name = "disc";
  const robot::PointRobotParams p = round_trip(point, "point_robot");
  EXPECT_EQ(p.dim, 3);
  EXPECT_EQ(p.name, "disc");
  round_trip(robot::PointRobotParams{}, "point_robot", "point_robot_default");  // name ""

  robot::PlanarArmParams arm;
  arm.link_lengths_m = {0.3, 0.45};
  arm.spheres_per_link = 3;
  arm.sphere_radius_m = 0.07;
  EXPECT_EQ(round_trip(arm, "planar_arm").link_lengths_m, (std::vector<double>{0.3, 0.45}));

  robot::MobileManipulatorParams mm = robot::hsr().params();
  mm.has_lift = false;
  mm.reverse_lift = true;
  const robot::MobileManipulatorParams m = round_trip(mm, "mobile_manipulator");
  EXPECT_FALSE(m.has_lift);
  EXPECT_TRUE(m.reverse_lift);
  EXPECT_EQ(m.name, mm.name);
}

TEST(ParamsVisit, GaussNewtonRoundTripsEveryLinearSolver) {
  for (graph::LinearSolverType t :
       {graph::LinearSolverType::kAuto, graph::LinearSolverType::kBanded,
        graph::LinearSolverType::kSparse, graph::LinearSolverType::kDense}) {
    graph::GnParams gn;
    gn.linear_solver = t;
    gn.max_iterations = 7;
    gn.absolute_decrease_tol = 1e-9;
    const std::string name = std::string("gauss_newton_") + graph::to_string(t);
    EXPECT_EQ(round_trip(gn, "gauss_newton", name).linear_solver, t);
  }
}

TEST(ParamsVisit, PredictionParamsRoundTrip) {
  prediction::EvaluationParams eval;
  eval.horizons_s = {0.4, 1.2};
  eval.windows_per_horizon = true;
  eval.predict_each_horizon = true;
  eval.shard_index = 2;
  eval.shard_count = 5;
  eval.forecast_scores.k = 6;
  const prediction::EvaluationParams e = round_trip(eval, "evaluation");
  EXPECT_EQ(e.horizons_s, eval.horizons_s);
  EXPECT_EQ(e.forecast_scores.k, 6);

  round_trip(prediction::AtlasCvmParams{2.25}, "atlas_cvm");
  round_trip(prediction::GeodesicParams{0.05, 0.3}, "geodesic");
  round_trip(prediction::DiagnosisParams{3.0, 0.25, 1.0 / 3.0}, "diagnosis");
  round_trip(prediction::ForecastScoreParams{1, 0.05, 0.0}, "forecast_scores");
  prediction::GoalMapParams goals;
  goals.goal_fraction = 0.4;
  goals.semantic_relative_weight = 2.5;
  round_trip(goals, "goals");
}

TEST(ParamsVisit, SocialForceRoundTripsEveryChoice) {
  using prediction::GoalSource;
  using prediction::PointObstacleChoice;
  using prediction::VelocityWindow;
  const VelocityWindow windows[] = {VelocityWindow::kGaussian, VelocityWindow::kLinear,
                                    VelocityWindow::kLast};
  const GoalSource sources[] = {GoalSource::kNone, GoalSource::kExtrapolated,
                                GoalSource::kSceneGoals};
  const PointObstacleChoice choices[] = {PointObstacleChoice::kNearestCentre,
                                         PointObstacleChoice::kNearestSurface};
  for (int i = 0; i < 3; ++i) {
    prediction::SofParams sof = prediction::SofParams::thor_tuned();
    sof.common.v0_window = windows[i];
    sof.common.goal_source = sources[i];
    sof.common.point_obstacle_choice = choices[i % 2];
    sof.anisotropy_front_heavy = true;
    const prediction::SofParams s = round_trip(sof, "sof", "sof" + std::to_string(i));
    EXPECT_EQ(s.common.v0_window, windows[i]);
    EXPECT_EQ(s.common.goal_source, sources[i]);
    EXPECT_EQ(s.common.point_obstacle_choice, choices[i % 2]);
  }
  prediction::ZanParams zan = prediction::ZanParams::thor3_tuned();
  zan.common.substeps = 4;
  EXPECT_EQ(round_trip(zan, "zan").common.substeps, 4);
  prediction::KaraParams kara = prediction::KaraParams::thor_tuned();
  kara.N = 2;
  EXPECT_EQ(round_trip(kara, "kara").N, 2);
}

TEST(ParamsVisit, ProtocolRoundTripsEveryChoiceAndTheEarliestOrigin) {
  using prediction::Completeness;
  using prediction::Resampling;
  using prediction::Smoothing;
  // NaN (the dataset's earliest sample) is written "earliest" and read back as NaN.
  const prediction::ProtocolParams atlas = prediction::ProtocolParams::atlas();
  EXPECT_NE(params_to_yaml("protocol", to_tree(atlas)).find("grid_origin_s: earliest"),
            std::string::npos);
  EXPECT_TRUE(std::isnan(round_trip(atlas, "protocol", "protocol_atlas").grid_origin_s));
  round_trip(prediction::ProtocolParams::atlas_causal(), "protocol", "protocol_causal");

  const Smoothing smoothings[] = {Smoothing::kNone, Smoothing::kCentred, Smoothing::kCausal};
  for (int i = 0; i < 3; ++i) {
    prediction::ProtocolParams p;
    p.smoothing = smoothings[i];
    p.resampling = i % 2 ? Resampling::kLinear : Resampling::kAtlasBins;
    p.completeness = i % 2 ? Completeness::kAgent : Completeness::kWindow;
    p.grid_origin_s = 12.5 + i;
    p.horizon_steps = {3, 7};
    const prediction::ProtocolParams back =
        round_trip(p, "protocol", "protocol" + std::to_string(i));
    EXPECT_EQ(back.smoothing, p.smoothing);
    EXPECT_EQ(back.resampling, p.resampling);
    EXPECT_EQ(back.completeness, p.completeness);
    EXPECT_EQ(back.grid_origin_s, 12.5 + i);
    EXPECT_EQ(back.horizon_steps, (std::vector<int>{3, 7}));
  }
}

TEST(ParamsVisit, PipelineRoundTripsEveryMode) {
  pipeline::FrontEndParams fe =
      pipeline::FrontEndParams::mapping(perception::default_static_map_geometry());
  fe.map.tile_voxels = 4;
  const pipeline::FrontEndParams f = round_trip(fe, "front_end");
  EXPECT_TRUE(f.map_from_camera);
  EXPECT_EQ(f.map.tile_voxels, 4);
  EXPECT_EQ(f.map.floor_band.z_min_m, fe.map.floor_band.z_min_m);

  for (pipeline::PredictionMode m :
       {pipeline::PredictionMode::kNone, pipeline::PredictionMode::kCvm,
        pipeline::PredictionMode::kRhap, pipeline::PredictionMode::kTrueFuture}) {
    pipeline::PipelineParams p = pipeline::PipelineParams::hsr_among_people();
    p.mode = m;
    p.observation_steps = 5;
    const pipeline::PipelineParams back =
        round_trip(p, "pipeline", std::string("pipeline_") + pipeline::to_string(m));
    EXPECT_EQ(back.mode, m);
    EXPECT_EQ(back.observation_steps, 5);
    EXPECT_EQ(back.planner.planner.qc, p.planner.planner.qc);
  }
}

TEST(ParamsVisit, SimulationParamsRoundTrip) {
  sim::WalkerDatasetParams data;
  data.walkers = 4;
  data.walker.robot_response = sim::RobotResponse::kIgnore;
  EXPECT_EQ(round_trip(data, "walker_dataset").walker.robot_response, sim::RobotResponse::kIgnore);

  sim::ExperimentParams experiment;
  experiment.modes = {pipeline::PredictionMode::kTrueFuture, pipeline::PredictionMode::kNone,
                      pipeline::PredictionMode::kCvm, pipeline::PredictionMode::kRhap};
  experiment.sensings = {sim::Sensing::kRgbd, sim::Sensing::kOracle};
  experiment.seeds = 3;
  experiment.episode.people = sim::RobotResponse::kGiveWay;
  const sim::ExperimentParams x = round_trip(experiment, "experiment");
  EXPECT_EQ(x.modes, experiment.modes);
  EXPECT_EQ(x.sensings, experiment.sensings);
  EXPECT_EQ(x.episode.people, sim::RobotResponse::kGiveWay);
  experiment.modes.clear();  // "[]"
  EXPECT_TRUE(round_trip(experiment, "experiment", "experiment_empty").modes.empty());

  sim::EpisodeParams episode;
  episode.sensing = sim::Sensing::kRgbd;
  episode.backend = "hog";
  episode.head.tilt_down_rad = 0.2;
  episode.people = sim::RobotResponse::kYieldLate;
  episode.record = true;
  const sim::EpisodeParams ep = round_trip(episode, "episode");
  EXPECT_EQ(ep.sensing, sim::Sensing::kRgbd);
  EXPECT_EQ(ep.backend, "hog");
  EXPECT_EQ(ep.head.tilt_down_rad, 0.2);

  sim::PerceptionEvalParams pe;
  pe.seed = std::numeric_limits<uint64_t>::max();
  pe.mot.match_threshold_m = 0.3;
  EXPECT_EQ(round_trip(pe, "perception_eval").seed, std::numeric_limits<uint64_t>::max());

  for (sim::SequenceCamera c : {sim::SequenceCamera::kRobot, sim::SequenceCamera::kStatic}) {
    sim::PerceivedWalkersParams pw;
    pw.camera = c;
    pw.backend = "dnn";
    pw.seed = 42;
    const sim::PerceivedWalkersParams back =
        round_trip(pw, "perceived_walkers", std::string("perceived_walkers_") + to_string(c));
    EXPECT_EQ(back.camera, c);
    EXPECT_EQ(back.seed, 42u);
  }

  round_trip(sim::RenderParams::exact(), "render", "render_exact");
  sim::DepthNoiseParams depth;
  depth.max_range_m = 4.5;
  round_trip(depth, "depth_noise");
  sim::RgbParams rgb;
  rgb.antialias = false;
  rgb.noise_sigma = 0.0;
  round_trip(rgb, "rgb");
  sim::BodyParams body;
  body.stride_length_m = 1.25;
  round_trip(body, "body");
  perception::HeadCamera head;
  head.pan_rad = -0.3;
  round_trip(head, "head");
}

TEST(ParamsVisit, PerceptionParamsRoundTrip) {
  round_trip(perception::ClearMotParams{0.75}, "clear_mot");
  perception::DepthGateParams gate;
  gate.min_core_pixels = 30;
  round_trip(gate, "depth_gate");
  perception::DnnSegmenterParams dnn;
  dnn.model_dir = "/tmp/models";
  dnn.depth_gate.band_m = 0.3;
  const perception::DnnSegmenterParams d = round_trip(dnn, "dnn");
  EXPECT_EQ(d.model_dir, "/tmp/models");
  EXPECT_EQ(d.depth_gate.band_m, 0.3);
  perception::HogSegmenterParams hog;
  hog.upscale = 1.5;
  hog.group_threshold = 1;
  round_trip(hog, "hog");
  grid::ComponentFilterParams filter;
  filter.min_voxels = int64_t{1} << 40;
  EXPECT_EQ(round_trip(filter, "component_filter").min_voxels, int64_t{1} << 40);
}

TEST(ParamsVisit, UnknownNestedKeysAreRefusedNamingThePath) {
  expect_contains(refusal<pipeline::FrontEndParams>(
                      "front_end", "front_end:\n  map:\n    tile_voxel: 3\n", "nested_map"),
                  "front_end.map: unknown key 'tile_voxel'");
  expect_contains(
      refusal<prediction::SofParams>("sof", "sof:\n  common: {mas_kg: 70}\n", "nested_sof"),
      "sof.common: unknown key 'mas_kg'");
  expect_contains(
      refusal<sim::EpisodeParams>("episode", "episode:\n  record_frames_dir: /tmp\n", "left_out"),
      "episode: unknown key 'record_frames_dir'");
}

TEST(ParamsVisit, NewChoiceNamesRefuseOthersNamingTheKey) {
  const auto protocol = [](const std::string& text, const std::string& file) {
    return refusal<prediction::ProtocolParams>("protocol", "protocol:\n" + text, file);
  };
  expect_contains(
      protocol("  smoothing: gaussian\n", "smoothing"),
      "protocol.smoothing: smoothing 'gaussian' is unknown; use none, centred or causal");
  expect_contains(protocol("  resampling: atlas\n", "resampling"),
                  "protocol.resampling: resampling 'atlas' is unknown; use bins or linear");
  expect_contains(protocol("  completeness: person\n", "completeness"),
                  "protocol.completeness: completeness 'person' is unknown; use window or agent");
  expect_contains(protocol("  grid_origin_s: first\n", "origin"),
                  "protocol.grid_origin_s: 'first' is not a time in seconds or earliest");
  expect_contains(protocol("  horizon_steps: [4, 8.5]\n", "horizons"),
                  "protocol.horizon_steps: '8.5' is not an integer");
  expect_contains(protocol("  horizon_steps: 4\n", "horizons_scalar"),
                  "protocol.horizon_steps: '4' is not a list of integers");

  const auto sof = [](const std::string& text, const std::string& file) {
    return refusal<prediction::SofParams>("sof", "sof:\n  common:\n" + text, file);
  };
  expect_contains(sof("    v0_window: constant\n", "window"),
                  "sof.common.v0_window: velocity window 'constant' is unknown; use gaussian, "
                  "linear or last");
  expect_contains(sof("    goal_source: goals\n", "source"),
                  "sof.common.goal_source: goal source 'goals' is unknown");
  expect_contains(sof("    point_obstacle_choice: nearest\n", "choice"),
                  "sof.common.point_obstacle_choice: point obstacle choice 'nearest' is unknown");

  expect_contains(refusal<sim::PerceivedWalkersParams>(
                      "perceived_walkers", "perceived_walkers:\n  camera: fixed\n", "camera"),
                  "perceived_walkers.camera: camera 'fixed' is unknown; use robot or static");
  expect_contains(
      refusal<sim::ExperimentParams>("experiment", "experiment:\n  modes: [rhap, gp]\n", "modes"),
      "experiment.modes: prediction mode 'gp'");
  expect_contains(
      refusal<sim::ExperimentParams>("experiment", "experiment:\n  sensings: rgbd\n", "sensings"),
      "experiment.sensings: 'rgbd' is not a list of names");
  expect_contains(refusal<sim::PerceptionEvalParams>("perception_eval",
                                                     "perception_eval:\n  seed: -1\n", "seed"),
                  "perception_eval.seed: '-1' is not an integer >= 0");
}

TEST(ParamsVisit, TheListAndUnsignedKindsParseExactlyAndRefuseBadText) {
  EXPECT_EQ(parse_param_uint64("18446744073709551615", "w"), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(parse_param_uint64("0", "w"), 0u);
  for (const char* bad : {"", "-1", "+1", " 1", "1e3", "1.0", "18446744073709551616", "x"}) {
    try {
      parse_param_uint64(bad, "cfg.seed");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      expect_contains(e.what(), std::string("cfg.seed: '") + bad + "' is not an integer >= 0");
    }
  }

  EXPECT_EQ(parse_param_int_list("[4, 8,12 ]", "w"), (std::vector<int>{4, 8, 12}));
  EXPECT_TRUE(parse_param_int_list("[]", "w").empty());
  EXPECT_TRUE(parse_param_int_list("[ ]", "w").empty());
  EXPECT_EQ(format_param_list(std::vector<int>{-3, 0, 2147483647}), "[-3, 0, 2147483647]");
  for (const char* bad : {"4", "[4, x]", "[4,, 5]", "[, 4]", "[4, 2147483648]", "(4)"}) {
    try {
      parse_param_int_list(bad, "cfg.steps");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      expect_contains(e.what(), "cfg.steps: '");
    }
  }

  EXPECT_EQ(parse_param_name_list("[rhap,  true-future]", "w"),
            (std::vector<std::string>{"rhap", "true-future"}));
  EXPECT_EQ(format_param_name_list({"a", "b"}), "[a, b]");
  EXPECT_EQ(format_param_name_list({}), "[]");
  for (const char* bad : {"rhap", "[rhap, ]", "[, rhap]", "[rhap"}) {
    try {
      parse_param_name_list(bad, "cfg.modes");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      expect_contains(e.what(), std::string("cfg.modes: '") + bad + "' is not a list of names");
    }
  }
}

}  // namespace
}  // namespace rhap::io
