#include "rhap/sim/episode.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <functional>
#include <random>
#include <utility>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/distance/primitives.h"
#include "rhap/gp/se2.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/rgbd_sequence.h"
#include "rhap/pipeline/rgbd_front_end.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/sim/perception_eval.h"
#include "rhap/sim/rgbd_renderer.h"
#include "rhap/sim/soak.h"
#include "rhap/sim/social_metrics.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {
namespace {

// The people's unobstructed futures: a copy of the world stepped without the robot, sampled at
// the composite's timesteps from now (present people only: nobody is known before appearing).
distance::Predictions true_futures(const WalkerWorld& world, int steps, double dt_s,
                                   std::vector<int>* ids) {
  distance::Predictions out;
  out.t0_s = world.time_s();
  ids->clear();
  std::vector<size_t> index;
  for (size_t i = 0; i < world.walkers().size(); ++i)
    if (world.walkers()[i].present()) {
      index.push_back(i);
      ids->push_back(world.walkers()[i].id);
      out.people.push_back({{world.walkers()[i].position_m}});
    }
  if (index.empty()) return out;
  WalkerWorld future = world;
  for (int k = 1; k < steps; ++k) {
    future.step(dt_s);
    for (size_t j = 0; j < index.size(); ++j)
      out.people[j].positions_m.push_back(future.walkers()[index[j]].position_m);
  }
  return out;
}

// The scenario's people as walkers (every route point a walker goal): start jitter, delay,
// speed and, for choose_one, the route point drawn from rng.
std::unique_ptr<WalkerWorld> make_walkers(const io::Scenario& sc, const EpisodeParams& ep,
                                          uint64_t seed, const grid::Grid<float, 2>& floor_sdf,
                                          std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec2> walker_goals;
  std::vector<WalkerSpec> specs;
  for (size_t i = 0; i < sc.people.size(); ++i) {
    const io::ScenarioPerson& p = sc.people[i];
    WalkerSpec s;
    s.id = static_cast<int>(i) + 1;
    const double a = 2 * M_PI * unit(rng), r = p.start_jitter_m * std::sqrt(unit(rng));
    s.start_m = p.start_m + r * Vec2(std::cos(a), std::sin(a));
    s.start_delay_s = p.start_delay_s[0] + (p.start_delay_s[1] - p.start_delay_s[0]) * unit(rng);
    s.speed_mps = p.speed_mps[0] + (p.speed_mps[1] - p.speed_mps[0]) * unit(rng);
    std::vector<Vec2> route = p.route_m;
    if (p.choose_one) {
      route = {p.route_m[std::min(p.route_m.size() - 1,
                                  static_cast<size_t>(unit(rng) * p.route_m.size()))]};
    }
    for (const Vec2& g : route) {
      s.route.push_back(static_cast<int>(walker_goals.size()));
      walker_goals.push_back(g);
    }
    specs.push_back(s);
  }
  std::unique_ptr<WalkerWorld> walkers;
  if (!specs.empty()) {
    try {
      WalkerParams wp;
      wp.robot_response = ep.people;
      wp.yield_distance_m = ep.yield_distance_m;
      from_tree(ep.config.walkers, &wp, ep.config.source + ": walkers");
      walkers = std::make_unique<WalkerWorld>(floor_sdf, walker_goals, wp, seed);
      for (size_t i = 0; i < specs.size(); ++i) walkers->add(specs[i]);
    } catch (const Error& e) {
      throw Error(sc.file + ": people: " + e.what());
    }
  }

  return walkers;
}

// The closed loop's pipeline (PipelineParams::hsr_among_people) with the episode's settings.
// Simulated runs charge re-plans by a fixed cost model: the same seed gives the same run on an
// idle and on a loaded machine.
pipeline::PipelineParams pipeline_params(pipeline::PredictionMode mode, const EpisodeParams& ep) {
  pipeline::PipelineParams pp = pipeline::PipelineParams::hsr_among_people();
  pp.mode = mode;
  pp.planner.budget_clock = planning::BudgetClock::kModel;
  pp.planner.candidates = ep.candidates;
  pp.planner.candidate_threads = ep.candidate_threads;
  pp.composite.person.radius_m = ep.planning_person_radius_m;
  pp.composite.radius_growth_mps = ep.radius_growth_mps;
  pp.predictor.use_robot = ep.predictor_robot_factor;
  pp.predictor.speed_prior = ep.speed_prior;
  const EpisodeConfig& c = ep.config;
  from_tree(c.receding_horizon, &pp.planner, c.source + ": receding_horizon");
  from_tree(c.predictor, &pp.predictor, c.source + ": predictor");
  from_tree(c.composite, &pp.composite, c.source + ": composite");
  from_tree(c.tracks, &pp.tracks, c.source + ": tracks");
  return pp;
}

// A base path guess for cold starts: descent of the geodesic distance to the goal's base on the
// floor map, with the robot's clearance (walls between start and goal defeat straight lines).
std::function<std::vector<Vec2>(const Vec2&)> base_path_guess(
    const io::Scenario& sc, const grid::Grid<float, 2>& floor_sdf) {
  NavigationParams robot_nav;
  robot_nav.clearance_m = 0.45;
  robot_nav.approach_radius_m = 0.0;
  robot_nav.approach_clearance_m = 0.0;
  std::shared_ptr<NavigationField> goal_nav;
  try {
    goal_nav = std::make_shared<NavigationField>(floor_sdf, sc.goal_q.head<2>(), robot_nav);
  } catch (const Error& e) {
    throw Error(sc.file + ": goal: " + e.what());
  }
  return [goal_nav](const Vec2& from) {
    std::vector<Vec2> path = {from};
    Vec2 p = from;
    for (int i = 0; i < 4000 && goal_nav->distance_m(p) > 0.1; ++i) {
      p += 0.05 * goal_nav->direction(p);
      if ((p - path.back()).norm() >= 0.25) path.push_back(p);
    }
    path.push_back(goal_nav->goal());
    return path;
  };
}

// The robot tracks its trajectory within the velocity limits: the step towards the trajectory
// at t + dt, base translation limited in the body frame (the limits are body-frame velocities),
// the joints clamped to their mechanical stops (a GP-interpolated target may overshoot a limit).
VecX track(const planning::Trajectory& trajectory, const robot::RobotModel& robot, const VecX& q,
           double t, double dt) {
  const VecX& vmax = robot.limits().velocity_max;
  VecX target;
  trajectory.at(t + dt, &target);
  VecX d = target - q;
  d[2] = gp::se2::wrap_angle(d[2]);
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  double bx = c * d[0] + s * d[1], by = -s * d[0] + c * d[1];
  bx = std::clamp(bx, -vmax[0] * dt, vmax[0] * dt);
  by = std::clamp(by, -vmax[1] * dt, vmax[1] * dt);
  d[0] = c * bx - s * by;
  d[1] = s * bx + c * by;
  for (int j = 2; j < 8; ++j) d[j] = std::clamp(d[j], -vmax[j] * dt, vmax[j] * dt);
  VecX q_next = q + d;
  q_next[2] = gp::se2::wrap_angle(q_next[2]);
  const auto& lim = robot.limits();
  for (int j = 3; j < 8 && lim.lower.size() == 8; ++j)
    q_next[j] = std::clamp(q_next[j], lim.lower[j], lim.upper[j]);
  return q_next;
}

// One replay frame: the robot's spheres, the people, what they were predicted to do and the
// plan ahead (sampled every 0.25 s).
Frame replay_frame(double t, const VecX& q, const robot::RobotModel& robot,
                   const std::vector<Vec3>& centres, const std::vector<Vec2>& people,
                   const pipeline::CycleReport& last, double predictions_dt_s,
                   const io::Scenario& sc, const planning::RecedingHorizonPlanner& planner,
                   const WalkerWorld* walkers) {
  Frame f;
  f.t_s = t;
  f.q = q;
  for (size_t s = 0; s < centres.size(); ++s)
    f.spheres.emplace_back(centres[s].x(), centres[s].y(), robot.spheres()[s].radius_m);
  f.people = people;
  f.predictions_t0_s = last.predictions.t0_s;
  f.predictions_dt_s = predictions_dt_s;
  for (const auto& pr : last.predictions.people) f.predictions.push_back(pr.positions_m);
  for (int g : last.chosen_goals)
    f.chosen_goals.push_back(g >= 0 ? sc.person_goals_m[g] : Vec2(NAN, NAN));
  if (planner.has_trajectory()) {
    const planning::Trajectory& tr = planner.trajectory();
    VecX qq;
    for (double tt = t; tt <= tr.time(tr.size() - 1) + 1e-9; tt += 0.25) {
      tr.at(tt, &qq);
      f.plan.push_back(qq.head<2>());
    }
  }
  if (walkers)
    for (const WalkerState& w : walkers->walkers())
      if (w.present()) f.yielding.push_back(w.yielding ? 1 : 0);
  return f;
}

// RGB-D sensing: the scene as the renderer sees it, the head camera and the front end (people
// → tracks, people-free depth → static map), frame by frame; its quality goes into the metrics.
struct RgbdSensing {
  // A mapped voxel farther than this from every true obstacle is a ghost (surface noise is not).
  static constexpr double kGhostDistance_m = 0.15;
  RenderWorld world;
  PeopleAnimator animator;
  perception::PinholeIntrinsics intrinsics = perception::xtion_640x480();
  std::unique_ptr<pipeline::RgbdFrontEnd> front_end;
  std::unique_ptr<io::RgbdSequenceWriter> log;  // EpisodeParams::record_frames_dir
  double next_frame_s = 0.0;
  std::vector<double> perception_ms, map_ms;

