#include "rhap/pipeline/predictive_planner.h"

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"

namespace rhap::pipeline {

const char* to_string(PredictionMode m) {
  switch (m) {
    case PredictionMode::kNone:
      return "none";
    case PredictionMode::kCvm:
      return "cvm";
    case PredictionMode::kRhap:
      return "rhap";
    case PredictionMode::kTrueFuture:
      return "true-future";
  }
  return "unknown";
}

PredictionMode parse_prediction_mode(const std::string& name) {
  if (name == "none") return PredictionMode::kNone;
  if (name == "cvm") return PredictionMode::kCvm;
  if (name == "rhap") return PredictionMode::kRhap;
  if (name == "true-future") return PredictionMode::kTrueFuture;
  throw Error("prediction mode '" + name + "' is unknown; use none, cvm, rhap or true-future");
}

PipelineParams PipelineParams::hsr_among_people() {
  PipelineParams pp;
  pp.planner.planner = planning::PlannerParams::rhap_hsr();
  pp.predictor.velocity_steps = 2;
  pp.predictor.min_speed_mps = 0.25;
  pp.predictor.max_goal_bearing_rad = M_PI / 2;
  pp.predictor.use_robot = false;
  return pp;
}

void PipelineParams::validate() const {
  const std::string where = "PipelineParams";
  composite.validate();
  predictor.validate();
  tracks.validate(where + ".tracks");
  planner.validate();
  check(std::isfinite(observation_dt_s) && observation_dt_s > 0, where,
        "observation_dt_s must be > 0");
  check(observation_steps >= 1, where, "observation_steps must be >= 1");
  check(std::isfinite(forget_after_s) && forget_after_s > 0, where, "forget_after_s must be > 0");
}

PredictivePlanner::PredictivePlanner(std::shared_ptr<const robot::RobotModel> robot,
                                     std::shared_ptr<const distance::DistanceField3> static_field,
                                     std::shared_ptr<const distance::DistanceField2> floor_field,
                                     std::vector<Vec2> person_goals, PipelineParams params)
    : robot_(robot),
      static_(std::move(static_field)),
      floor_(std::move(floor_field)),
      person_goals_(std::move(person_goals)),
      params_(std::move(params)),
      field_(std::make_shared<const distance::LazyCompositeField>(static_, params_.composite)),
      planner_(robot, params_.planner),
      predictor_(params_.predictor) {
  params_.validate();
  check(floor_ != nullptr, "PredictivePlanner", "the floor field is null");
}

void PredictivePlanner::update_map(std::shared_ptr<const distance::DistanceField3> static_field,
                                   std::shared_ptr<const distance::DistanceField2> floor_field) {
  const std::string where = "PredictivePlanner::update_map";
  check(static_field != nullptr, where, "the static field is null");
  check(floor_field != nullptr, where, "the floor field is null");
  static_ = std::move(static_field);
  floor_ = std::move(floor_field);
}

void PredictivePlanner::observe(const std::vector<PersonObservation>& observations) {
  for (const PersonObservation& o : observations) {
    auto it = tracks_.find(o.id);
    if (it == tracks_.end())
      it = tracks_.emplace(o.id, prediction::TrackHistory(params_.tracks, o.id)).first;
    it->second.add(o.t_s, o.position_m);
  }
}

void PredictivePlanner::observe(const FrontEndStep& step) {
  if (step.map_changed) update_map(step.static_field, step.floor_field);
  observe(step.observations);
}

void PredictivePlanner::set_true_futures(distance::Predictions futures, std::vector<int> ids) {
  const std::string where = "PredictivePlanner::set_true_futures";
  check(futures.people.size() == ids.size(), where, "one id per person is needed");
  futures.validate();
  true_futures_ = std::move(futures);
  true_future_ids_ = std::move(ids);
}

distance::Predictions PredictivePlanner::predict(double t_s, const VecX& q, std::vector<int>* ids,
                                                 std::vector<int>* goals) const {
  const distance::CompositeParams& cp = params_.composite;
  distance::Predictions out;
  if (params_.mode == PredictionMode::kTrueFuture) {
    *ids = true_future_ids_;
    goals->assign(ids->size(), -1);
    return true_futures_;
  }
  out.t0_s = t_s;
  for (const auto& [id, track] : tracks_) {
    (void)id;
    if (track.empty()) continue;
    const prediction::TrackSample& last = track.latest();
    distance::PersonPrediction p;
    int goal = -1;
    if (params_.mode == PredictionMode::kNone) {
      p.positions_m = {last.p_m};
    } else if (params_.mode == PredictionMode::kCvm) {
      p.positions_m = track.extrapolate(t_s, cp.dt_s, cp.num_steps);
    } else {
      prediction::PredictionScene scene;
      scene.dt_s = params_.observation_dt_s;
      scene.t_now_s = last.t_s;
      const prediction::ResampledTrack r =
          track.resample_available(last.t_s, scene.dt_s, params_.observation_steps);
      prediction::ObservedTrack observed;
      observed.id = track.id();
      observed.positions_m = r.ok() ? r.positions_m : std::vector<Vec2>{last.p_m};
      scene.people = {observed};
      scene.goals_m = person_goals_;
      scene.obstacles = floor_;
      const double horizon_s = (t_s - last.t_s) + (cp.num_steps - 1) * cp.dt_s;
      // The robot factor sees the robot where it is now (the paper's x_r): a prediction that let
      // the person dodge the robot's *planned* path would let the planner count on them yielding.
      scene.robot_positions_m = {q.head<2>()};
      const prediction::PersonPrediction pp = predictor_.predict_person(scene, 0, horizon_s);
      for (int k = 0; k < cp.num_steps; ++k)
        p.positions_m.push_back(pp.position_at(t_s + k * cp.dt_s));
      goal = pp.goal_index;
    }
    out.people.push_back(std::move(p));
    ids->push_back(track.id());
    goals->push_back(goal);
  }
  return out;
}

CycleReport PredictivePlanner::cycle(double t_s, const VecX& q, const VecX& v) {
  Stopwatch total;
  CycleReport report;
  // Forget people not seen for a while.
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (it->second.empty() || t_s - it->second.latest().t_s > params_.forget_after_s) {
      it = tracks_.erase(it);
    } else {
      it->second.prune(t_s);
      ++it;
    }
  }
  StageTimer predict_timer(&report.timings, "predict");
  report.predictions = predict(t_s, q, &report.person_ids, &report.chosen_goals);
  predict_timer.stop();
  StageTimer composite_timer(&report.timings, "composite");
  planning::CycleWorld world;
  field_ = std::make_shared<const distance::LazyCompositeField>(static_, params_.composite,
                                                                report.predictions);
  world.field = field_;
  world.static_field = static_;
  for (const distance::PersonPrediction& p : report.predictions.people)
    world.moving_obstacles.push_back(
        {{report.predictions.t0_s, params_.composite.dt_s, p.positions_m},
         params_.composite.person.radius_m});
  composite_timer.stop();
  StageTimer plan_timer(&report.timings, "plan");
  report.plan = planner_.cycle(t_s, q, v, std::move(world));
  plan_timer.stop();
  report.timings.set_total_ms(total.elapsed_ms());
  return report;
}

}  // namespace rhap::pipeline
