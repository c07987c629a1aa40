#include "rhap/planning/planner.h"

#include <cmath>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/gp/se2.h"
#include "rhap/planning/gp_problem.h"

namespace rhap::planning {

PlannerParams PlannerParams::original_release() {
  PlannerParams p;
  p.qc = 0.1;
  p.obstacle.epsilon_m = 0.5;
  p.obstacle.sigma = 0.1;
  p.check_inter = 0;
  p.prior_sigma = 1e-4;
  p.velocity_limits = true;
  p.velocity_check_inter = 0;
  p.lm = graph::LmParams::gpmp2_original();
  return p;
}

PlannerParams PlannerParams::rhap_hsr() {
  PlannerParams p = original_release();
  p.qc = 1e-3;
  p.limit_threshold = 0.01;
  p.lm.lambda_initial = 1.0;
  return p;
}

PlannerParams PlannerParams::point2d_example() {
  PlannerParams p;
  p.qc = 1.0;
  p.obstacle.epsilon_m = 0.2;
  p.obstacle.sigma = 0.1;
  p.check_inter = 5;
  p.velocity_limits = false;
  p.lm = graph::LmParams::gpmp2_original();
  return p;
}

PlannerParams PlannerParams::preset(const std::string& name, robot::BaseType base) {
  if (name == "original") return original_release();
  if (name == "rhap") return rhap_hsr();
  if (name == "point2d") return point2d_example();
  if (name == "default")
    return base == robot::BaseType::kPlanarSE2 ? rhap_hsr() : point2d_example();
  throw Error("--preset: unknown preset '" + name + "'; use default, original, rhap or point2d");
}

void PlannerParams::validate() const {
  const auto need = [](bool ok, const std::string& what) { check(ok, "PlannerParams", what); };
  need(std::isfinite(qc) && qc > 0, "qc must be finite and > 0");
  need(std::isfinite(obstacle.epsilon_m) && obstacle.epsilon_m >= 0, "epsilon_m must be >= 0");
  need(std::isfinite(obstacle.sigma) && obstacle.sigma > 0, "obstacle sigma must be > 0");
  need(check_inter >= 0, "check_inter = " + std::to_string(check_inter) + " must be >= 0");
  need(velocity_check_inter >= 0,
       "velocity_check_inter = " + std::to_string(velocity_check_inter) + " must be >= 0");
  need(collision_check_inter >= 1, "collision_check_inter must be >= 1");
  need(std::isfinite(prior_sigma) && prior_sigma > 0, "prior_sigma must be > 0");
  need(std::isfinite(limit_sigma) && limit_sigma > 0, "limit_sigma must be > 0");
  need(std::isfinite(limit_threshold) && limit_threshold >= 0, "limit threshold must be >= 0");
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kCollisionFree:
      return "collision_free";
    case PlanStatus::kInCollision:
      return "in_collision";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlanStatus::kOverVelocityLimit:
      return "over_velocity_limit";
    case PlanStatus::kInvalidRequest:
      return "invalid_request";
    case PlanStatus::kSolverFailed:
      return "solver_failed";
  }
  return "unknown";
}

double minimum_duration_s(const robot::RobotModel& robot, const VecX& start, const VecX& goal) {
  const VecX& vmax = robot.limits().velocity_max;
  double t = 0.0;
  int j0 = 0;
  if (robot.base_type() == robot::BaseType::kPlanarSE2) {
    const double v = std::max(vmax[0], vmax[1]);
    if (std::isfinite(v) && v > 0) t = (goal.head<2>() - start.head<2>()).norm() / v;
    if (std::isfinite(vmax[2]) && vmax[2] > 0)
      t = std::max(t, std::abs(gp::se2::wrap_angle(goal[2] - start[2])) / vmax[2]);
    j0 = 3;
  }
  for (int j = j0; j < vmax.size(); ++j)
    if (std::isfinite(vmax[j]) && vmax[j] > 0)
      t = std::max(t, std::abs(goal[j] - start[j]) / vmax[j]);
  return t;
}