  RgbdSensing(const io::Scenario& sc, const EpisodeParams& ep, const grid::OccupancyGrid3& occ)
      : world(render_world_from_scene(sc.scene)) {
    check(ep.camera_hz > 0.0 && std::isfinite(ep.camera_hz), "episode params",
          "camera_hz must be > 0");
    pipeline::FrontEndParams fp = pipeline::FrontEndParams::mapping(occ.geometry());
    fp.perception.detect_every = ep.detect_every;
    fp.map_from_camera = ep.map_from_camera;
    from_tree(ep.config.perception, &fp.perception, ep.config.source + ": perception");
    from_tree(ep.config.static_map, &fp.map, ep.config.source + ": static_map");
    front_end =
        std::make_unique<pipeline::RgbdFrontEnd>(perception::make_segmenter(ep.backend), fp, &occ);
    if (!ep.record_frames_dir.empty())
      log = std::make_unique<io::RgbdSequenceWriter>(ep.record_frames_dir);
  }

  // Renders the frame at t from the head camera at q, hands it to the pipeline and scores it.
  void frame(double t, const VecX& q, const WalkerWorld* walkers, const EpisodeParams& ep,
             uint64_t seed, const grid::OccupancyGrid3& occ,
             const distance::GridDistanceField3& static_field, pipeline::PredictivePlanner& pipe,
             EpisodeMetrics& m) {
    next_frame_s += 1.0 / ep.camera_hz;
    const std::vector<RenderPerson> bodies =
        walkers ? animator.update(walkers->walkers(), t) : std::vector<RenderPerson>{};
    const perception::RgbdFrame frame =
        render(world, bodies, intrinsics, perception::hsr_head_camera_pose(q, ep.head), t,
               RenderParams{}, seed * 1000003ull + static_cast<uint64_t>(m.camera_frames));
    if (log) log->add(frame, q);
    const pipeline::FrontEndStep step = front_end->process(frame);
    if (step.map_update) {
      map_ms.push_back(step.map_update->timings.total_ms());
      ++m.map_frames;
    }
    if (step.map_changed) {
      int64_t spurious = 0, missing = 0;
      const auto& mapped = front_end->static_map()->occupancy();
      const auto& true_sdf = static_field.values();
      for (int64_t i = 0; i < occ.count(); ++i) {
        spurious += mapped[i] && true_sdf[i] > kGhostDistance_m;
        missing += !mapped[i] && occ[i];
      }
      m.map_spurious_voxels_max = std::max(m.map_spurious_voxels_max, spurious);
      m.map_missing_voxels_max = std::max(m.map_missing_voxels_max, missing);
    }
    pipe.observe(step);
    ++m.camera_frames;
    const perception::PerceptionStep& ps = step.perception;
    perception_ms.push_back(ps.timings.ms("segment") + ps.timings.ms("localize") +
                            ps.timings.ms("track"));
    // How often a locatable person was reported (a track within 0.5 m).
    const std::set<int> locatable = locatable_people(frame, 300);
    for (size_t b = 0; b < bodies.size(); ++b) {
      if (!locatable.count(bodies[b].id)) continue;
      ++m.person_frames_visible;
      for (const perception::PersonTrack& tr : ps.tracks)
        if ((tr.position_m - bodies[b].position_m).norm() <= 0.5) {
          ++m.person_frames_reported;
          break;
        }
    }
  }
};

// Clearances of the robot's spheres to the true scene and to the people (cylinders) at q, and
// the contacts that begin now (in_contact: the robot was touching something a step ago), each
// person contact attributed to whoever closed in (speeds along the line between them). Returns
// whether anything touches; *centres gets the spheres' centres.
bool measure_contacts(const robot::RobotModel& robot, const distance::GridDistanceField3& field,
                      const VecX& q, const std::vector<Vec2>& people,
                      const std::vector<Vec2>& people_v, const Vec2& robot_velocity,
                      double person_radius_m, double person_height_m, bool in_contact,
                      EpisodeMetrics& m, double* nearest_person, std::vector<Vec3>* centres) {
  robot.sphere_centres(q, centres);
  bool contact = false, person_counted = false;
  for (size_t s = 0; s < centres->size(); ++s) {
    const Vec3& c = (*centres)[s];
    const double r = robot.spheres()[s].radius_m;
    const double d_static = field.distance(c) - r;
    m.min_obstacle_clearance_m = std::min(m.min_obstacle_clearance_m, d_static);
    bool hit = d_static < 0.0;
    if (hit && !in_contact) ++m.obstacle_collisions;
    for (size_t j = 0; j < people.size(); ++j) {
      const Vec2& p = people[j];
      const double d = distance::cylinder_distance(
                           VerticalCylinder{p, person_radius_m, person_height_m, 0.0}, c) -
                       r;
      m.min_person_clearance_m = std::min(m.min_person_clearance_m, d);
      *nearest_person = std::min(*nearest_person, d);
      if (d < 0.0) {
        if (!in_contact && !person_counted) {
          person_counted = true;
          ++m.person_collisions;
          const Vec2 n = (p - c.head<2>()).normalized();
          if (robot_velocity.dot(n) > -people_v[j].dot(n))
            ++m.robot_into_person;
          else
            ++m.person_into_robot;
        }
        hit = true;
      }
    }
    contact |= hit;
  }
  return contact;
}

// The robot must start free of obstacles.
void check_start_free(const io::Scenario& sc, const robot::RobotModel& robot,
                      const distance::GridDistanceField3& field) {
  std::vector<Vec3> centres;
  robot.sphere_centres(sc.start_q, &centres);
  for (size_t s = 0; s < centres.size(); ++s) {
    const double d = field.distance(centres[s]);
    check(d >= robot.spheres()[s].radius_m, sc.file,
          "start: the robot starts in collision (sphere " + std::to_string(s) + " clearance " +
              format_number(d - robot.spheres()[s].radius_m) + " m)");
  }
}

// The people present now: positions, velocities and (id, position) as perception would see them.
struct PeopleNow {
  std::vector<Vec2> positions_m, velocities_mps;
  std::vector<std::pair<int, Vec2>> seen;
};

PeopleNow people_now(const WalkerWorld* walkers) {
  PeopleNow now;
  if (!walkers) return now;
  for (const WalkerState& w : walkers->walkers())
    if (w.present()) {
      now.positions_m.push_back(w.position_m);
      now.velocities_mps.push_back(w.velocity_mps);
      now.seen.push_back({w.id, w.position_m});
    }
  return now;
}

// The world: 3-D static field for the robot, 2-D floor field for walkers and the predictor; the
// robot's start checked free in it.
struct StaticWorld {
  grid::OccupancyGrid3 occupancy;
  std::shared_ptr<distance::GridDistanceField3> static_field;
  grid::Grid<float, 2> floor_sdf;
  std::shared_ptr<distance::GridDistanceField2> floor_field;
  std::shared_ptr<robot::MobileManipulator> robot;
};

StaticWorld static_world(const io::Scenario& sc) {
  StaticWorld w{io::rasterise3(sc.scene), nullptr, {}, nullptr, nullptr};
  w.static_field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(w.occupancy));
  w.floor_sdf = distance::signed_distance(grid::collapse_height_band(w.occupancy));
  w.floor_field =
      std::make_shared<distance::GridDistanceField2>(w.floor_sdf, distance::Outside::kFree);
  w.robot = std::make_shared<robot::MobileManipulator>(robot::hsr());
  check_start_free(sc, *w.robot, *w.static_field);
  return w;
}

