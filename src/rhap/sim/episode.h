#pragma once
// One simulated run of a scenario with one prediction mode and one seed: walkers (walkers.h) move
// goal to goal and give way to the robot only at close range; a perception stand-in reports their
// positions at 20 Hz with noise, latency and dropouts; the pipeline (tracks → predictions →
// composite fields → receding-horizon planner) runs at the check rate; the robot tracks the
// trajectory it is handed within its velocity limits at the control rate. Metrics per run, and
// optionally frames for the replay.
#include <cstdint>
#include <string>
#include <vector>

#include "rhap/core/params.h"
#include "rhap/io/scenario.h"
#include "rhap/perception/camera.h"
#include "rhap/pipeline/predictive_planner.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {

// How the pipeline learns where people are.
enum class Sensing {
  kOracle,  // true positions with noise, latency and dropouts (the stand-in below)
  kRgbd,    // rendered head-camera frames → segmentation back-end → positions → tracks
};
const char* to_string(Sensing s);
// "oracle" | "rgbd" (rhap::Error otherwise).
Sensing parse_sensing(const std::string& name);

// A parameter file's sections (core/params.h; rhap sim --config) that a run applies last, over
// its own settings and the options: only the keys they hold change.
struct EpisodeConfig {
  ParamTree receding_horizon;       // planning::RecedingHorizonParams (its planner included)
  ParamTree predictor;              // prediction::GpPredictorParams
  ParamTree composite;              // distance::CompositeParams of the predicted fields
  ParamTree tracks;                 // prediction::TrackParams of the pipeline's person tracks
  ParamTree walkers;                // sim::WalkerParams of the simulated people
  ParamTree perception;             // perception::PersonPerceptionParams (rgbd sensing)
  ParamTree static_map;             // perception::StaticMapParams but the geometry (rgbd sensing)
  std::string source = "--config";  // where the sections came from (a file), for messages
  // Applies every section onto the closed loop's defaults and validates them: rhap::Error naming
  // source, section and key (call before any run).
  void check() const;
  // The sections by name (receding_horizon … static_map), and the one called `name` (null for
  // another name).
  static const std::vector<std::string>& section_names();
  ParamTree* section(const std::string& name);
  const ParamTree* section(const std::string& name) const;
};

struct EpisodeParams {
  Sensing sensing = Sensing::kOracle;
  // kRgbd: the HSR head camera (xtion_640x480) renders at camera_hz; the back-end ("truth",
  // "dnn", "hog") segments every detect_every-th frame; tracks (perception/person_tracker.h)
  // are the observations. Frames are processed in simulated time (no latency added).
  std::string backend = "truth";
  double camera_hz = 10.0;
  int detect_every = 1;
  perception::HeadCamera head;
  // kRgbd: the static map (perception/static_map.h) is seeded with the scene and updated from the
  // people-free depth of every segmented frame; the planner and the predictor use it (metrics
  // and walkers keep the true scene).
  bool map_from_camera = true;
  double control_dt_s = 0.05;         // robot control and world step
  double perception_noise_m = 0.03;   // σ per axis of reported positions
  double perception_latency_s = 0.1;  // a report at t shows the person at t − latency
  double perception_dropout = 0.05;   // probability that a report is missing
  double base_check_hz = 10.0;        // check rate for base goals (release: 10 Hz)
  double whole_body_check_hz = 5.0;   // ... for arm and whole-body goals (release: 5 Hz)
  // How people respond to the robot (walkers.h): the paper's participants walk their route and
  // only brake for a robot in their way (kYieldLate); kGiveWay: they also step around it;
  // kIgnore: they do not see it.
  RobotResponse people = RobotResponse::kYieldLate;
  double yield_distance_m = 0.5;  // kYieldLate: braking starts this close (surfaces)
  int candidates = 4;             // re-plan initialisations (receding_horizon.h)
  int candidate_threads = 0;      // ... optimised on this many threads (0: OpenMP setting)
  // The person cylinder the planner keeps out of (distance/predicted_people.h): radius, and its
  // growth with prediction time (the paper's growing volume; 0.1 m/s measured best of 0, 0.05,
  // 0.1, 0.2: docs/results.md). Metrics and walkers use the walkers' own radius.
  double planning_person_radius_m = 0.3;
  double radius_growth_mps = 0.1;
  // rhap: the predicted person keeps ε_r from the robot's current position (the paper's robot
  // factor). Off: people like the paper's participants do not step around the robot, and a
  // prediction that has them do so lets the planner stand in their way (docs/results.md).
  bool predictor_robot_factor = false;
  // rhap: people come into view already setting off; until their history shows their own speed
  // they walk towards 1.3 m/s (prediction/speed_prior.h; the paper's preset has none).
  prediction::SpeedPriorParams speed_prior;
  bool people_see_whole_robot = true;  // people give way to every body sphere (false: base disc)
  double robot_footprint_m = 0.3;      // radius of the base disc (people_see_whole_robot false)
  bool record = false;                 // keep frames for the replay
  // kRgbd: also write every rendered camera frame, with the robot's configuration, to this folder
  // (io/rgbd_sequence.h; empty: none), a log a robot driver can replay (examples/driver/).
  std::string record_frames_dir;
  EpisodeConfig config;  // a parameter file's sections, applied last
  double record_period_s = 0.2;

