#include "rhap/prediction/gp_predictor.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "rhap/core/error.h"
#include "rhap/distance/primitives.h"
#include "rhap/planning/avoidance_factor.h"
#include "rhap/planning/gp_problem.h"
#include "rhap/prediction/geodesic.h"
#include "rhap/prediction/speed_trend.h"
#include "rhap/prediction/turn_trend.h"
#include "rhap/robot/point_robot.h"

namespace rhap::prediction {
namespace {

// The scene's obstacles as one field: min(d_map(p), min_j ‖p − c_j‖ − r_j).
class SceneObstacleField final : public distance::DistanceField2 {
 public:
  SceneObstacleField(std::shared_ptr<const distance::DistanceField2> map,
                     const std::vector<PointObstacle>& points)
      : map_(std::move(map)), points_(points) {}
  double distance(const Vec2& p_m, Vec2* J_d_p) const override {
    double best = INFINITY;
    Vec2 J = Vec2::Zero();
    if (map_) best = map_->distance(p_m, J_d_p ? &J : nullptr);
    for (const PointObstacle& o : points_) {
      Vec2 Jo;
      const double d = distance::ball_distance(Disc{o.centre_m, o.radius_m}, p_m, &Jo);
      if (d < best) {
        best = d;
        J = Jo;
      }
    }
    if (J_d_p) *J_d_p = std::isfinite(best) ? J : Vec2::Zero();
    return best;
  }
  bool empty() const { return !map_ && points_.empty(); }

