#include "rhap/planning/planner.h"

#include <cmath>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/planning/gp_prior_factor.h"
#include "rhap/planning/interpolated_factors.h"
#include "rhap/planning/interpolation.h"
#include "rhap/planning/limit_factor.h"
#include "rhap/planning/prior_factor.h"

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
  p.limit_threshold_m = 0.01;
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

void PlannerParams::validate() const {
  const auto need = [](bool ok, const char* what) { check(ok, "PlannerParams", what); };
  need(std::isfinite(qc) && qc > 0, "qc must be finite and > 0");
  need(std::isfinite(obstacle.epsilon_m) && obstacle.epsilon_m >= 0, "epsilon_m must be >= 0");
  need(std::isfinite(obstacle.sigma) && obstacle.sigma > 0, "obstacle sigma must be > 0");
  need(check_inter >= 0 && velocity_check_inter >= 0, "interpolation counts must be >= 0");
  need(collision_check_inter >= 1, "collision_check_inter must be >= 1");
  need(std::isfinite(prior_sigma) && prior_sigma > 0, "prior_sigma must be > 0");
  need(std::isfinite(limit_sigma) && limit_sigma > 0, "limit_sigma must be > 0");
  need(std::isfinite(limit_threshold_m) && limit_threshold_m >= 0, "limit threshold must be >= 0");
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kCollisionFree:
      return "collision_free";
    case PlanStatus::kInCollision:
      return "in_collision";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kSolverFailed:
      return "solver_failed";
  }
  return "unknown";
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
  const double dt = r.total_time_s / (n - 1);
  const robot::BaseType base = robot_->base_type();
  const int yaw = base == robot::BaseType::kPlanarSE2 ? 2 : -1;
  const VecX zero = VecX::Zero(d);
  graph::FactorGraph g;
  g.add(std::make_shared<StatePriorFactor>(0, r.start_q, r.start_v.size() ? r.start_v : zero,
                                           params_.prior_sigma, params_.prior_sigma, yaw));
  g.add(std::make_shared<StatePriorFactor>(n - 1, r.goal_q, r.goal_v.size() ? r.goal_v : zero,
                                           params_.prior_sigma, params_.prior_sigma, yaw));
  const robot::JointLimits& lim = robot_->limits();
  const bool vel = params_.velocity_limits && lim.velocity_max.allFinite();
  const bool pos = params_.position_limits &&
                   (lim.lower.array().isFinite().any() || lim.upper.array().isFinite().any());
  std::vector<gp::GpInterpolator> obstacle_interp, velocity_interp;
  for (int j = 1; j <= params_.check_inter; ++j) {
    obstacle_interp.emplace_back(dt * j / (params_.check_inter + 1), dt, Qc_);
  }
  if (vel) {
    for (int j = 1; j <= params_.velocity_check_inter; ++j) {
      velocity_interp.emplace_back(dt * j / (params_.velocity_check_inter + 1), dt, Qc_);
    }
  }
  // Every interval has the same Δt: the GP prior's whitening is computed once.
  const auto gp_constants = GpPriorConstants::make(base, dt, Qc_);
  for (int k = 0; k < n; ++k) {
    const double t_k = r.t0_s + k * dt;
    g.add(std::make_shared<ObstacleFactor<D>>(k, robot_, field_, t_k, params_.obstacle));
    if (vel) {
      g.add(std::make_shared<LimitFactor>(k, LimitFactor::Part::kVelocity, -lim.velocity_max,
                                          lim.velocity_max, params_.limit_sigma,
                                          params_.limit_threshold_m));
    }
    if (pos) {
      g.add(std::make_shared<LimitFactor>(k, LimitFactor::Part::kPosition, lim.lower, lim.upper,
                                          params_.limit_sigma, params_.limit_threshold_m));
    }
    if (k + 1 == n) break;
    g.add(std::make_shared<GpPriorFactor>(k, k + 1, gp_constants));
    for (const auto& ip : obstacle_interp) {
      g.add(std::make_shared<InterpolatedObstacleFactor<D>>(k, k + 1, robot_, field_, t_k, ip,
                                                            params_.obstacle));
    }
    for (const auto& ip : velocity_interp) {
      g.add(std::make_shared<InterpolatedVelocityLimitFactor>(
          k, k + 1, base, ip, lim.velocity_max, params_.limit_sigma, params_.limit_threshold_m));
    }
  }
  return g;
}