  // Throws rhap::Error naming `where` and the field (config sections: EpisodeConfig::check).
  void validate(const std::string& where = "episode") const;
  // Left out: the camera log folder (an output path) and config (parameter trees, not values).
  template <class V>
  void visit(V& v) {
    v.choice(
        "sensing", sensing, [](Sensing s) { return to_string(s); }, parse_sensing,
        "oracle or rgbd: how the pipeline learns where people are");
    v.field("backend", backend, "rgbd: segmentation back-end, truth, dnn or hog");
    v.field("camera_hz", camera_hz, "rgbd: head camera frame rate");
    v.field("detect_every", detect_every, "rgbd: segment every detect_every-th frame");
    v.group("head", head, "rgbd: the HSR head camera's mounting");
    v.field("map_from_camera", map_from_camera,
            "rgbd: update the static map from people-free depth");
    v.field("control_dt_s", control_dt_s, "robot control and world step");
    v.field("perception_noise_m", perception_noise_m, "σ per axis of reported positions");
    v.field("perception_latency_s", perception_latency_s,
            "a report at t shows the person at t − latency");
    v.field("perception_dropout", perception_dropout, "probability that a report is missing");
    v.field("base_check_hz", base_check_hz, "check rate for base goals");
    v.field("whole_body_check_hz", whole_body_check_hz, "... for arm and whole-body goals");
    v.choice(
        "people", people, [](RobotResponse r) { return to_string(r); }, parse_robot_response,
        "give-way, yield-late or ignore: how people respond to the robot");
    v.field("yield_distance_m", yield_distance_m, "yield-late: braking starts this close");
    v.field("candidates", candidates, "re-plan initialisations");
    v.field("candidate_threads", candidate_threads,
            "... optimised on this many threads (0: OpenMP)");
    v.field("planning_person_radius_m", planning_person_radius_m,
            "the person cylinder the planner keeps out of: radius ...");
    v.field("radius_growth_mps", radius_growth_mps, "... and its growth with prediction time");
    v.field("predictor_robot_factor", predictor_robot_factor,
            "rhap: predicted people keep ε_r from the robot");
    v.group("speed_prior", speed_prior, "rhap: a short history walks towards 1.3 m/s");
    v.field("people_see_whole_robot", people_see_whole_robot,
            "people give way to every body sphere (false: the base disc)");
    v.field("robot_footprint_m", robot_footprint_m, "radius of the base disc");
    v.field("record", record, "keep frames for the replay");
    v.field("record_period_s", record_period_s, "time between recorded frames");
  }
};