template <int D>
Planner<D>::Planner(std::shared_ptr<const robot::RobotModel> robot,
                    std::shared_ptr<const distance::TimedField<D>> field,
                    const PlannerParams& params)
    : robot_(std::move(robot)), field_(std::move(field)), params_(params) {
  check(robot_ != nullptr && field_ != nullptr, "Planner", "robot and field are required");
  check(robot_->workspace_dim() == D || D == 3, "Planner",
        "a planar robot needs a 2-D field or a 3-D one; this robot is " +
            std::to_string(robot_->workspace_dim()) + "-D");
  params_.validate();
  Qc_ = params_.qc * MatX::Identity(robot_->dof(), robot_->dof());
}

template <int D>
void Planner<D>::validate(const PlanRequest& r) const {
  const int d = robot_->dof();
  const auto sized = [&](const VecX& v, const char* what, bool may_be_empty) {
    if (may_be_empty && v.size() == 0) return;
    check(v.size() == d, "plan request",
          std::string(what) + " has " + std::to_string(v.size()) + " values; the robot '" +
              robot_->name() + "' has " + std::to_string(d) + " degrees of freedom");
    check(v.allFinite(), "plan request", std::string(what) + " contains NaN or infinity");
  };
  sized(r.start_q, "start", false);
  sized(r.goal_q, "goal", false);
  sized(r.start_v, "start velocity", true);
  sized(r.goal_v, "goal velocity", true);
  check(std::isfinite(r.total_time_s) && r.total_time_s > 0, "plan request",
        "total time must be finite and > 0 s");
  check(r.num_states >= 2, "plan request", "needs at least 2 states (start and goal)");
  check(std::isfinite(r.t0_s), "plan request", "start time must be finite");
  const robot::JointLimits& lim = robot_->limits();
  const auto names = robot_->joint_names();
  for (int j = 0; j < d; ++j) {
    for (const auto& [q, what] : {std::pair{&r.start_q, "start"}, std::pair{&r.goal_q, "goal"}}) {
      if ((*q)[j] < lim.lower[j] || (*q)[j] > lim.upper[j]) {
        std::ostringstream os;
        os << what << " joint " << names[j] << " = " << (*q)[j] << " is outside its limits ["
           << lim.lower[j] << ", " << lim.upper[j] << "]";
        throw Error("plan request: " + os.str());
      }
    }
  }
}

template <int D>
graph::FactorGraph Planner<D>::build_graph(const PlanRequest& r) const {
  const int d = robot_->dof();
  const int n = r.num_states;
  const int yaw = robot_->base_type() == robot::BaseType::kPlanarSE2 ? 2 : -1;
  const VecX zero = VecX::Zero(d);
  GpProblem<D> problem(robot_, n, r.t0_s, r.total_time_s / (n - 1), Qc_);
  problem.prior(0, r.start_q, r.start_v.size() ? r.start_v : zero, params_.prior_sigma,
                params_.prior_sigma, yaw);
  problem.prior(n - 1, r.goal_q, r.goal_v.size() ? r.goal_v : zero, params_.prior_sigma,
                params_.prior_sigma, yaw);
  problem.obstacles(field_, params_.obstacle, params_.check_inter);
  const robot::JointLimits& lim = robot_->limits();
  if (params_.velocity_limits && lim.velocity_max.allFinite()) {
    problem.velocity_limits({-lim.velocity_max, lim.velocity_max, params_.limit_sigma,
                             params_.limit_threshold, params_.velocity_check_inter});
  }
  if (params_.position_limits &&
      (lim.lower.array().isFinite().any() || lim.upper.array().isFinite().any())) {
    problem.position_limits(
        {lim.lower, lim.upper, params_.limit_sigma, params_.limit_threshold, 0});
  }
  return problem.build();
}

template <int D>
TrajectoryCheck Planner<D>::check_trajectory(const Trajectory& t, int per_interval) const {
  return dense_check<D>(*robot_, *field_, t, per_interval, t.t0_s);
}