// What walkers keep clear of: every body sphere, or a disc around the base.
std::vector<Disc> footprint(const robot::RobotModel& robot, const VecX& q, const EpisodeParams& ep,
                            std::vector<Vec3>* centres) {
  std::vector<Disc> out;
  if (!ep.people_see_whole_robot) return {Disc{q.head<2>(), ep.robot_footprint_m}};
  robot.sphere_centres(q, centres);
  for (size_t s = 0; s < centres->size(); ++s)
    out.push_back(Disc{(*centres)[s].head<2>(), robot.spheres()[s].radius_m});
  return out;
}

// What the pipeline's cycles did, counted into the metrics.
struct CycleLog {
  std::vector<double> cycle_ms, plan_ms, charged_ms;
  bool evading = false;
  int last_candidate = -1;
  std::string last_action = "none", last_message;

  void add(const pipeline::CycleReport& r, double t, EpisodeMetrics& m) {
    if (r.plan.solves > 0) charged_ms.push_back(r.plan.charged_ms);
    if (r.plan.action == planning::CycleAction::kEvaded && !evading) ++m.evasions;
    evading = r.plan.evading;
    if (r.plan.chosen_candidate >= 0) last_candidate = r.plan.chosen_candidate;
    ++m.cycles;
    cycle_ms.push_back(r.timings.total_ms());
    if (r.plan.solves > 0) plan_ms.push_back(r.timings.total_ms());
    m.budget_misses += r.plan.budget_missed;
    last_action = planning::to_string(r.plan.action);
    last_message = r.plan.message;
    if (r.plan.action == planning::CycleAction::kStopped) ++m.stops;
    if (r.plan.action == planning::CycleAction::kGoalReached) {
      m.goal_reached = true;
      m.time_to_goal_s = t;
    }
  }
  void finish(EpisodeMetrics& m) const {
    if (!charged_ms.empty()) m.charged_median_ms = median(charged_ms);
    if (!cycle_ms.empty()) {
      m.cycle_median_ms = median(cycle_ms);
      m.cycle_p99_ms = quantile(cycle_ms, 0.99);
    }
    if (!plan_ms.empty()) m.plan_median_ms = median(plan_ms);
  }
  // A replay frame shows what the last cycle did.
  void annotate(Frame* f) const {
    f->evading = evading;
    f->candidate = last_candidate;
    f->action = last_action;
    f->message = last_message;
  }
};

