#include "rhap/planning/receding_horizon.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/gp/se2.h"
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
    case CycleAction::kStopped:
      return "stopped";
  }
  return "unknown";
}

RecedingHorizonPlanner::RecedingHorizonPlanner(std::shared_ptr<const robot::RobotModel> robot,
                                               std::shared_ptr<const distance::TimedField3> field,
                                               RecedingHorizonParams params)
    : robot_(std::move(robot)),
      field_(std::move(field)),
      params_(std::move(params)),
      planner_(robot_, field_, params_.planner) {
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
  const ObstacleCostParams& o = params_.planner.obstacle;
  VecX h;
  sphere_hinges<3>(*robot_, *field_, t_s, o.epsilon_m, q, &h, nullptr);
  return 0.5 * h.squaredNorm() / (o.sigma * o.sigma);
}

double RecedingHorizonPlanner::remaining_obstacle_cost(const Trajectory& t, double t_s) const {
  double cost = 0.0;
  for (int k = 0; k < t.size(); ++k)
    if (t.time(k) >= t_s - 1e-9) cost += state_obstacle_cost(t.time(k), t.q(k));
  return cost;
}

bool RecedingHorizonPlanner::collision_free_from(const Trajectory& t, double t_s,
                                                 double* min_clearance_m) const {
  const double end = t.time(t.size() - 1);
  const double step = t.dt_s / params_.check_per_interval;
  double min_c = INFINITY;
  VecX q, h, dist;
  for (double time = t_s;; time += step) {
    const double tt = std::min(time, end);
    t.at(tt, &q);
    sphere_hinges<3>(*robot_, *field_, tt, 0.0, q, &h, nullptr, &dist);
    min_c = std::min(min_c, dist.minCoeff());
    if (tt >= end) break;
  }
  if (min_clearance_m) *min_clearance_m = min_c;
  return min_c >= 0.0;
}