// Social-navigation metrics (as SocNavBench / Arena-Rosnav report them). The distance to a person
// is the clearance between the robot's body spheres and the person cylinder; the proxemic zones
// (Hall) are intimate < 0.45 m, personal 0.45–1.2 m, social 1.2–3.6 m, as shares of the run's
// control steps.
struct EpisodeMetrics {
  int collisions = 0;  // contact onsets: robot sphere inside a person or an obstacle
  int person_collisions = 0;
  int robot_into_person = 0;  // ... of those, the robot closing faster than the person
  int person_into_robot = 0;  // ... the person closing faster (or the robot standing)
  int obstacle_collisions = 0;
  int forced_yields = 0;  // a walker braked for the robot in its way (onsets, walkers.h)
  double mean_person_distance_m = NAN;  // mean over steps with people present of the clearance
  double intimate_share = 0.0, personal_share = 0.0, social_share = 0.0;
  double path_irregularity_rad_per_m = 0.0;    // Σ |change of the base's heading of motion| / path
  double jerk_mean_mps3 = 0.0;                 // mean ‖d³p/dt³‖ of the base position
  int evasions = 0;                            // times the robot turned to an evasion waypoint
  double min_person_clearance_m = INFINITY;    // min over time of (sphere–cylinder distance)
  double min_obstacle_clearance_m = INFINITY;  // min over time of (static SDF − sphere radius)
  bool goal_reached = false;
  double time_to_goal_s = NAN;
  double path_length_m = 0.0;  // base path
  int replans = 0, recoveries = 0, stops = 0, cycles = 0, budget_misses = 0;
  double charged_median_ms = 0.0;  // re-planning cycles: the budget clock's charge (median)
  double cycle_median_ms = 0.0, cycle_p99_ms = 0.0;  // whole pipeline cycle
  double plan_median_ms = 0.0;                       // re-planning cycles only
  // kRgbd sensing: frames, how often a visible person was reported, median perception time.
  int camera_frames = 0;
  int person_frames_visible = 0;        // Σ over frames of locatable people (perception_eval.h)
  int person_frames_reported = 0;       // ... of those, matched by a track within 0.5 m
  double perception_median_ms = 0.0;    // render excluded: segmentation + positions + tracking
  int map_frames = 0;                   // frames integrated into the static map
  int64_t map_spurious_voxels_max = 0;  // max over time: mapped > 0.15 m from any true obstacle
  int64_t map_missing_voxels_max = 0;   // max over time: occupied in the scene, free in the map
  double map_median_ms = 0.0;           // static map update (rays, filter, SDF, floor EDT)
};

struct Frame {
  double t_s = 0.0;
  VecX q;                     // robot configuration
  std::vector<Vec3> spheres;  // x, y, radius of each body sphere (top view)
  std::vector<Vec2> people;   // true person positions (present ones)
  double predictions_t0_s = 0.0;
  double predictions_dt_s = 0.5;
  std::vector<std::vector<Vec2>> predictions;  // composited positions per tracked person
  std::vector<Vec2> chosen_goals;              // rhap: the MAP goal per tracked person (NaN: none)
  std::vector<Vec2> plan;                      // the planned base path (every 0.25 s)
  bool collision = false;
  std::vector<int> yielding;  // per present person: 1 while braking for the robot
  bool evading = false;       // the robot follows an evasion plan
  int candidate = -1;         // the re-plan candidate last adopted (receding_horizon.h)
  std::string action;         // the pipeline's last cycle action
  std::string message;        // ... and what it said
};

struct EpisodeResult {
  std::string scenario, method;
  uint64_t seed = 0;
  EpisodeMetrics metrics;
  std::vector<Frame> frames;     // when recorded
  std::vector<double> cycle_ms;  // wall-clock time of every pipeline cycle (benchmarks)
};

// Throws rhap::Error naming the scenario file for a robot starting in collision, a person spawned
// in collision or a goal inside an obstacle.
EpisodeResult run_episode(const io::Scenario& scenario, pipeline::PredictionMode mode,
                          uint64_t seed, const EpisodeParams& params = {});

}  // namespace rhap::sim