// Perceived positions without a camera: each present person's true position perception_latency_s
// old, dropped with probability perception_dropout, with isotropic Gaussian noise of std
// perception_noise_m (the run's RNG, so a seed gives one sequence).
class PositionSensing {
 public:
  PositionSensing(const EpisodeParams& ep, std::mt19937_64& rng) : ep_(ep), rng_(rng) {}
  // The true (id, position) of the people present at t.
  void add(double t, std::vector<std::pair<int, Vec2>> seen) {
    history_.push_back({t, std::move(seen)});
    while (history_.size() > 1 && history_[1].first <= t - ep_.perception_latency_s + 1e-9)
      history_.pop_front();
  }
  // What perception reports at t (nothing until the latency has passed).
  std::vector<pipeline::PersonObservation> observe(double t) {
    std::vector<pipeline::PersonObservation> obs;
    if (history_.front().first > t - ep_.perception_latency_s + 1e-9) return obs;
    const auto& [ts, seen] = history_.front();
    for (const auto& [id, p] : seen)
      if (unit_(rng_) >= ep_.perception_dropout)
        obs.push_back({id, ts, p + ep_.perception_noise_m * Vec2(gauss_(rng_), gauss_(rng_))});
    return obs;
  }

 private:
  const EpisodeParams& ep_;
  std::mt19937_64& rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::deque<std::pair<double, std::vector<std::pair<int, Vec2>>>> history_;
};

}  // namespace