PlanResult RecedingHorizonPlanner::solve(double t_s, const VecX& q, const VecX& v, bool warm) {
  // A base path guess (when given) for cold starts, and its length for the time estimate.
  std::vector<Vec2> path;
  const bool se2 = robot_->base_type() == robot::BaseType::kPlanarSE2;
  if (!(warm && has_trajectory_) && base_guess_ && se2) path = base_guess_(q.head<2>());
  double T = estimate_time_s(q);
  std::vector<double> arc;
  if (path.size() >= 2) {
    arc.assign(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
    const VecX& vmax = robot_->limits().velocity_max;
    T = std::max(T, arc.back() / (params_.speed_fraction * std::min(vmax[0], vmax[1])));
  }
  const int n = std::clamp(static_cast<int>(std::ceil(T / params_.support_dt_s - 1e-9)) + 1,
                           params_.min_states, params_.max_states);
  PlanRequest r;
  r.start_q = q;
  r.start_v = v;
  r.goal_q = goal_q_;
  r.total_time_s = T;
  r.num_states = n;
  r.t0_s = t_s;
  Trajectory init = straight_line(q, goal_q_, t_s, T, n, robot_->base_type(),
                                  params_.planner.qc * MatX::Identity(q.size(), q.size()));
  VecX qq, vv;
  if (warm && has_trajectory_) {
    // Warm start: the previous solution read at the new support times.
    for (int k = 1; k < n; ++k) {
      trajectory_.at(t_s + k * init.dt_s, &qq, &vv);
      init.states[k] << qq, vv;
    }
  } else if (arc.size() >= 2 && arc.back() > 1e-6) {
    // Base along the guessed path at constant speed; yaw and joints as the straight line.
    const int d = static_cast<int>(q.size());
    std::vector<Vec2> xy(n);
    for (int k = 0; k < n; ++k) {
      const double s = arc.back() * k / (n - 1);
      size_t i = 1;
      while (i + 1 < arc.size() && arc[i] < s) ++i;
      const double u = arc[i] > arc[i - 1] ? (s - arc[i - 1]) / (arc[i] - arc[i - 1]) : 1.0;
      xy[k] = path[i - 1] + std::clamp(u, 0.0, 1.0) * (path[i] - path[i - 1]);
    }
    xy.front() = q.head<2>();
    xy.back() = goal_q_.head<2>();
    for (int k = 0; k < n; ++k) {
      init.states[k].head<2>() = xy[k];
      const Vec2 w = (xy[std::min(k + 1, n - 1)] - xy[std::max(k - 1, 0)]) /
                     (init.dt_s * (std::min(k + 1, n - 1) - std::max(k - 1, 0)));
      const double th = init.states[k][2], c = std::cos(th), sn = std::sin(th);
      init.states[k][d] = c * w.x() + sn * w.y();
      init.states[k][d + 1] = -sn * w.x() + c * w.y();
    }
  } else {
    return planner_.plan(r);
  }
  init.states[0] << q, v;
  init.states[n - 1].head(q.size()) = goal_q_;
  return planner_.plan(r, &init);
}

CycleResult RecedingHorizonPlanner::cycle(double t_s, const VecX& q, const VecX& v) {
  const std::string where = "RecedingHorizonPlanner::cycle";
  check(has_goal_, where, "no goal set");
  check(std::isfinite(t_s) && q.size() == robot_->dof() && v.size() == robot_->dof() &&
            q.allFinite() && v.allFinite(),
        where, "the time and the current state must be finite and of the robot's size");
  CycleResult out;
  if (goal_reached(q)) {
    has_trajectory_ = false;
    out.action = CycleAction::kGoalReached;
    out.message = "at the goal";
    return out;
  }
  // Keep test.
  bool current_ok = false;
  if (has_trajectory_) {
    double clearance = 0.0;
    const bool free = collision_free_from(trajectory_, t_s, &clearance);
    out.e_now = remaining_obstacle_cost(trajectory_, t_s);
    out.e_plan = 0.0;
    for (int k = 0; k < trajectory_.size(); ++k)
      if (trajectory_.time(k) >= t_s - 1e-9) out.e_plan += plan_costs_[k];
    const double tol = params_.keep_abs_tolerance;
    const bool cost_ok =
        out.e_now <= out.e_plan + tol && (out.e_now > 0.5 * out.e_plan || out.e_plan <= tol);
    current_ok = free;
    if (free && cost_ok) {
      out.action = CycleAction::kKept;
      out.message = "kept (e_now " + format_number(out.e_now) + ", e_plan " +
                    format_number(out.e_plan) + ", clearance " + format_number(clearance) + " m)";
      return out;
    }
  }
  // Re-plan: warm-started, or from a straight line after repeated failures.
  const bool restart = failed_attempts_ > params_.max_failed_attempts || !has_trajectory_;
  Stopwatch sw;
  PlanResult plan = solve(t_s, q, v, !restart);
  out.solves = 1;
  out.plan_ms = sw.elapsed_ms();
  out.budget_missed = out.plan_ms > params_.cycle_budget_ms;
  const bool adopted = plan.collision_free() && !out.budget_missed;
  out.last_plan = plan;
  if (adopted) {
    trajectory_ = plan.trajectory;
    has_trajectory_ = true;
    plan_costs_.resize(trajectory_.size());
    for (int k = 0; k < trajectory_.size(); ++k)
      plan_costs_[k] = state_obstacle_cost(trajectory_.time(k), trajectory_.q(k));
    failed_attempts_ = 0;
    if (restart && replans_ + recoveries_ > 0) {
      ++recoveries_;
      out.action = CycleAction::kRecovered;
    } else {
      ++replans_;
      out.action = CycleAction::kReplanned;
    }
    out.message = plan.message;
    return out;
  }
  ++failed_attempts_;
  out.message = out.budget_missed ? "re-plan took " + format_number(out.plan_ms) +
                                        " ms, over the budget; discarded"
                                  : "re-plan failed: " + plan.message;
  if (current_ok) {
    out.action = CycleAction::kKeptAfterFailedReplan;
    return out;
  }
  has_trajectory_ = false;
  out.action = CycleAction::kStopped;
  return out;
}

}  // namespace rhap::planning
