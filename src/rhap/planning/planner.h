#pragma once
// GPMP2 (Mukadam et al. 2018) on rhap's factor graph: MAP trajectory of support states
// x_k = [q_k; q̇_k] at t0 + k·Δt under
//   start/goal priors + GP prior (constant velocity, Qc) + obstacle hinges at every state
//   (+ check_inter GP-interpolated obstacle states per interval) + velocity/position limit hinges,
// solved by Levenberg–Marquardt from a straight line, then checked densely for collisions and
// velocity limits along the continuous trajectory. Obstacle factors of state k query the
// (timed) field at state k's absolute time t0 + k·Δt.
#include <memory>
#include <string>

#include "rhap/core/timer.h"
#include "rhap/distance/field.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/graph/levenberg_marquardt.h"
#include "rhap/planning/dense_check.h"
#include "rhap/planning/obstacle_factor.h"
#include "rhap/planning/trajectory.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

struct PlannerParams {
  double qc = 1.0;               // isotropic power-spectral density Qc = qc·I of the GP prior
  ObstacleCostParams obstacle;   // ε (epsilon_m) and σ_obs of the obstacle hinges
  int check_inter = 0;           // GP-interpolated obstacle states per interval (0 = none)
  double prior_sigma = 1e-4;     // σ of the start and goal priors on q and q̇
  bool velocity_limits = true;   // velocity-limit hinges on every support state
  int velocity_check_inter = 0;  // ... and on this many interpolated states per interval
  bool position_limits = false;  // joint-position limit hinges (off in the original release)
  double limit_sigma = 1e-3;     // σ of the limit hinges (GPMP2 default)
  double limit_threshold =
      1e-3;  // hinges start this far inside the limit (joint units: m/s, rad/s, m, rad; GPMP2)
  int collision_check_inter = 10;  // dense check: states per interval for the final check
  graph::LmParams lm;              // the solver (GTSAM-like defaults)

  // The authors' HSR settings (reference §1.4): Qc 0.1·I, ε 0.5 m, σ_obs 0.1, prior σ 1e-4,
  // velocity limits on (σ 1e-3), no interpolated factors, LM λ₀ 100, rel. tol 1e-2, 50 iterations.
  static PlannerParams original_release();
  // rhap's HSR preset: the original with a stiffer GP prior (Qc 1e-3·I: the HSR accelerates
  // gently, 0.17 m/s in seconds) and the velocity hinges starting 0.01 inside the limits, so the
  // limits hold along the continuous trajectory, not only at the support states, without
  // interpolated factors; LM λ₀ = 1 (from the straight line, λ₀ = 100 only costs iterations).
  // docs/planning.md has the evidence.
  static PlannerParams rhap_hsr();
  // GPMP2's 2-D point-robot example settings (issue 3): Qc = I, ε 0.2, σ_obs 0.1, check_inter 5.
  static PlannerParams point2d_example();
  // By name: "original", "rhap", "point2d", or "default" (rhap for a mobile base, point2d
  // otherwise). Throws rhap::Error for an unknown name, listing the allowed ones.
  static PlannerParams preset(const std::string& name, robot::BaseType base);

  template <class V>
  void visit(V& v) {
    v.field("qc", qc, "Qc = qc·I, the GP prior's power-spectral density");
    v.group("obstacle", obstacle, "the obstacle hinges");
    v.field("check_inter", check_inter, "GP-interpolated obstacle states per interval");
    v.field("prior_sigma", prior_sigma, "σ of the start and goal priors on q and q̇");
    v.field("velocity_limits", velocity_limits, "velocity-limit hinges on every support state");
    v.field("velocity_check_inter", velocity_check_inter, "... and on interpolated states");
    v.field("position_limits", position_limits, "joint-position limit hinges");
    v.field("limit_sigma", limit_sigma, "σ of the limit hinges");
    v.field("limit_threshold", limit_threshold,
            "limit hinges start this far inside the limit (joint units)");
    v.field("collision_check_inter", collision_check_inter, "dense check: states per interval");
    v.group("lm", lm, "the Levenberg–Marquardt solver");
  }
  // Throws rhap::Error naming the bad field.
  void validate() const;
};

struct PlanRequest {
  VecX start_q, goal_q;        // configurations (dof)
  VecX start_v, goal_v;        // velocities; empty = zero
  double total_time_s = 10.0;  // duration of the trajectory
  int num_states = 20;         // support states including start and goal (>= 2)
  double t0_s = 0.0;           // absolute time of the start state (fields are queried at it)
};

// The verdict on a plan. Whether the solver converged is separate (PlanResult::solve.status:
// converged, iteration limit, damping overflow, …): GPMP2 often stops at its iteration limit with
// a good trajectory, so a collision-free plan is usable whatever the solver's reason to stop.
enum class PlanStatus {
  kCollisionFree,      // solved; the dense check found no collision and no joint too fast
  kInCollision,        // solved, but the dense check found a collision: do not execute
  kStartInCollision,   // the start itself is in collision (planned anyway; flagged)
  kGoalInCollision,    // the goal itself is in collision at the end time (planned anyway)
  kOverVelocityLimit,  // collision-free, but a joint exceeds its velocity limit somewhere
  kInvalidRequest,     // try_plan only: the request failed validate() (message says why)
  kSolverFailed,       // the solver failed numerically; the trajectory is the best iterate
};
const char* to_string(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kSolverFailed;
  std::string message;
  Trajectory trajectory;
  graph::SolveResult solve;
  TrajectoryCheck check;
  Timings timings;  // stages "build", "solve", "check"
  bool collision_free() const { return status == PlanStatus::kCollisionFree; }
  // Clear of everything the field knows, whatever the velocities (kCollisionFree or
  // kOverVelocityLimit): what the receding horizon adopts, its executor tracking the trajectory
  // within the robot's limits.
  bool clear_of_obstacles() const {
    return status == PlanStatus::kCollisionFree || status == PlanStatus::kOverVelocityLimit;
  }
  // One line: verdict, solver status and iterations, clearance, velocity ratio, time.
  std::string brief() const;
};

// A lower bound on the duration of start → goal within the velocity limits: every joint at its
// limit the whole way (a planar base's translation at its faster axis), the slowest joint
// decides. A request shorter than this ends kOverVelocityLimit, its message giving this bound.
double minimum_duration_s(const robot::RobotModel& robot, const VecX& start, const VecX& goal);

template <int D>
class Planner {
 public:
  Planner(std::shared_ptr<const robot::RobotModel> robot,
          std::shared_ptr<const distance::TimedField<D>> field, const PlannerParams& params);

  // Plans from a straight line, or from `initial` (same number of states) when given.
  // Throws rhap::Error on invalid requests (sizes, NaN, limits, times, state counts).
  PlanResult plan(const PlanRequest& request, const Trajectory* initial = nullptr) const;
  // The same, but an invalid request comes back as PlanStatus::kInvalidRequest with the reason
  // in `message` instead of an exception (for loops that must go on, e.g. a receding horizon).
  PlanResult try_plan(const PlanRequest& request, const Trajectory* initial = nullptr) const;

  graph::FactorGraph build_graph(const PlanRequest& request) const;
  TrajectoryCheck check_trajectory(const Trajectory& trajectory, int per_interval) const;
  void validate(const PlanRequest& request) const;

  const PlannerParams& params() const { return params_; }
  const robot::RobotModel& robot() const { return *robot_; }

 private:
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const distance::TimedField<D>> field_;
  PlannerParams params_;
  MatX Qc_;
};

}  // namespace rhap::planning