void EpisodeParams::validate(const std::string& where) const {
  check(backend == "truth" || backend == "dnn" || backend == "hog", where + ".backend",
        "'" + backend + "' must be truth, dnn or hog");
  check_positive(camera_hz, where, "camera_hz");
  check(detect_every >= 1, where, "detect_every must be >= 1");
  check_positive(control_dt_s, where, "control_dt_s");
  check_non_negative(perception_noise_m, where, "perception_noise_m");
  check_non_negative(perception_latency_s, where, "perception_latency_s");
  check(perception_dropout >= 0 && perception_dropout < 1, where,
        "perception_dropout must be in [0, 1)");
  check_positive(base_check_hz, where, "base_check_hz");
  check_positive(whole_body_check_hz, where, "whole_body_check_hz");
  check(std::isfinite(yield_distance_m) && yield_distance_m > 0.05, where,
        "yield_distance_m must be > 0.05 m (the stopping distance)");
  check(candidates >= 1, where, "candidates must be >= 1");
  check(candidate_threads >= 0, where, "candidate_threads must be >= 0 (0: OpenMP setting)");
  check_positive(planning_person_radius_m, where, "planning_person_radius_m");
  check_non_negative(radius_growth_mps, where, "radius_growth_mps");
  speed_prior.validate(where);
  check_positive(robot_footprint_m, where, "robot_footprint_m");
  check_positive(record_period_s, where, "record_period_s");
}

const std::vector<std::string>& EpisodeConfig::section_names() {
  static const std::vector<std::string> names = {"receding_horizon", "predictor", "composite",
                                                 "tracks",           "walkers",   "perception",
                                                 "static_map"};
  return names;
}

const ParamTree* EpisodeConfig::section(const std::string& name) const {
  if (name == "receding_horizon") return &receding_horizon;
  if (name == "predictor") return &predictor;
  if (name == "composite") return &composite;
  if (name == "tracks") return &tracks;
  if (name == "walkers") return &walkers;
  if (name == "perception") return &perception;
  if (name == "static_map") return &static_map;
  return nullptr;
}

ParamTree* EpisodeConfig::section(const std::string& name) {
  return const_cast<ParamTree*>(std::as_const(*this).section(name));
}