template <int D>
PlanResult Planner<D>::plan(const PlanRequest& r, const Trajectory* initial) const {
  Stopwatch total;
  validate(r);
  PlanResult result;
  Stopwatch sw;
  const graph::FactorGraph g = build_graph(r);
  Trajectory init = initial ? *initial
                            : straight_line(r.start_q, r.goal_q, r.t0_s, r.total_time_s,
                                            r.num_states, robot_->base_type(), Qc_);
  check(init.size() == r.num_states, "Planner::plan",
        "the initial trajectory has " + std::to_string(init.size()) + " states, the request " +
            std::to_string(r.num_states));
  graph::Values values(init.states);
  result.timings.add("build", sw.elapsed_ms());
  sw.restart();
  // One workspace per thread, kept across plans: re-planning a problem of the same shape (the
  // receding horizon, the benchmarks) reuses its Jacobian and normal-equation buffers.
  thread_local graph::SolverWorkspace workspace;
  result.solve = graph::solve_lm(g, &values, params_.lm, &workspace);
  result.timings.add("solve", sw.elapsed_ms());
  result.trajectory = init;
  result.trajectory.t0_s = r.t0_s;
  result.trajectory.dt_s = r.total_time_s / (r.num_states - 1);
  result.trajectory.Qc = Qc_;
  result.trajectory.states = values.vars();
  sw.restart();
  result.check = check_trajectory(result.trajectory, params_.collision_check_inter);
  result.timings.add("check", sw.elapsed_ms());
  // Are the start or the goal themselves in collision?
  VecX h, start_d, goal_d;
  sphere_hinges<D>(*robot_, *field_, r.t0_s, 0.0, r.start_q, &h, nullptr, &start_d);
  sphere_hinges<D>(*robot_, *field_, r.t0_s + r.total_time_s, 0.0, r.goal_q, &h, nullptr, &goal_d);
  std::ostringstream msg;
  if (result.solve.status == graph::SolveStatus::kNumericalFailure ||
      result.solve.status == graph::SolveStatus::kInvalidInput) {
    result.status = PlanStatus::kSolverFailed;
    msg << "solver failed: " << result.solve.message;
  } else if (start_d.minCoeff() < 0.0) {
    result.status = PlanStatus::kStartInCollision;
    msg << "the start configuration is in collision (clearance " << start_d.minCoeff()
        << " m); planned anyway, do not trust the result";
  } else if (goal_d.minCoeff() < 0.0) {
    result.status = PlanStatus::kGoalInCollision;
    msg << "the goal configuration is in collision at t = " << r.t0_s + r.total_time_s
        << " s (clearance " << goal_d.minCoeff() << " m); planned anyway, do not execute";
  } else if (!result.check.collision_free) {
    result.status = PlanStatus::kInCollision;
    msg << "the optimised trajectory collides at t = " << result.check.first_collision_time_s
        << " s (min clearance " << result.check.min_clearance_m << " m)";
  } else if (!result.check.within_velocity_limits()) {
    result.status = PlanStatus::kOverVelocityLimit;
    msg << "collision-free, but a joint moves at " << result.check.max_velocity_ratio
        << "x its velocity limit; do not execute";
    const double t_min = minimum_duration_s(*robot_, r.start_q, r.goal_q);
    if (r.total_time_s < t_min) {
      msg << " (the move needs at least " << t_min << " s at the limits; " << r.total_time_s
          << " s were asked)";
    } else {
      msg << " (more time or more states may help)";
    }
  } else {
    result.status = PlanStatus::kCollisionFree;
    msg << "collision-free, min clearance " << result.check.min_clearance_m << " m";
  }
  result.message = msg.str();
  result.timings.set_total_ms(total.elapsed_ms());
  return result;
}

template <int D>
PlanResult Planner<D>::try_plan(const PlanRequest& r, const Trajectory* initial) const {
  try {
    validate(r);
  } catch (const Error& e) {
    PlanResult out;
    out.status = PlanStatus::kInvalidRequest;
    out.message = e.what();
    return out;
  }
  return plan(r, initial);
}

std::string PlanResult::brief() const {
  std::ostringstream os;
  os << to_string(status) << " (solver " << graph::to_string(solve.status) << " after "
     << solve.iterations << " iterations, cost " << solve.initial_cost << " -> " << solve.final_cost
     << "), min clearance " << check.min_clearance_m << " m, max velocity/limit "
     << check.max_velocity_ratio << ", " << timings.total_ms() << " ms";
  return os.str();
}

template class Planner<2>;
template class Planner<3>;

}  // namespace rhap::planning
