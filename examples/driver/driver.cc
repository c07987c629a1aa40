// rhap_driver: the integrated framework on a recorded RGB-D log, as a robot integration runs it,
// without the simulator. Per camera frame: segmentation → person positions → tracks and the
// static map (pipeline/rgbd_front_end.h) → predictions → composite fields → a receding-horizon
// plan (pipeline/predictive_planner.h), from the robot's logged configuration. The scenario file
// gives the known scene (the static map's prior), the robot's goal and the people's goals.
//
//   rhap_driver --scenario SCENARIO.yaml --frames LOG_DIR [--backend truth|dnn|hog]
//               [--method none|cvm|rhap] [--json]
//
// A log comes from a robot (io/rgbd_sequence.h documents the folder) or from
// `rhap sim --scenario NAME --method rhap --seeds 1 --sensing rgbd --record-frames LOG_DIR`.
// Replaying a log is open loop: the robot's configuration comes from the log, and the printed
// plans are what the pipeline would have commanded at each frame.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/gp/se2.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/rgbd_sequence.h"
#include "rhap/io/scenario.h"
#include "rhap/pipeline/predictive_planner.h"
#include "rhap/pipeline/rgbd_front_end.h"
#include "rhap/robot/registry.h"

namespace {

using namespace rhap;

struct Options {
  std::string scenario, frames, backend = "truth", method = "rhap";
  bool json = false;
};

int run(const Options& o) {
  const io::Scenario sc = io::read_scenario(o.scenario);
  const io::RgbdSequenceReader log(o.frames);
  // The known scene: the planner's 3-D field, the predictor's 2-D floor field, the map's prior.
  const grid::OccupancyGrid3 occ = io::rasterise3(sc.scene);
  auto static_field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  auto floor_field = std::make_shared<distance::GridDistanceField2>(
      distance::signed_distance(grid::collapse_height_band(occ)), distance::Outside::kFree);
  const auto robot = robot::make_robot("hsr");

  pipeline::PipelineParams pp = pipeline::PipelineParams::hsr_among_people();
  pp.mode = pipeline::parse_prediction_mode(o.method);
  check(pp.mode != pipeline::PredictionMode::kTrueFuture, "--method",
        "true-future needs a simulator; use none, cvm or rhap");
  pipeline::PredictivePlanner planner(robot, static_field, floor_field, sc.person_goals_m, pp);
  planner.set_goal(sc.goal_q);
  pipeline::RgbdFrontEnd front_end(perception::make_segmenter(o.backend),
                                   pipeline::FrontEndParams::mapping(occ.geometry()), &occ);

  nlohmann::json cycles = nlohmann::json::array();
  int plans = 0, stops = 0, map_changes = 0;
  VecX q_prev;
  double t_prev = 0.0;
  for (int i = 0; i < log.size(); ++i) {
    const io::RgbdRecord rec = log.read(i);
    const double t = rec.frame.stamp_s();
    check(rec.robot_q.size() == robot->dof(), o.frames,
          "frame " + std::to_string(i) + " logs " + std::to_string(rec.robot_q.size()) +
              " robot joint values; the HSR has " + std::to_string(robot->dof()));
    const pipeline::FrontEndStep step = front_end.process(rec.frame);
    map_changes += step.map_changed;
    planner.observe(step);
    // Body-frame velocity from the logged configurations.
    const VecX v = i > 0 && t > t_prev ? gp::se2::body_velocity(q_prev, rec.robot_q, t - t_prev)
                                       : VecX(VecX::Zero(robot->dof()));
    q_prev = rec.robot_q;
    t_prev = t;
    const pipeline::CycleReport r = planner.cycle(t, rec.robot_q, v);
    plans += r.plan.solves > 0;
    stops += r.plan.action == planning::CycleAction::kStopped;
    cycles.push_back({{"t_s", t},
                      {"tracks", step.observations.size()},
                      {"predicted_people", r.predictions.people.size()},
                      {"action", planning::to_string(r.plan.action)},
                      {"message", r.plan.message},
                      {"cycle_ms", r.timings.total_ms()}});
    if (!o.json)
      std::printf("t %6.2f s  tracks %zu  %-14s %s\n", t, step.observations.size(),
                  planning::to_string(r.plan.action), r.plan.message.c_str());
  }
  if (o.json) {
    std::cout << nlohmann::json{{"scenario", sc.name},
                                {"frames", log.size()},
                                {"map_changes", map_changes},
                                {"replans", plans},
                                {"stops", stops},
                                {"cycles", cycles}}
                     .dump(2)
              << "\n";
  } else {
    std::printf("%s: %d frames, %d static-map changes, %d cycles with a re-plan, %d stops\n",
                sc.name.c_str(), log.size(), map_changes, plans, stops);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run rhap's pipeline on a recorded RGB-D log (no simulator)"};
  Options o;
  app.add_option("--scenario", o.scenario, "scenario YAML: scene, robot goal, people's goals")
      ->required();
  app.add_option("--frames", o.frames, "log folder (frames.csv + PNGs, io/rgbd_sequence.h)")
      ->required();
  app.add_option("--backend", o.backend, "segmentation back-end: truth, dnn or hog")
      ->capture_default_str();
  app.add_option("--method", o.method, "prediction: none, cvm or rhap")->capture_default_str();
  app.add_flag("--json", o.json, "print JSON");
  try {
    app.parse(argc, argv);
    return run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const Error& e) {
    std::cerr << "rhap_driver: " << e.what() << "\n";
    return 2;
  }
}