void EpisodeConfig::check() const {
  // Each section onto the closed loop's defaults; a value the section's validate() refuses is
  // reported with the file and the section it came from.
  const auto validated = [&](const char* section, const auto& params) {
    try {
      params.validate();
    } catch (const Error& e) {
      throw Error(source + ": " + section + ": " + e.what());
    }
  };
  EpisodeParams ep;
  ep.config = *this;
  const pipeline::PipelineParams pp = pipeline_params(pipeline::PredictionMode::kRhap, ep);
  validated("receding_horizon", pp.planner);
  validated("predictor", pp.predictor);
  validated("composite", pp.composite);
  WalkerParams wp;
  from_tree(walkers, &wp, source + ": walkers");
  validated("walkers", wp);
  pipeline::FrontEndParams fp = pipeline::FrontEndParams::mapping(
      grid::GridGeometry3::make(Vec3i(16, 16, 8), Vec3::Zero(), 0.05));
  from_tree(perception, &fp.perception, source + ": perception");
  from_tree(static_map, &fp.map, source + ": static_map");
  validated("perception", fp.perception);
  validated("static_map", fp.map);
  try {
    pp.tracks.validate("tracks");
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

const char* to_string(Sensing s) { return s == Sensing::kRgbd ? "rgbd" : "oracle"; }

Sensing parse_sensing(const std::string& name) {
  if (name == "oracle") return Sensing::kOracle;
  if (name == "rgbd") return Sensing::kRgbd;
  throw Error("sensing '" + name + "' is unknown; allowed: oracle, rgbd");
}

EpisodeResult run_episode(const io::Scenario& sc, pipeline::PredictionMode mode, uint64_t seed,
                          const EpisodeParams& ep) {
  EpisodeResult result;
  result.scenario = sc.name;
  result.method = pipeline::to_string(mode);
  result.seed = seed;
  std::mt19937_64 rng(seed * 7919 + 17);

  const StaticWorld world = static_world(sc);
  const grid::OccupancyGrid3& occ = world.occupancy;
  const auto& static_field = world.static_field;
  const auto& floor_sdf = world.floor_sdf;
  const auto& floor_field = world.floor_field;
  const auto& robot = world.robot;

  std::unique_ptr<WalkerWorld> walkers = make_walkers(sc, ep, seed, floor_sdf, rng);
  std::vector<Vec3> centres;

  const pipeline::PipelineParams pp = pipeline_params(mode, ep);
  pipeline::PredictivePlanner pipe(robot, static_field, floor_field, sc.person_goals_m, pp);
  try {
    pipe.set_goal(sc.goal_q);
  } catch (const Error& e) {
    throw Error(sc.file + ": goal: " + e.what());
  }

  pipe.set_base_path_guess(base_path_guess(sc, floor_sdf));

  const bool rgbd = ep.sensing == Sensing::kRgbd;
  std::unique_ptr<RgbdSensing> camera;
  if (rgbd) camera = std::make_unique<RgbdSensing>(sc, ep, occ);

  VecX q = sc.start_q, v = VecX::Zero(8);
  const double check_period = 1.0 / (sc.whole_body ? ep.whole_body_check_hz : ep.base_check_hz);
  double next_check = 0.0, next_record = 0.0;
  PositionSensing positions(ep, rng);
  const double walker_radius_m = WalkerParams{}.radius_m;  // the bodies, for the metrics
  std::vector<int> future_ids;
  bool in_contact = false;
  CycleLog log;
  SocialMetrics social(q.head<2>(), ep.control_dt_s);
  Vec2 robot_velocity = Vec2::Zero();  // base, world frame
  pipeline::CycleReport last;
  EpisodeMetrics& m = result.metrics;
  const int steps = static_cast<int>(std::ceil(sc.timeout_s / ep.control_dt_s));
  for (int step = 0; step <= steps; ++step) {
    const double t = step * ep.control_dt_s;
    // People and what perception reports about them.
    const PeopleNow now = people_now(walkers.get());
    const std::vector<Vec2>& people = now.positions_m;
    const std::vector<Vec2>& people_v = now.velocities_mps;
    positions.add(t, now.seen);
    if (rgbd) {
      if (t >= camera->next_frame_s - 1e-9)
        camera->frame(t, q, walkers.get(), ep, seed, occ, *static_field, pipe, m);
    } else if (walkers) {
      pipe.observe(positions.observe(t));
    }

    // The pipeline at the check rate.
    if (t >= next_check - 1e-9 && !m.goal_reached) {
      next_check += check_period;
      if (mode == pipeline::PredictionMode::kTrueFuture && walkers) {
        distance::Predictions futures =
            true_futures(*walkers, pp.composite.num_steps, pp.composite.dt_s, &future_ids);
        pipe.set_true_futures(std::move(futures), future_ids);
      }
      last = pipe.cycle(t, q, v);
      log.add(last, t, m);
    }

    // Metrics at this instant.
    double nearest_person = INFINITY;
    const bool contact = measure_contacts(
        *robot, *static_field, q, people, people_v, robot_velocity, walker_radius_m,
        pp.composite.person.height_m, in_contact, m, &nearest_person, &centres);
    if (contact && !in_contact) ++m.collisions;
    in_contact = contact;
    social.observe(nearest_person);

    if (ep.record && t >= next_record - 1e-9) {
      next_record += ep.record_period_s;
      Frame f = replay_frame(t, q, *robot, centres, people, last, pp.composite.dt_s, sc,
                             pipe.planner(), walkers.get());
      f.collision = contact;
      log.annotate(&f);
      result.frames.push_back(std::move(f));
    }
    if (m.goal_reached) break;

    const double dt = ep.control_dt_s;
    const VecX q_next =
        pipe.planner().has_trajectory() ? track(pipe.planner().trajectory(), *robot, q, t, dt) : q;
    m.path_length_m += (q_next.head<2>() - q.head<2>()).norm();
    robot_velocity = (q_next.head<2>() - q.head<2>()) / dt;
    social.move(q_next.head<2>());
    v = gp::se2::body_velocity(q, q_next, dt);
    q = q_next;
    if (walkers) walkers->step(dt, footprint(*robot, q, ep, &centres));
  }
  // Social-navigation metrics over the run.
  social.finish(&m);
  if (walkers)
    for (const WalkerState& w : walkers->walkers()) m.forced_yields += w.forced_yields;
  log.finish(m);
  m.replans = pipe.planner().replans();
  m.recoveries = pipe.planner().recoveries();
  result.cycle_ms = log.cycle_ms;
  if (camera && !camera->perception_ms.empty())
    m.perception_median_ms = median(camera->perception_ms);
  if (camera && !camera->map_ms.empty()) m.map_median_ms = median(camera->map_ms);
  return result;
}

// ---- The soak run (soak.h): the closed loop above, goal to goal without end. ----

void SoakParams::validate() const {
  const std::string where = "SoakParams";
  check(std::isfinite(minutes) && minutes > 0.0 && minutes <= 24.0 * 60.0, where,
        "minutes = " + format_number(minutes) + " must lie in (0, 1440]");
  check(people >= 0 && people <= 64, where,
        "people = " + std::to_string(people) + " must lie in [0, 64]");
  check(max_exceptions >= 0, where, "max_exceptions must be >= 0");
  if (!person_goals_m.empty())
    check(person_goals_m.size() >= static_cast<size_t>(people), where,
          std::to_string(person_goals_m.size()) + " goals for " + std::to_string(people) +
              " people: each person starts at a goal of its own");
}

std::vector<Vec2> soak_goals() {
  return {{-3.0, 1.6}, {3.0, 1.6},  {-3.0, -1.6}, {3.0, -1.6},
          {0.0, 1.6},  {0.0, -1.6}, {-1.2, 0.7},  {1.2, -0.7}};
}

uint64_t resident_memory_bytes() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident)) return 0;
  return pages_resident * static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
}