template <int D>
TrajectoryCheck Planner<D>::check_trajectory(const Trajectory& t, int per_interval) const {
  TrajectoryCheck c;
  const VecX& vmax = robot_->limits().velocity_max;
  VecX h, dist, q, v;
  const auto visit = [&](double time_s, const VecX& qq, const VecX& vv) {
    sphere_hinges<D>(*robot_, *field_, time_s, 0.0, qq, &h, nullptr, &dist);
    const double m = dist.minCoeff();
    if (m < c.min_clearance_m) c.min_clearance_m = m;
    if (m < 0.0 && c.collision_free) {
      c.collision_free = false;
      c.first_collision_time_s = time_s;
    }
    for (int j = 0; j < vv.size(); ++j) {
      if (std::isfinite(vmax[j])) {
        c.max_velocity_ratio = std::max(c.max_velocity_ratio, std::abs(vv[j]) / vmax[j]);
      }
    }
    ++c.checked_states;
  };
  // Every interval has the same Δt, so the interpolators (Λ(τ), Ψ(τ)) are built once.
  std::vector<gp::GpInterpolator> interp;
  for (int j = 1; j < per_interval && t.size() > 1; ++j) {
    interp.emplace_back(t.dt_s * j / per_interval, t.dt_s, t.Qc);
  }
  for (int k = 0; k + 1 < t.size(); ++k) {
    visit(t.time(k), t.q(k), t.v(k));
    for (int j = 1; j < per_interval; ++j) {
      const gp::GpInterpolator& ip = interp[j - 1];
      interpolate_state(t.base, t.states[k], t.states[k + 1], ip, &q, &v);
      visit(t.time(k) + ip.tau_s(), q, v);
    }
  }
  visit(t.time(t.size() - 1), t.q(t.size() - 1), t.v(t.size() - 1));
  return c;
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
  result.build_ms = sw.elapsed_ms();
  sw.restart();
  // One workspace per thread, kept across plans: re-planning a problem of the same shape (the
  // receding horizon, the benchmarks) reuses its Jacobian and normal-equation buffers.
  thread_local graph::SolverWorkspace workspace;
  result.solve = graph::solve_lm(g, &values, params_.lm, &workspace);
  result.solve_ms = sw.elapsed_ms();
  result.trajectory = init;
  result.trajectory.t0_s = r.t0_s;
  result.trajectory.dt_s = r.total_time_s / (r.num_states - 1);
  result.trajectory.Qc = Qc_;
  result.trajectory.states = values.vars();
  sw.restart();
  result.check = check_trajectory(result.trajectory, params_.collision_check_inter);
  result.check_ms = sw.elapsed_ms();
  // Is the start itself in collision?
  VecX h, dist;
  sphere_hinges<D>(*robot_, *field_, r.t0_s, 0.0, r.start_q, &h, nullptr, &dist);
  std::ostringstream msg;
  if (result.solve.status == graph::SolveStatus::kNumericalFailure ||
      result.solve.status == graph::SolveStatus::kInvalidInput) {
    result.status = PlanStatus::kSolverFailed;
    msg << "solver failed: " << result.solve.message;
  } else if (dist.minCoeff() < 0.0) {
    result.status = PlanStatus::kStartInCollision;
    msg << "the start configuration is in collision (clearance " << dist.minCoeff()
        << " m); planned anyway, do not trust the result";
  } else if (!result.check.collision_free) {
    result.status = PlanStatus::kInCollision;
    msg << "the optimised trajectory collides at t = " << result.check.first_collision_time_s
        << " s (min clearance " << result.check.min_clearance_m << " m)";
  } else {
    result.status = PlanStatus::kCollisionFree;
    msg << "collision-free, min clearance " << result.check.min_clearance_m << " m";
  }
  result.message = msg.str();
  result.total_ms = total.elapsed_ms();
  return result;
}

template class Planner<2>;
template class Planner<3>;

}  // namespace rhap::planning
