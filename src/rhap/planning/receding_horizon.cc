#include "rhap/planning/receding_horizon.h"

#include <omp.h>
#include <algorithm>
#include <cmath>

#include "rhap/core/parallel.h"

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/gp/se2.h"
#include "rhap/planning/dense_check.h"
#include "rhap/planning/obstacle_factor.h"

namespace rhap::planning {

void RecedingHorizonParams::validate() const {
  const std::string where = "RecedingHorizonParams";
  planner.validate();
  check(std::isfinite(support_dt_s) && support_dt_s > 0, where, "support_dt_s must be > 0");
  check(min_states >= 2 && max_states >= min_states, where, "need 2 <= min_states <= max_states");
  check(std::isfinite(speed_fraction) && speed_fraction > 0 && speed_fraction <= 1, where,
        "speed_fraction must be in (0, 1]");
  check(std::isfinite(min_time_s) && min_time_s > 0, where, "min_time_s must be > 0");
  check(max_failed_attempts >= 0, where, "max_failed_attempts must be >= 0");
  check(std::isfinite(keep_abs_tolerance) && keep_abs_tolerance >= 0, where,
        "keep_abs_tolerance must be >= 0");
  check(check_per_interval >= 1, where, "check_per_interval must be >= 1");
  check(goal_position_tol_m > 0 && goal_yaw_tol_rad > 0 && goal_joint_tol > 0, where,
        "goal tolerances must be > 0");
  check(std::isfinite(cycle_budget_ms) && cycle_budget_ms > 0, where,
        "cycle_budget_ms must be > 0");
  check(std::isfinite(model_ms_per_state_iteration) && model_ms_per_state_iteration >= 0, where,
        "model_ms_per_state_iteration must be >= 0");
  check(candidates >= 1, where, "candidates must be >= 1");
  check(candidate_threads >= 0, where, "candidate_threads must be >= 0 (0: the OpenMP setting)");
  check(std::isfinite(pass_margin_m) && pass_margin_m >= 0, where, "pass_margin_m must be >= 0");
  check(std::isfinite(comfort_clearance_m), where, "comfort_clearance_m must be finite");
  check(std::isfinite(switch_clearance_m) && switch_clearance_m >= 0, where,
        "switch_clearance_m must be >= 0");
  check(
      std::isfinite(switch_cost_fraction) && switch_cost_fraction >= 0 && switch_cost_fraction < 1,
      where, "switch_cost_fraction must be in [0, 1)");
  evasion.validate();
}

const char* to_string(BudgetClock c) { return c == BudgetClock::kModel ? "model" : "wall"; }

BudgetClock parse_budget_clock(const std::string& name) {
  if (name == "wall") return BudgetClock::kWall;
  if (name == "model") return BudgetClock::kModel;
  throw Error("budget clock '" + name + "' is unknown; use wall or model");
}

const char* to_string(CycleAction a) {
  switch (a) {
    case CycleAction::kGoalReached:
      return "goal_reached";
    case CycleAction::kKept:
      return "kept";
    case CycleAction::kReplanned:
      return "replanned";
    case CycleAction::kRecovered:
      return "recovered";
    case CycleAction::kKeptAfterFailedReplan:
      return "kept_after_failed_replan";
    case CycleAction::kEvaded:
      return "evaded";
    case CycleAction::kStopped:
      return "stopped";
  }
  return "unknown";
}

RecedingHorizonPlanner::RecedingHorizonPlanner(std::shared_ptr<const robot::RobotModel> robot,
                                               RecedingHorizonParams params)
    : robot_(std::move(robot)), params_(std::move(params)) {
  check(robot_ != nullptr, "RecedingHorizonPlanner", "robot is required");
  params_.validate();
}

void RecedingHorizonPlanner::set_goal(const VecX& goal_q) {
  const std::string where = "RecedingHorizonPlanner::set_goal";
  check(goal_q.size() == robot_->dof(), where,
        "goal has " + std::to_string(goal_q.size()) + " values, the robot " +
            std::to_string(robot_->dof()) + " joints");
  check(goal_q.allFinite(), where, "goal is not finite");
  const auto& lim = robot_->limits();
  for (int j = 0; j < goal_q.size(); ++j) {
    if (lim.lower.size() == goal_q.size())
      check(goal_q[j] >= lim.lower[j] - 1e-9 && goal_q[j] <= lim.upper[j] + 1e-9, where,
            "goal joint " + std::to_string(j) + " = " + format_number(goal_q[j]) +
                " is outside its limits");
  }
  goal_q_ = goal_q;
  has_goal_ = true;
  has_trajectory_ = false;
  evading_ = false;
  failed_attempts_ = 0;
}

bool RecedingHorizonPlanner::goal_reached(const VecX& q) const {
  if (!has_goal_) return false;
  const VecX d = q - goal_q_;
  int first_joint = 0;
  if (robot_->base_type() == robot::BaseType::kPlanarSE2) {
    if (std::abs(d[0]) > params_.goal_position_tol_m ||
        std::abs(d[1]) > params_.goal_position_tol_m)
      return false;
    if (std::abs(gp::se2::wrap_angle(d[2])) > params_.goal_yaw_tol_rad) return false;
    first_joint = 3;
  }
  for (int j = first_joint; j < d.size(); ++j) {
    const bool positional = robot_->base_type() != robot::BaseType::kPlanarSE2 && j < 2;
    if (std::abs(d[j]) > (positional ? params_.goal_position_tol_m : params_.goal_joint_tol))
      return false;
  }
  return true;
}

double RecedingHorizonPlanner::estimate_time_s(const VecX& q) const {
  const VecX& vmax = robot_->limits().velocity_max;
  VecX d = goal_q_ - q;
  double t = params_.min_time_s;
  int j0 = 0;
  if (robot_->base_type() == robot::BaseType::kPlanarSE2) {
    d[2] = gp::se2::wrap_angle(d[2]);
    const double v_xy = vmax.size() > 1 ? std::min(vmax[0], vmax[1]) : INFINITY;
    if (std::isfinite(v_xy)) t = std::max(t, d.head<2>().norm() / (params_.speed_fraction * v_xy));
    j0 = 2;
  }
  for (int j = j0; j < d.size(); ++j)
    if (j < vmax.size() && std::isfinite(vmax[j]) && vmax[j] > 0)
      t = std::max(t, std::abs(d[j]) / (params_.speed_fraction * vmax[j]));
  return t;
}

double RecedingHorizonPlanner::state_obstacle_cost(double t_s, const VecX& q) const {
  // The planner's own obstacle factor on this state: ½‖e‖², e = h / σ_obs.
  VecX e;
  ObstacleFactor<3>(0, robot_, world_.field, t_s, params_.planner.obstacle)
      .evaluate_q(q, &e, nullptr);
  return 0.5 * e.squaredNorm();
}

double RecedingHorizonPlanner::remaining_obstacle_cost(const Trajectory& t, double t_s) const {
  double cost = 0.0;
  for (int k = 0; k < t.size(); ++k)
    if (t.time(k) >= t_s - 1e-9) cost += state_obstacle_cost(t.time(k), t.q(k));
  return cost;
}

bool RecedingHorizonPlanner::collision_free_from(const Trajectory& t, double t_s,
                                                 double* min_clearance_m,
                                                 double hold_until_s) const {
  const double end = t.time(t.size() - 1);
  const double step = t.dt_s / params_.check_per_interval;
  double min_c =
      dense_check<3>(*robot_, *world_.field, t, params_.check_per_interval, t_s).min_clearance_m;
  if (hold_until_s > std::max(end, t_s))
    min_c = std::min(min_c, hold_clearance(*robot_, *world_.field, t.q(t.size() - 1),
                                           std::max(end, t_s), hold_until_s, step));
  if (min_clearance_m) *min_clearance_m = min_c;
  return min_c >= 0.0;
}

double RecedingHorizonPlanner::footprint_radius_m(const VecX& q) const {
  std::vector<Vec3> c;
  robot_->sphere_centres(q, &c);
  double r = 0.0;
  for (size_t s = 0; s < c.size(); ++s)
    r = std::max(r, (c[s].head<2>() - q.head<2>()).norm() + robot_->spheres()[s].radius_m);
  return r;
}

void RecedingHorizonPlanner::goal_candidates(double t_s, const VecX& q, const VecX& v, bool warm,
                                             std::vector<PlanRequest>* requests,
                                             std::vector<Trajectory>* inits) const {
  const bool se2 = robot_->base_type() == robot::BaseType::kPlanarSE2;
  const int K = params_.candidates;
  const MatX Qc = params_.planner.qc * MatX::Identity(q.size(), q.size());
  const auto request = [&](double T, int n) {
    PlanRequest r;
    r.start_q = q;
    r.start_v = v;
    r.goal_q = goal_q_;
    r.total_time_s = T;
    r.num_states = n;
    r.t0_s = t_s;
    return r;
  };
  const auto add = [&](const PlanRequest& r, Trajectory init) {
    if (static_cast<int>(inits->size()) >= K) return;
    init.states[0] << q, v;
    init.states[init.size() - 1].head(q.size()) = goal_q_;
    requests->push_back(r);
    inits->push_back(std::move(init));
  };
  const double T = estimate_time_s(q);
  // 1. Warm start: the previous solution read at the new support times.
  if (warm && has_trajectory_) {
    const int n = states_for(T);
    Trajectory init = straight_line(q, goal_q_, t_s, T, n, robot_->base_type(), Qc);
    VecX qq, vv;
    for (int k = 1; k < n; ++k) {
      trajectory_.at(t_s + k * init.dt_s, &qq, &vv);
      init.states[k] << qq, vv;
    }
    add(request(T, n), std::move(init));
  }
  // 2. The base path guess (when given), else the straight line.
  std::vector<Vec2> path;
  if (base_guess_ && se2) path = base_guess_(q.head<2>());
  std::vector<double> arc;
  double T_cold = T;
  if (path.size() >= 2) {
    arc.assign(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
    const VecX& vmax = robot_->limits().velocity_max;
    T_cold = std::max(T, arc.back() / (params_.speed_fraction * std::min(vmax[0], vmax[1])));
  }
  const int n = states_for(T_cold);
  Trajectory cold = straight_line(q, goal_q_, t_s, T_cold, n, robot_->base_type(), Qc);
  if (arc.size() >= 2 && arc.back() > 1e-6) {
    // Base along the guessed path at constant speed; yaw and joints as the straight line.
    for (int k = 0; k < n; ++k) {
      const double s = arc.back() * k / (n - 1);
      size_t i = 1;
      while (i + 1 < arc.size() && arc[i] < s) ++i;
      const double u = arc[i] > arc[i - 1] ? (s - arc[i - 1]) / (arc[i] - arc[i - 1]) : 1.0;
      cold.states[k].head<2>() = path[i - 1] + std::clamp(u, 0.0, 1.0) * (path[i] - path[i - 1]);
    }
    cold.states.front().head<2>() = q.head<2>();
    cold.states.back().head<2>() = goal_q_.head<2>();
    set_base_velocities_from_positions(&cold);
  }
  cold.states[0] << q, v;
  cold.states[n - 1].head(q.size()) = goal_q_;
  add(request(T_cold, n), cold);
  // 3. The cold path passing each moving obstacle on the left and on the right, nearest first.
  if (!se2 || static_cast<int>(inits->size()) >= K) return;
  const double footprint = footprint_radius_m(q);
  const VecX& vmax = robot_->limits().velocity_max;
  const double lateral_speed = params_.speed_fraction * std::min(vmax[0], vmax[1]);
  std::vector<std::pair<double, size_t>> order;
  for (size_t j = 0; j < world_.moving_obstacles.size(); ++j) {
    double d = INFINITY;
    for (int k = 0; k < n; ++k)
      d = std::min(
          d,
          (cold.states[k].head<2>() - world_.moving_obstacles[j].position_at(cold.time(k))).norm());
    order.push_back({d, j});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, j] : order) {
    (void)d;
    const MovingObstacle& o = world_.moving_obstacles[j];
    for (int side : {+1, -1}) {
      std::optional<Trajectory> bent =
          passing_initialisation(cold, o, side, o.radius_m + footprint + params_.pass_margin_m,
                                 params_.pass_margin_m, lateral_speed);
      if (bent) add(request(T_cold, n), std::move(*bent));
    }
  }
}

bool RecedingHorizonPlanner::clear_of_static(const Trajectory& t, double t_s) const {
  return !static_ ||
         dense_check<3>(*robot_, *static_, t, params_.check_per_interval, t_s, true).collision_free;
}

int RecedingHorizonPlanner::states_for(double total_time_s) const {
  return std::clamp(static_cast<int>(std::ceil(total_time_s / params_.support_dt_s - 1e-9)) + 1,
                    params_.min_states, params_.max_states);
}

double RecedingHorizonPlanner::charge_ms(const PlanResult& r) const {
  if (params_.budget_clock == BudgetClock::kWall) return r.timings.total_ms();
  return r.solve.iterations * r.trajectory.size() * params_.model_ms_per_state_iteration;
}

int RecedingHorizonPlanner::solve_candidates(const std::vector<PlanRequest>& requests,
                                             const std::vector<Trajectory>& inits,
                                             std::vector<PlanResult>* results, CycleResult* out,
                                             bool incumbent) const {
  const int n = static_cast<int>(requests.size());
  results->assign(n, PlanResult{});
  Stopwatch sw;
  const int threads = std::max(
      1,
      std::min(n, params_.candidate_threads > 0 ? params_.candidate_threads : rhap::num_threads()));
  std::vector<std::exception_ptr> errors(n);
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int c = 0; c < n; ++c) {
    try {
      (*results)[c] = planner_->try_plan(requests[c], &inits[c]);
    } catch (...) {
      errors[c] = std::current_exception();
    }
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  out->timings.add("solve", sw.elapsed_ms());
  out->solves += n;
  int best = -1;
  double charged = 0.0;
  for (int c = 0; c < n; ++c) {
    const PlanResult& r = (*results)[c];
    charged += params_.budget_clock == BudgetClock::kModel ? charge_ms(r) : 0.0;
    if (!r.clear_of_obstacles()) continue;
    // Clearance up to the comfort margin first, then cost.
    const double m = params_.comfort_clearance_m;
    const double room = std::min(r.check.min_clearance_m, m);
    const double best_room =
        best < 0 ? -INFINITY : std::min((*results)[best].check.min_clearance_m, m);
    if (best < 0 || room > best_room + 1e-9 ||
        (room >= best_room - 1e-9 && r.solve.final_cost < (*results)[best].solve.final_cost))
      best = c;
  }
  // Hysteresis: the incumbent (the shifted previous plan, candidate 0 of a warm re-plan) is only
  // replaced by a clear gain, so prediction noise does not flip the side the robot passes on.
  if (incumbent && best > 0 && (*results)[0].clear_of_obstacles()) {
    const double m = params_.comfort_clearance_m;
    const PlanResult &a = (*results)[0], &b = (*results)[best];
    const double room_a = std::min(a.check.min_clearance_m, m);
    const double room_b = std::min(b.check.min_clearance_m, m);
    const bool more_room = room_b > room_a + params_.switch_clearance_m;
    const bool cheaper =
        room_b >= room_a - 1e-9 &&
        b.solve.final_cost < (1.0 - params_.switch_cost_fraction) * a.solve.final_cost;
    if (!more_room && !cheaper) best = 0;
  }
  out->charged_ms += params_.budget_clock == BudgetClock::kModel ? charged : sw.elapsed_ms();
  return best;
}

void RecedingHorizonPlanner::adopt(const Trajectory& t) {
  trajectory_ = t;
  has_trajectory_ = true;
  plan_costs_.resize(trajectory_.size());
  for (int k = 0; k < trajectory_.size(); ++k)
    plan_costs_[k] = state_obstacle_cost(trajectory_.time(k), trajectory_.q(k));
}

bool RecedingHorizonPlanner::evade(double t_s, const VecX& q, const VecX& v, CycleResult* out) {
  // Evade when standing still is unsafe: plan to the best-ranked safe waypoint; with none safe,
  // escape along the plan that keeps the most clearance, if that beats holding still.
  const EvasionParams& E = params_.evasion;
  if (!E.enabled || robot_->base_type() != robot::BaseType::kPlanarSE2) return false;
  const double hold_c =
      hold_clearance(*robot_, *world_.field, q, t_s, t_s + E.threat_horizon_s, E.sample_dt_s);
  if (hold_c >= E.threat_clearance_m) return false;  // standing still is safe: a stop
  const VecX& vmax = robot_->limits().velocity_max;
  const double speed = params_.speed_fraction * std::min(vmax[0], vmax[1]);
  const std::vector<EvasionTarget> targets =
      rank_evasion_targets(*robot_, *world_.field, t_s, q, speed, params_.evasion);
  const MatX Qc = params_.planner.qc * MatX::Identity(q.size(), q.size());
  std::vector<PlanRequest> requests;
  std::vector<Trajectory> inits;
  for (const EvasionTarget& w : targets) {
    if (static_cast<int>(requests.size()) >= params_.evasion.max_tries) break;
    PlanRequest r;
    r.start_q = q;
    r.start_v = v;
    r.goal_q = w.q;
    r.total_time_s = std::max(params_.min_time_s, w.arrive_s);
    r.num_states = states_for(r.total_time_s);
    r.t0_s = t_s;
    Trajectory init =
        straight_line(q, w.q, t_s, r.total_time_s, r.num_states, robot_->base_type(), Qc);
    init.states[0] << q, v;
    requests.push_back(r);
    inits.push_back(std::move(init));
  }
  std::vector<PlanResult> results;
  solve_candidates(requests, inits, &results, out);
  // The first (best-ranked) waypoint whose plan is free and stays free while held there; else
  // the plan with the most clearance when it has more than holding still.
  int chosen = -1;
  double chosen_c = -INFINITY;
  std::vector<double> c_hold(results.size(), -INFINITY);
  for (size_t c = 0; c < results.size(); ++c) {
    const PlanResult& r = results[c];
    if (r.trajectory.size() < 2 || r.status == PlanStatus::kSolverFailed) continue;
    const double until = r.trajectory.time(r.trajectory.size() - 1) + E.hold_s;
    const bool free = collision_free_from(r.trajectory, t_s, &c_hold[c], until);
    if (free && r.clear_of_obstacles()) {
      chosen = static_cast<int>(c);
      chosen_c = c_hold[c];
      break;
    }
  }
  bool escape = false;
  if (chosen < 0) {
    for (size_t c = 0; c < results.size(); ++c)
      if (c_hold[c] > chosen_c && clear_of_static(results[c].trajectory, t_s)) {
        chosen = static_cast<int>(c);
        chosen_c = c_hold[c];
      }
    escape = chosen >= 0 && chosen_c > hold_c + E.escape_gain_m;
    if (!escape) chosen = -1;
  }
  if (chosen >= 0) {
    const size_t c = static_cast<size_t>(chosen);
    const PlanResult& r = results[c];
    const double hold_until = r.trajectory.time(r.trajectory.size() - 1) + E.hold_s;
    if (!evading_) ++evasions_;
    adopt(r.trajectory);
    evading_ = true;
    hold_until_s_ = hold_until;
    out->action = CycleAction::kEvaded;
    out->evading = true;
    out->last_plan = r;
    out->message = "no plan to the goal (" + out->message + "); " +
                   (escape ? "escaping" : "evading") + " to (" +
                   format_number(requests[c].goal_q[0]) + ", " +
                   format_number(requests[c].goal_q[1]) + "), clearance " +
                   format_number(chosen_c) + " m (holding still: " + format_number(hold_c) + " m)";
    return true;
  }
  return false;
}

CycleResult RecedingHorizonPlanner::cycle(double t_s, const VecX& q, const VecX& v,
                                          CycleWorld world) {
  const std::string where = "RecedingHorizonPlanner::cycle";
  check(has_goal_, where, "no goal set");
  check(world.field != nullptr, where, "the world's field is null");
  check(std::isfinite(t_s) && q.size() == robot_->dof() && v.size() == robot_->dof() &&
            q.allFinite() && v.allFinite(),
        where, "the time and the current state must be finite and of the robot's size");
  world_ = std::move(world);
  static_ = world_.static_field
                ? std::make_shared<distance::StaticTimedField<3>>(world_.static_field)
                : nullptr;
  planner_ = std::make_shared<const Planner<3>>(robot_, world_.field, params_.planner);
  CycleResult out;
  if (goal_reached(q)) {
    has_trajectory_ = false;
    evading_ = false;
    out.action = CycleAction::kGoalReached;
    out.message = "at the goal";
    return out;
  }
  // Keep test (an evasion is never kept without trying the goal first).
  bool current_ok = false;
  double clearance = 0.0;
  if (has_trajectory_) {
    const bool free =
        collision_free_from(trajectory_, t_s, &clearance, evading_ ? hold_until_s_ : -INFINITY);
    out.e_now = remaining_obstacle_cost(trajectory_, t_s);
    out.e_plan = 0.0;
    for (int k = 0; k < trajectory_.size(); ++k)
      if (trajectory_.time(k) >= t_s - 1e-9) out.e_plan += plan_costs_[k];
    const double tol = params_.keep_abs_tolerance;
    const bool cost_ok =
        out.e_now <= out.e_plan + tol && (out.e_now > 0.5 * out.e_plan || out.e_plan <= tol);
    current_ok = free;
    if (free && cost_ok && !evading_) {
      out.action = CycleAction::kKept;
      out.message = "kept (e_now " + format_number(out.e_now) + ", e_plan " +
                    format_number(out.e_plan) + ", clearance " + format_number(clearance) + " m)";
      return out;
    }
  }
  // Re-plan to the goal from the candidates; after repeated failures without the warm start.
  const bool restart = failed_attempts_ > params_.max_failed_attempts || !has_trajectory_;
  std::vector<PlanRequest> requests;
  std::vector<Trajectory> inits;
  const bool warm = !restart && !evading_ && has_trajectory_;
  goal_candidates(t_s, q, v, warm, &requests, &inits);
  std::vector<PlanResult> results;
  const int best = solve_candidates(requests, inits, &results, &out, warm);
  out.budget_missed = out.charged_ms > params_.cycle_budget_ms;
  if (!results.empty()) out.last_plan = results[best >= 0 ? best : results.size() - 1];
  if (best >= 0 && !out.budget_missed) {
    const bool was_evading = evading_;
    adopt(results[best].trajectory);
    evading_ = false;
    out.chosen_candidate = best;
    failed_attempts_ = 0;
    if ((restart || was_evading) && replans_ + recoveries_ > 0) {
      ++recoveries_;
      out.action = CycleAction::kRecovered;
    } else {
      ++replans_;
      out.action = CycleAction::kReplanned;
    }
    out.message = results[best].message;
    return out;
  }
  ++failed_attempts_;
  out.message = out.budget_missed ? "re-plan charged " + format_number(out.charged_ms) +
                                        " ms, over the budget; discarded"
                : results.empty() ? "re-plan failed: no candidate"
                                  : "re-plan failed: " + out.last_plan.message;
  if (current_ok) {
    out.action = CycleAction::kKeptAfterFailedReplan;
    out.evading = evading_;
    return out;
  }
  if (evade(t_s, q, v, &out)) return out;
  has_trajectory_ = false;
  evading_ = false;
  out.action = CycleAction::kStopped;
  out.message += "; holding still";
  return out;
}

}  // namespace rhap::planning