SoakReport run_soak(const io::Scenario& sc, const SoakParams& params, const EpisodeParams& ep,
                    const std::function<void(const SoakMinute&)>& progress) {
  params.validate();
  ep.validate();
  SoakReport report;
  report.rss_start_bytes = resident_memory_bytes();
  Stopwatch wall;
  std::mt19937_64 rng(params.seed * 7919 + 17);
  const std::vector<Vec2> goals =
      params.person_goals_m.empty() ? soak_goals() : params.person_goals_m;
  check(goals.size() >= static_cast<size_t>(params.people), sc.file,
        "the soak run needs a goal per person to start at");

  const StaticWorld world = static_world(sc);
  const grid::OccupancyGrid3& occ = world.occupancy;
  const auto& static_field = world.static_field;
  const auto& floor_sdf = world.floor_sdf;
  const auto& floor_field = world.floor_field;
  const auto& robot = world.robot;

  // People: each starts at its own goal and walks to random other goals forever.
  std::unique_ptr<WalkerWorld> walkers;
  if (params.people > 0) {
    try {
      WalkerParams wp;
      wp.robot_response = ep.people;
      wp.yield_distance_m = ep.yield_distance_m;
      from_tree(ep.config.walkers, &wp, ep.config.source + ": walkers");
      walkers = std::make_unique<WalkerWorld>(floor_sdf, goals, wp, params.seed);
      for (int i = 0; i < params.people; ++i) {
        WalkerSpec spec;
        spec.id = i + 1;
        spec.start_m = goals[static_cast<size_t>(i)];
        walkers->add(spec);  // route empty: random goals forever
      }
    } catch (const Error& e) {
      throw Error(sc.file + ": soak people: " + e.what());
    }
  }

  const pipeline::PipelineParams pp = pipeline_params(params.mode, ep);
  pipeline::PredictivePlanner pipe(robot, static_field, floor_field, goals, pp);
  // The robot's two ends: start → goal, then back, and so on.
  io::Scenario ends[2] = {sc, sc};
  ends[1].goal_q = sc.start_q;
  ends[1].start_q = sc.goal_q;
  int leg = 0;
  const auto aim = [&](int which) {
    try {
      pipe.set_goal(ends[which].goal_q);
    } catch (const Error& e) {
      throw Error(sc.file + ": goal: " + e.what());
    }
    pipe.set_base_path_guess(base_path_guess(ends[which], floor_sdf));
  };
  aim(leg);

  const bool rgbd = ep.sensing == Sensing::kRgbd;
  EpisodeParams camera_ep = ep;
  camera_ep.record_frames_dir.clear();
  std::unique_ptr<RgbdSensing> camera;
  if (rgbd) camera = std::make_unique<RgbdSensing>(sc, camera_ep, occ);

  VecX q = sc.start_q, v = VecX::Zero(8);
  const double check_period = 1.0 / (sc.whole_body ? ep.whole_body_check_hz : ep.base_check_hz);
  double next_check = 0.0;
  PositionSensing positions(ep, rng);
  const double walker_radius_m = WalkerParams{}.radius_m;
  std::vector<Vec3> centres;
  bool in_contact = false;
  EpisodeMetrics m;  // what the camera and the contacts count into
  const double total_s = params.minutes * 60.0;
  const int64_t steps = static_cast<int64_t>(std::ceil(total_s / ep.control_dt_s));
  SoakMinute minute;
  minute.minute = 1;
  std::vector<double> cycle_ms, frame_ms;
  int arrivals_before = 0;
  bool middle_taken = false;
  const auto close_minute = [&](double t) {
    minute.simulated_s = t;
    minute.cycles = static_cast<int>(cycle_ms.size());
    if (!cycle_ms.empty()) {
      minute.cycle_median_ms = median(cycle_ms);
      minute.cycle_p99_ms = quantile(cycle_ms, 0.99);
      minute.cycle_max_ms = *std::max_element(cycle_ms.begin(), cycle_ms.end());
    }
    if (!frame_ms.empty()) minute.frame_median_ms = median(frame_ms);
    minute.rss_bytes = resident_memory_bytes();
    int arrivals = 0;
    if (walkers)
      for (const WalkerState& w : walkers->walkers()) arrivals += w.goals_reached;
    minute.person_arrivals = arrivals - arrivals_before;
    arrivals_before = arrivals;
    report.cycles += minute.cycles;
    report.nan += minute.nan;
    report.exceptions += minute.exceptions;
    report.stops += minute.stops;
    report.robot_arrivals += minute.robot_arrivals;
    report.person_arrivals += minute.person_arrivals;
    report.minutes.push_back(minute);
    if (progress) progress(minute);
    const int next = minute.minute + 1;
    minute = SoakMinute{};
    minute.minute = next;
    cycle_ms.clear();
    frame_ms.clear();
  };
  const auto finite = [](const VecX& x) { return x.allFinite(); };

  for (int64_t step = 0; step <= steps; ++step) {
    const double t = static_cast<double>(step) * ep.control_dt_s;
    if (!middle_taken && t >= 0.5 * total_s) {
      report.rss_middle_bytes = resident_memory_bytes();
      middle_taken = true;
    }
    const PeopleNow now = people_now(walkers.get());
    const std::vector<Vec2>& people = now.positions_m;
    const std::vector<Vec2>& people_v = now.velocities_mps;
    positions.add(t, now.seen);
    bool held = false;  // an exception this step: the robot holds still
    try {
      if (rgbd) {
        if (t >= camera->next_frame_s - 1e-9) {
          Stopwatch sw;
          camera->frame(t, q, walkers.get(), ep, params.seed, occ, *static_field, pipe, m);
          frame_ms.push_back(sw.elapsed_ms());
          ++report.camera_frames;
        }
      } else if (walkers) {
        pipe.observe(positions.observe(t));
      }
      if (t >= next_check - 1e-9) {
        next_check += check_period;
        Stopwatch sw;
        const pipeline::CycleReport r = pipe.cycle(t, q, v);
        cycle_ms.push_back(sw.elapsed_ms());
        if (r.plan.action == planning::CycleAction::kStopped) ++minute.stops;
        if (pipe.planner().has_trajectory()) {
          const planning::Trajectory& tr = pipe.planner().trajectory();
          bool ok = true;
          for (int k = 0; k < tr.size() && ok; ++k) ok = finite(tr.states[k]);
          if (!ok) ++minute.nan;
        }
        for (const auto& person : r.predictions.people)
          for (const Vec2& p : person.positions_m)
            if (!p.allFinite()) {
              ++minute.nan;
              break;
            }
        if (r.plan.action == planning::CycleAction::kGoalReached) {
          ++minute.robot_arrivals;
          leg = 1 - leg;
          aim(leg);
        }
      }
    } catch (const std::exception&) {
      ++minute.exceptions;
      held = true;
      if (minute.exceptions + report.exceptions > params.max_exceptions) throw;
    }
    double nearest_person = INFINITY;
    const bool contact =
        measure_contacts(*robot, *static_field, q, people, people_v, Vec2::Zero(), walker_radius_m,
                         pp.composite.person.height_m, in_contact, m, &nearest_person, &centres);
    if (contact && !in_contact) ++report.collisions;
    in_contact = contact;

    const double dt = ep.control_dt_s;
    const VecX q_next = !held && pipe.planner().has_trajectory()
                            ? track(pipe.planner().trajectory(), *robot, q, t, dt)
                            : q;
    if (!finite(q_next)) {
      ++minute.nan;
    } else {
      v = gp::se2::body_velocity(q, q_next, dt);
      q = q_next;
    }
    if (!finite(v)) {
      ++minute.nan;
      v = VecX::Zero(v.size());
    }
    if (walkers) walkers->step(dt, footprint(*robot, q, ep, &centres));
    report.simulated_s = t;
    if (t + 1e-9 >= 60.0 * minute.minute || step == steps) close_minute(t);
  }
  if (!middle_taken) report.rss_middle_bytes = resident_memory_bytes();
  report.rss_end_bytes = resident_memory_bytes();
  report.wall_s = wall.elapsed_ms() / 1000.0;
  return report;
}

}  // namespace rhap::sim
