#include "rhap/prediction/gp_predictor.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/distance/primitives.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/planning/avoidance_factor.h"
#include "rhap/planning/gp_prior_factor.h"
#include "rhap/planning/interpolated_factors.h"
#include "rhap/planning/obstacle_factor.h"
#include "rhap/planning/prior_factor.h"
#include "rhap/robot/point_robot.h"

namespace rhap::prediction {
namespace {

std::string fmt(double v) { return format_number(v); }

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

}  // namespace

GpPredictorParams::GpPredictorParams() {
  lm.lambda_initial = 0.01;
  intention.min_probability = 0.3;
}

GpPredictorParams GpPredictorParams::paper_oxford_ihm() {
  GpPredictorParams p;
  p.qc = 0.2;
  return p;
}

GpPredictorParams GpPredictorParams::paper_thor() {
  GpPredictorParams p;
  p.qc = 0.05;
  return p;
}

void GpPredictorParams::validate() const {
  const std::string where = "GpPredictorParams";
  const auto positive = [&](double v, const char* what) {
    check(std::isfinite(v) && v > 0.0, where, std::string(what) + " = " + fmt(v) + " must be > 0");
  };
  const auto non_negative = [&](double v, const char* what) {
    check(std::isfinite(v) && v >= 0.0, where,
          std::string(what) + " = " + fmt(v) + " must be finite and >= 0");
  };
  positive(qc, "qc");
  non_negative(obstacle_epsilon_m, "obstacle_epsilon_m");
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
  intention.validate(where + ".intention");
  lm.validate();
}

Vec2 PersonPrediction::position_at(double t_s) const {
  if (trajectory.states.empty()) return start_m;
  VecX q;
  trajectory.at(std::max(t_s, trajectory.t0_s), &q);
  return Vec2(q[0], q[1]);
}

GpPredictor::GpPredictor(GpPredictorParams params) : params_(std::move(params)) {
  params_.validate();
}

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
  if (x.size() >= 2) {
    const int m = std::min<int>(params_.velocity_steps, static_cast<int>(x.size()) - 1);
    out.velocity_mps = (x.back() - x[x.size() - 1 - m]) / (m * scene.dt_s);
  }
  const double speed = out.velocity_mps.norm();
  if (x.size() < 2 || speed < params_.min_speed_mps || horizon_s == 0.0) {
    out.mode = PersonPrediction::Mode::kStationary;
    return out;
  }

  auto obstacles = std::make_shared<SceneObstacleField>(scene.obstacles, scene.point_obstacles);

  // Intention over the goals that are neither here nor inside an obstacle.
  if (params_.use_goals && !scene.goals_m.empty()) {
    check(scene.goal_prior.empty() || scene.goal_prior.size() == scene.goals_m.size(), where,
          "goal_prior must be empty or have one value per goal");
    std::vector<Vec2> goals;
    std::vector<double> prior;
    for (size_t k = 0; k < scene.goals_m.size(); ++k) {
      const Vec2& g = scene.goals_m[k];
      check(g.allFinite(), where, "goal " + std::to_string(k) + " is not finite");
      if ((g - out.start_m).norm() < params_.arrival_radius_m) {
        ++out.goals_too_close;
        continue;
      }
      if (!obstacles->empty() && obstacles->distance(g, nullptr) < 0.0) {
        ++out.goals_in_obstacles;
        continue;
      }
      out.candidate_goals.push_back(static_cast<int>(k));
      goals.push_back(g);
      prior.push_back(scene.goal_prior.empty() ? 1.0 : scene.goal_prior[k]);
    }
    double prior_sum = 0.0;
    for (double p : prior) prior_sum += p;
    if (!goals.empty() && prior_sum > 0.0) {
      out.intention = IntentionRecogniser(params_.intention).estimate(x, scene.dt_s, goals, prior);
      if (out.intention.has_goal() &&
          std::abs(out.intention.mean_relative_bearing_rad[out.intention.goal_index]) >
              params_.max_goal_bearing_rad) {
        out.goal_refused_bearing = true;
      } else if (out.intention.has_goal()) {
        out.goal_index = out.candidate_goals[out.intention.goal_index];
        out.goal_m = scene.goals_m[out.goal_index];
      }
    }
  }