 private:
  std::shared_ptr<const distance::DistanceField2> map_;
  std::vector<PointObstacle> points_;
};

// Moves p out of an obstacle along the field's gradient to clearance_m beyond its surface;
// false when that does not reach free space.
bool snap_to_free(const distance::DistanceField2& field, Vec2* p, double clearance_m = 0.3) {
  for (int it = 0; it < 20; ++it) {
    Vec2 J;
    const double d = field.distance(*p, &J);
    if (d >= clearance_m) return true;
    if (!(J.squaredNorm() > 0.0)) return d >= 0.0;
    *p += (clearance_m - d + 0.02) * J.normalized();
  }
  return field.distance(*p, nullptr) >= 0.0;
}

}  // namespace

GpPredictorParams GpPredictorParams::paper_oxford_ihm() {
  GpPredictorParams p;
  p.qc = 0.2;
  p.use_calibrated_intention = false;
  p.blend = false;
  p.max_goal_hypotheses = 1;
  p.speed_steps = 1;
  p.speed_prior.full_history_s = 0.0;
  p.speed_trend.tau_s = 0.0;
  p.turn_trend.tau_s = 0.0;
  return p;
}

GpPredictorParams GpPredictorParams::paper_thor() {
  GpPredictorParams p = paper_oxford_ihm();
  p.qc = 0.05;
  return p;
}

void GpPredictorParams::validate() const {
  const std::string where = "GpPredictorParams";
  const auto positive = [&](double v, const char* what) { check_positive(v, where, what); };
  const auto non_negative = [&](double v, const char* what) { check_non_negative(v, where, what); };
  positive(qc, "qc");
  non_negative(obstacle_epsilon_m, "obstacle_epsilon_m");
  non_negative(route_obstacle_epsilon_m, "route_obstacle_epsilon_m");
  positive(obstacle_sigma, "obstacle_sigma");
  non_negative(robot_epsilon_m, "robot_epsilon_m");
  positive(robot_sigma, "robot_sigma");
  positive(start_sigma, "start_sigma");
  positive(goal_sigma, "goal_sigma");
  non_negative(goal_velocity_sigma, "goal_velocity_sigma");
  positive(support_dt_s, "support_dt_s");
  positive(max_duration_s, "max_duration_s");
  non_negative(min_speed_mps, "min_speed_mps");
  non_negative(arrival_radius_m, "arrival_radius_m");
  non_negative(max_goal_bearing_rad, "max_goal_bearing_rad");
  check(max_intervals >= 1, where, "max_intervals must be >= 1");
  check(check_inter >= 0, where, "check_inter must be >= 0");
  check(velocity_steps >= 1, where, "velocity_steps must be >= 1");
  check(speed_steps >= 1, where, "speed_steps must be >= 1");
  non_negative(goal_radius_m, "goal_radius_m");
  check(max_goal_hypotheses >= 1, where, "max_goal_hypotheses must be >= 1");
  check(std::isfinite(min_hypothesis_probability) && min_hypothesis_probability >= 0.0 &&
            min_hypothesis_probability <= 1.0,
        where, "min_hypothesis_probability must be in [0, 1]");
  positive(path_dt_s, "path_dt_s");
  intention.validate(where + ".intention");
  hypotheses.validate(where + ".hypotheses");
  check(std::isfinite(discovered_none_prior) && discovered_none_prior >= 0.0 &&
            discovered_none_prior <= 1.0,
        where, "discovered_none_prior must be in [0, 1]");
  speed_prior.validate(where);
  speed_trend.validate(where);
  turn_trend.validate(where);
  lm.validate();
}

Vec2 PersonPrediction::position_at(double t_s) const {
  if (path.positions_m.empty()) return start_m;
  return path.at(t_s);
}

GpPredictor::GpPredictor(GpPredictorParams params) : params_(std::move(params)) {
  params_.validate();
}

void GpPredictor::solve(const PredictionScene& scene, const distance::DistanceField2* obstacles,
                        PersonPrediction& person, PredictedHypothesis& h, double duration_s,
                        double horizon_s) const {
  const bool to_goal = h.goal_index >= 0;
  const Vec2 goal = h.goal_m;
  const int intervals =
      std::clamp(static_cast<int>(std::ceil(duration_s / params_.support_dt_s - 1e-9)), 1,
                 params_.max_intervals);
  const double dt = duration_s / intervals;
  const int n = intervals + 1;
  const MatX Qc = params_.qc * MatX::Identity(2, 2);

  // Initial guess: a straight line at constant velocity (to the goal, or along v_now).
  planning::Trajectory& traj = h.trajectory;
  traj.t0_s = scene.t_now_s;
  traj.dt_s = dt;
  traj.base = robot::BaseType::kVector;
  traj.Qc = Qc;
  const Vec2 v_line = to_goal ? Vec2((goal - person.start_m) / duration_s) : person.velocity_mps;
  traj.states.resize(n);
  const double route_length = to_goal ? GoalGeodesics::length(h.route_m) : 0.0;
  for (int k = 0; k < n; ++k) {
    VecX s(4);
    if (to_goal && h.route_m.size() >= 2 && route_length > 0.0) {
      // Along the walking path at constant speed.
      double left = route_length * k / (n - 1);
      size_t j = 1;
      while (j + 1 < h.route_m.size() && left > (h.route_m[j] - h.route_m[j - 1]).norm()) {
        left -= (h.route_m[j] - h.route_m[j - 1]).norm();
        ++j;
      }
      const Vec2 seg = h.route_m[j] - h.route_m[j - 1];
      const Vec2 u = seg.norm() > 0.0 ? Vec2(seg.normalized()) : Vec2::Zero().eval();
      s << h.route_m[j - 1] + u * std::min(left, seg.norm()), u * (route_length / duration_s);
    } else {
      s << person.start_m + v_line * (k * dt), v_line;
    }
    traj.states[k] = s;
  }

  // The factor graph.
  auto person_model = std::make_shared<robot::PointRobot>(2, 0.0);
  std::shared_ptr<const distance::DistanceField2> shared_obstacles(
      obstacles, [](const distance::DistanceField2*) {});
  auto field = std::make_shared<distance::StaticTimedField<2>>(shared_obstacles);
  const double epsilon = to_goal && h.route_m.size() > 2 ? params_.route_obstacle_epsilon_m
                                                         : params_.obstacle_epsilon_m;
  const planning::ObstacleCostParams obstacle{epsilon, params_.obstacle_sigma};
  std::shared_ptr<const planning::MovingPoint<2>> robot;
  if (params_.use_robot && !scene.robot_positions_m.empty()) {
    std::vector<double> times;
    for (size_t k = 0; k < scene.robot_positions_m.size(); ++k)
      times.push_back(scene.t_now_s + static_cast<double>(k) * scene.dt_s);
    robot = std::make_shared<planning::MovingPoint<2>>(times, scene.robot_positions_m);
  }
  planning::GpProblem<2> problem(person_model, n, scene.t_now_s, dt, Qc);
  problem.prior(0, person.start_m, person.velocity_mps, params_.start_sigma, params_.start_sigma);
  if (to_goal) {
    problem.prior(n - 1, goal, Vec2::Zero(), params_.goal_sigma, params_.goal_velocity_sigma);
  }
  if (obstacles) problem.obstacles(field, obstacle, params_.check_inter, 1);
  if (robot) {
    problem.extra([&](int k, double t_k) {
      std::vector<std::shared_ptr<const graph::Factor>> out;
      if (k >= 1)
        out.push_back(std::make_shared<planning::AvoidanceFactor<2>>(
            k, person_model, robot, t_k, params_.robot_epsilon_m, params_.robot_sigma));
      return out;
    });
  }
  const graph::FactorGraph graph = problem.build();
  graph::Values values(traj.states);
  h.solve = graph::solve_lm(graph, &values, params_.lm);
  traj.states = values.vars();

  // The path, sampled from t_now over the horizon (the person stays at the goal after T).
  h.path.t0_s = scene.t_now_s;
  h.path.dt_s = params_.path_dt_s;
  const int samples = static_cast<int>(std::ceil(horizon_s / params_.path_dt_s - 1e-9)) + 1;
  h.path.positions_m.resize(samples);
  VecX q;
  for (int k = 0; k < samples; ++k) {
    traj.at(scene.t_now_s + std::min(k * params_.path_dt_s, traj.duration_s()), &q);
    h.path.positions_m[k] = Vec2(q[0], q[1]);
  }
  if (params_.keep_free) keep_in_free_space(h.path.positions_m, obstacles);
}

namespace {

// v_now (mean step velocity over velocity_steps) into out.velocity_mps; returns s̄ (mean step
// speed over speed_steps). A person still setting off walks on faster than observed
// (speed_prior.h): v_now keeps its direction at ŝ. A standing one stays standing.
double observe_motion(const GpPredictorParams& P, const std::vector<Vec2>& x, double dt_s,
                      PersonPrediction& out) {
  if (x.size() < 2) return 0.0;
  const int m = std::min<int>(P.velocity_steps, static_cast<int>(x.size()) - 1);
  out.velocity_mps = (x.back() - x[x.size() - 1 - m]) / (m * dt_s);
  const int ms = std::min<int>(P.speed_steps, static_cast<int>(x.size()) - 1);
  double mean_speed = 0.0;
  for (int j = 0; j < ms; ++j) mean_speed += (x[x.size() - 1 - j] - x[x.size() - 2 - j]).norm();
  mean_speed /= ms * dt_s;
  const double v = out.velocity_mps.norm();
  const double history_s = static_cast<double>(x.size() - 1) * dt_s;
  if (v >= P.min_speed_mps && history_s < P.speed_prior.full_history_s) {
    mean_speed = prior_adjusted_speed(mean_speed, history_s, P.speed_prior);
    out.velocity_mps *= mean_speed / v;
  }
  return mean_speed;
}

// The hypotheses to solve: (goal index into scene.goals_m or −1 for none, weight), where each
// goal is (moved out of an obstacle) and its walking path.
struct GoalChoice {
  std::vector<std::pair<int, double>> chosen;
  std::map<int, Vec2> goal_at;
  std::map<int, std::vector<Vec2>> route_of;  // walking paths (geodesic.h)
};

// The candidate goals (not within arrival_radius_m; inside an obstacle: moved out, or skipped by
// the paper's intention) into out.candidate_goals, with their free positions and priors.
void candidate_goals(const GpPredictorParams& P, const PredictionScene& scene,
                     const distance::DistanceField2* obstacles, const std::string& where,
                     PersonPrediction& out, std::vector<Vec2>* goals, std::vector<double>* prior) {
  check(scene.goal_prior.empty() || scene.goal_prior.size() == scene.goals_m.size(), where,
        "goal_prior must be empty or have one value per goal");
  for (size_t k = 0; k < scene.goals_m.size(); ++k) {
    const Vec2& g = scene.goals_m[k];
    check(g.allFinite(), where, "goal " + std::to_string(k) + " is not finite");
    if ((g - out.start_m).norm() < P.arrival_radius_m) {
      ++out.goals_too_close;
      continue;
    }
    Vec2 free_g = g;
    if (obstacles && obstacles->distance(g, nullptr) < 0.0) {
      ++out.goals_in_obstacles;
      if (!P.use_calibrated_intention || !snap_to_free(*obstacles, &free_g)) continue;
    }
    out.candidate_goals.push_back(static_cast<int>(k));
    goals->push_back(free_g);
    prior->push_back(scene.goal_prior.empty() ? 1.0 : scene.goal_prior[k]);
  }
}

// Calibrated intention: p(g_k | O) and p(none | O) (bearings to each goal's walking path when
// there are paths), then the max_goal_hypotheses most probable goals above
// min_hypothesis_probability and within max_goal_bearing_rad, and none.
void calibrated_choice(const GpPredictorParams& P, const PredictionScene& scene,
                       const std::vector<Vec2>& x, const distance::DistanceField2* obstacles,
                       const std::vector<Vec2>& goals, const std::vector<double>& prior,
                       PersonPrediction& out, GoalChoice& c) {
  GoalHypothesisParams hp = P.hypotheses;
  if (scene.goals_discovered) hp.none_prior = P.discovered_none_prior;
  std::vector<std::vector<Vec2>> routes;
  if (P.use_walking_paths && obstacles && scene.goal_paths) {
    // Bearings to the first leg of each goal's walking path, from the mean heading.
    double heading = 0.0;
    const bool moving = mean_heading(x, scene.dt_s, P.hypotheses.history_steps,
                                     P.hypotheses.min_speed_mps, &heading);
    std::vector<double> bearings;
    for (const Vec2& g : goals) {
      routes.push_back(scene.goal_paths->path(out.start_m, g));
      const Vec2 d = routes.back()[1] - routes.back()[0];
      if (moving) bearings.push_back(wrap_angle(std::atan2(d.y(), d.x()) - heading));
    }
    out.posterior = goal_posterior(bearings, goals.size(), prior, hp);
  } else {
    out.posterior = goal_posterior(x, scene.dt_s, goals, prior, hp);
  }
  out.intention = out.posterior.bearings;
  std::vector<int> order(goals.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return out.posterior.goal[a] > out.posterior.goal[b]; });
  for (int k : order) {
    if (static_cast<int>(c.chosen.size()) >= P.max_goal_hypotheses) break;
    const double p = out.posterior.goal[k];
    if (p < P.min_hypothesis_probability || p <= 0.0) break;
    if (std::abs(out.intention.mean_relative_bearing_rad.empty()
                     ? 0.0
                     : out.intention.mean_relative_bearing_rad[k]) > P.max_goal_bearing_rad) {
      if (c.chosen.empty()) out.goal_refused_bearing = true;
      continue;
    }
    c.chosen.emplace_back(out.candidate_goals[k], p);
    c.goal_at[out.candidate_goals[k]] = goals[k];
    if (!routes.empty()) c.route_of[out.candidate_goals[k]] = routes[k];
  }
  if (out.posterior.none > 0.0 || c.chosen.empty()) c.chosen.emplace_back(-1, out.posterior.none);
}

GoalChoice choose_hypotheses(const GpPredictorParams& P, const PredictionScene& scene,
                             const std::vector<Vec2>& x, const distance::DistanceField2* obstacles,
                             const std::string& where, PersonPrediction& out) {
  GoalChoice c;
  if (P.use_goals && !scene.goals_m.empty()) {
    std::vector<Vec2> goals;
    std::vector<double> prior;
    candidate_goals(P, scene, obstacles, where, out, &goals, &prior);
    double prior_sum = 0.0;
    for (double p : prior) prior_sum += p;
    if (!goals.empty() && prior_sum > 0.0 && P.use_calibrated_intention) {
      calibrated_choice(P, scene, x, obstacles, goals, prior, out, c);
    } else if (!goals.empty() && prior_sum > 0.0) {
      // The paper's softmax intention: the MAP goal alone, when its posterior is high enough.
      out.intention = IntentionRecogniser(P.intention).estimate(x, scene.dt_s, goals, prior);
      if (out.intention.has_goal() &&
          std::abs(out.intention.mean_relative_bearing_rad[out.intention.goal_index]) >
              P.max_goal_bearing_rad) {
        out.goal_refused_bearing = true;
      } else if (out.intention.has_goal()) {
        c.chosen.emplace_back(out.candidate_goals[out.intention.goal_index], 1.0);
        c.goal_at[c.chosen.back().first] = goals[out.intention.goal_index];
      }
    }
  }
  if (c.chosen.empty()) c.chosen.emplace_back(-1, 1.0);
  // Most probable first; without the blend only the most probable one is solved.
  std::stable_sort(c.chosen.begin(), c.chosen.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  if (!P.blend) c.chosen.resize(1);
  return c;
}

// Ends a walking path radius_m before its goal point (keeping at least a tenth of it); returns
// the path's length and moves *goal to its new end.
double trim_route(std::vector<Vec2>& route, double radius_m, Vec2* goal) {
  double length = GoalGeodesics::length(route);
  const double cut = std::min(radius_m, 0.9 * length);
  if (cut <= 0.0) return length;
  double left = cut;
  while (route.size() > 2 && (route.back() - route[route.size() - 2]).norm() <= left) {
    left -= (route.back() - route[route.size() - 2]).norm();
    route.pop_back();
  }
  const Vec2 a = route[route.size() - 2];
  Vec2& b = route.back();
  b = a + (b - a) * (1.0 - left / (b - a).norm());
  *goal = b;
  return length - cut;
}

// path(t) ← path(t_0 + w(t − t_0)) on the path's own spacing, for t − t_0 in [0, horizon_s].
void retime(SampledPath& path, const SpeedTrend& trend, double horizon_s) {
  const SampledPath solved = path;
  const int samples = static_cast<int>(std::ceil(horizon_s / path.dt_s - 1e-9)) + 1;
  path.positions_m.resize(samples);
  for (int k = 0; k < samples; ++k)
    path.positions_m[k] = solved.at(solved.t0_s + trend.warped_s(k * path.dt_s));
}

}  // namespace

PersonPrediction GpPredictor::predict_person(const PredictionScene& scene, size_t person,
                                             double horizon_s) const {
  const std::string where = name() + "::predict_person";
  check(person < scene.people.size(), where, "person index out of range");
  check(std::isfinite(scene.dt_s) && scene.dt_s > 0.0, where, "scene.dt_s must be > 0");
  check(std::isfinite(scene.t_now_s), where, "scene.t_now_s must be finite");
  check(std::isfinite(horizon_s) && horizon_s >= 0.0, where, "horizon_s must be finite, >= 0");
  const ObservedTrack& track = scene.people[person];
  const std::string who = where + ": person " + std::to_string(track.id);
  const std::vector<Vec2>& x = track.positions_m;
  check(!x.empty(), who, "has no observed positions");
  for (const Vec2& p : x) check(p.allFinite(), who, "has a non-finite observed position");
  for (const Vec2& r : scene.robot_positions_m)
    check(r.allFinite(), where, "a robot position is not finite");

  PersonPrediction out;
  out.id = track.id;
  out.start_m = x.back();
  out.path.t0_s = scene.t_now_s;
  out.path.positions_m = {out.start_m};
  const double mean_speed = observe_motion(params_, x, scene.dt_s, out);
  if (x.size() < 2 || out.velocity_mps.norm() < params_.min_speed_mps || horizon_s == 0.0) {
    out.mode = PersonPrediction::Mode::kStationary;
    return out;
  }
  std::unique_ptr<SceneObstacleField> scene_obstacles;
  if (params_.use_map && (scene.obstacles || !scene.point_obstacles.empty()))
    scene_obstacles = std::make_unique<SceneObstacleField>(scene.obstacles, scene.point_obstacles);
  const distance::DistanceField2* obstacles = scene_obstacles.get();

  GoalChoice choice = choose_hypotheses(params_, scene, x, obstacles, where, out);
  double total = 0.0;
  for (const auto& c : choice.chosen) total += c.second;
  if (!(total > 0.0)) {
    for (auto& c : choice.chosen) c.second = 1.0;
    total = static_cast<double>(choice.chosen.size());
  }
  // A speed change still under way (only with a full history: a short one is the speed prior's)
  // re-times every path; the paths are solved far enough ahead for w(horizon).
  const bool full_history =
      static_cast<double>(x.size() - 1) * scene.dt_s >= params_.speed_prior.full_history_s;
  const SpeedTrend trend =
      full_history ? observe_speed_trend(x, scene.dt_s, params_.min_speed_mps, params_.speed_trend)
                   : SpeedTrend();
  const double turn_rate_radps =
      full_history ? observe_turn_rate(x, scene.dt_s, params_.turn_trend) : 0.0;
  const double solve_horizon_s =
      trend.active()
          ? std::ceil(trend.warped_s(horizon_s) / params_.path_dt_s - 1e-9) * params_.path_dt_s
          : horizon_s;
  for (const auto& [goal, weight] : choice.chosen) {
    PredictedHypothesis h;
    h.goal_index = goal;
    h.probability = weight / total;
    double duration_s = solve_horizon_s;
    if (goal >= 0) {
      h.goal_m = choice.goal_at.at(goal);
      const auto r = choice.route_of.find(goal);
      if (r != choice.route_of.end()) h.route_m = r->second;
      if (h.route_m.size() < 2) h.route_m = {out.start_m, h.goal_m};
      const double length = trim_route(h.route_m, params_.goal_radius_m, &h.goal_m);
      duration_s =
          std::min(length / std::max(mean_speed, params_.min_speed_mps), params_.max_duration_s);
    }
    solve(scene, obstacles, out, h, duration_s, solve_horizon_s);
    const bool turns = goal < 0 && turn_rate_radps != 0.0;
    if (trend.active() || turns) {
      if (trend.active()) retime(h.path, trend, horizon_s);
      if (turns)
        turn_path(h.path.positions_m, h.path.dt_s, turn_rate_radps, params_.turn_trend.tau_s);
      // The re-timed positions lie on the path, but the steps between them may cut a corner,
      // and a turned path may meet an obstacle: kept out of them again.
      if (params_.keep_free) keep_in_free_space(h.path.positions_m, obstacles);
    }
    out.hypotheses.push_back(std::move(h));
  }

  // The most probable hypothesis, and the posterior-weighted blend of all as the prediction.
  const PredictedHypothesis& best = out.hypotheses.front();
  out.goal_index = best.goal_index;
  out.mode = best.goal_index >= 0 ? PersonPrediction::Mode::kGoal : PersonPrediction::Mode::kNoGoal;
  if (best.goal_index >= 0) out.goal_m = best.goal_m;
  out.trajectory = best.trajectory;
  out.solve = best.solve;
  out.path = best.path;
  if (out.hypotheses.size() > 1) {
    for (size_t k = 0; k < out.path.positions_m.size(); ++k) {
      Vec2 mean = Vec2::Zero();
      for (const PredictedHypothesis& h : out.hypotheses)
        mean += h.probability * h.path.positions_m[k];
      out.path.positions_m[k] = mean;
    }
    if (params_.keep_free) keep_in_free_space(out.path.positions_m, obstacles);
  }
  return out;
}

Prediction GpPredictor::predict(const PredictionScene& scene, int horizon_steps) const {
  Prediction out;
  for (PersonForecast& f : forecast(scene, horizon_steps)) out.push_back(std::move(f.mean_m));
  return out;
}

Forecast GpPredictor::forecast(const PredictionScene& scene, int horizon_steps) const {
  check(horizon_steps >= 0, name() + "::predict", "horizon_steps must be >= 0");
  const double horizon_s = horizon_steps * scene.dt_s;
  Forecast out;
  out.reserve(scene.people.size());
  const auto sample = [&](const auto& at) {
    std::vector<Vec2> future;
    future.reserve(horizon_steps);
    for (int k = 1; k <= horizon_steps; ++k) future.push_back(at(scene.t_now_s + k * scene.dt_s));
    return future;
  };
  for (size_t i = 0; i < scene.people.size(); ++i) {
    const PersonPrediction p = predict_person(scene, i, horizon_s);
    PersonForecast f;
    f.mean_m = sample([&](double t) { return p.position_at(t); });
    for (const PredictedHypothesis& h : p.hypotheses) {
      f.hypotheses_m.push_back(sample([&](double t) { return h.path.at(t); }));
      f.probabilities.push_back(h.probability);
    }
    if (p.hypotheses.empty()) {
      f.hypotheses_m.push_back(f.mean_m);
      f.probabilities.push_back(1.0);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace rhap::prediction