  // Duration and support states.
  double duration_s = horizon_s;
  if (out.goal_index >= 0) {
    out.mode = PersonPrediction::Mode::kGoal;
    duration_s = std::min((out.goal_m - out.start_m).norm() / speed, params_.max_duration_s);
  } else {
    out.mode = PersonPrediction::Mode::kNoGoal;
  }
  const int intervals =
      std::clamp(static_cast<int>(std::ceil(duration_s / params_.support_dt_s - 1e-9)), 1,
                 params_.max_intervals);
  const double dt = duration_s / intervals;
  const int n = intervals + 1;
  const MatX Qc = params_.qc * MatX::Identity(2, 2);

  // Initial guess: a straight line at constant velocity (to the goal, or along v_now).
  planning::Trajectory& traj = out.trajectory;
  traj.t0_s = scene.t_now_s;
  traj.dt_s = dt;
  traj.base = robot::BaseType::kVector;
  traj.Qc = Qc;
  const Vec2 v_line = out.mode == PersonPrediction::Mode::kGoal
                          ? Vec2((out.goal_m - out.start_m) / duration_s)
                          : out.velocity_mps;
  traj.states.resize(n);
  for (int k = 0; k < n; ++k) {
    VecX s(4);
    s << out.start_m + v_line * (k * dt), v_line;
    traj.states[k] = s;
  }

  // The factor graph.
  auto person_model = std::make_shared<robot::PointRobot>(2, 0.0);
  auto field = std::make_shared<distance::StaticTimedField<2>>(obstacles);
  const planning::ObstacleCostParams obstacle{params_.obstacle_epsilon_m, params_.obstacle_sigma};
  std::shared_ptr<const planning::MovingPoint<2>> robot;
  if (params_.use_robot && !scene.robot_positions_m.empty()) {
    std::vector<double> times;
    for (size_t k = 0; k < scene.robot_positions_m.size(); ++k)
      times.push_back(scene.t_now_s + static_cast<double>(k) * scene.dt_s);
    robot = std::make_shared<planning::MovingPoint<2>>(times, scene.robot_positions_m);
  }
  graph::FactorGraph graph;
  graph.add(std::make_shared<planning::StatePriorFactor>(0, out.start_m, out.velocity_mps,
                                                         params_.start_sigma, params_.start_sigma));
  if (out.mode == PersonPrediction::Mode::kGoal) {
    graph.add(std::make_shared<planning::StatePriorFactor>(
        n - 1, out.goal_m, Vec2::Zero().eval(), params_.goal_sigma, params_.goal_velocity_sigma));
  }
  std::vector<gp::GpInterpolator> interps;
  for (int j = 1; j <= params_.check_inter; ++j)
    interps.emplace_back(dt * j / (params_.check_inter + 1), dt, Qc);
  const auto gp_constants = planning::GpPriorConstants::make(robot::BaseType::kVector, dt, Qc);
  for (int k = 0; k + 1 < n; ++k) {
    graph.add(std::make_shared<planning::GpPriorFactor>(k, k + 1, gp_constants));
    if (!obstacles->empty()) {
      for (const gp::GpInterpolator& it : interps)
        graph.add(std::make_shared<planning::InterpolatedObstacleFactor<2>>(
            k, k + 1, person_model, field, traj.time(k), it, obstacle));
    }
  }
  for (int k = 1; k < n; ++k) {
    if (!obstacles->empty())
      graph.add(std::make_shared<planning::ObstacleFactor<2>>(k, person_model, field, traj.time(k),
                                                              obstacle));
    if (robot)
      graph.add(std::make_shared<planning::AvoidanceFactor<2>>(
          k, person_model, robot, traj.time(k), params_.robot_epsilon_m, params_.robot_sigma));
  }

  graph::Values values(traj.states);
  out.solve = graph::solve_lm(graph, &values, params_.lm);
  traj.states = values.vars();
  return out;
}

Prediction GpPredictor::predict(const PredictionScene& scene, int horizon_steps) const {
  check(horizon_steps >= 0, name() + "::predict", "horizon_steps must be >= 0");
  const double horizon_s = horizon_steps * scene.dt_s;
  Prediction out;
  out.reserve(scene.people.size());
  for (size_t i = 0; i < scene.people.size(); ++i) {
    const PersonPrediction p = predict_person(scene, i, horizon_s);
    std::vector<Vec2> future;
    future.reserve(horizon_steps);
    for (int k = 1; k <= horizon_steps; ++k)
      future.push_back(p.position_at(scene.t_now_s + k * scene.dt_s));
    out.push_back(std::move(future));
  }
  return out;
}

}  // namespace rhap::prediction
