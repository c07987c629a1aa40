#pragma once
// RHAP-GPMP2's receding-horizon policy (paper Sec. RHAP-GPMP2; the released PlanningServer,
// reference §1.4). At each check tick, with the current state x(t) and the live (timed) fields:
//   1. goal reached (|Δx|, |Δy| ≤ 0.05 m, |Δθ| ≤ 0.1 rad, joints ≤ 0.02) → done;
//   2. keep the current trajectory while it is collision-free from t on (dense check) and its
//      remaining obstacle cost e_now stays in (½·e_plan, e_plan] (+ a small absolute tolerance),
//      e_plan being the same states' cost when it was optimised;
//   3. otherwise re-optimise from x(t) from `candidates` initialisations (candidates.h): the
//      previous solution shifted in time, the straight line (or a base path guess when one is
//      given), and that path bent to pass each moving obstacle on its left and on its right; the
//      cheapest collision-free result is adopted (ties: the earlier candidate). A re-plan with no
//      collision-free result counts as a failed attempt, and after more than max_failed_attempts
//      in a row the shifted previous solution is left out (a recovery). candidates = 1 is the
//      release's policy (warm start; straight-line restart);
//   4. with no collision-free plan to the goal and none to keep, and standing still predicted to
//      be unsafe, evade (evasion.h): plan to the best-ranked nearby waypoint that stays free over
//      the horizon, follow it while it stays free, and try the goal again at every tick; when no
//      waypoint stays free, escape along the plan that keeps the most clearance, if it keeps more
//      than standing still would (the one exception to the rule below, flagged in the message);
//   5. with nothing collision-free at all, stop: hold the current configuration (reported).
// The trajectory it hands out has always passed the dense collision check at the time it was
// adopted or kept; a re-plan over cycle_budget_ms is discarded (keep the last checked one, or
// evade, or stop). The budget is measured on the wall clock, or charged by a fixed cost model
// (BudgetClock::kModel) so that simulated runs do not depend on the machine's load.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rhap/distance/field.h"
#include "rhap/planning/candidates.h"
#include "rhap/planning/evasion.h"
#include "rhap/planning/planner.h"

namespace rhap::planning {

// How a re-plan's time is counted against cycle_budget_ms.
enum class BudgetClock {
  kWall,   // measured wall-clock time of the cycle's solves (a real robot)
  kModel,  // Σ over solves of LM iterations × support states × model_ms_per_state_iteration
};
const char* to_string(BudgetClock c);
// "wall" | "model" (rhap::Error otherwise).
BudgetClock parse_budget_clock(const std::string& name);

struct RecedingHorizonParams {
  PlannerParams planner = PlannerParams::rhap_hsr();  // each solve
  double support_dt_s = 0.5;                          // spacing of support states (release: 0.5 s)
  int min_states = 3;                                 // support states of a plan, at least ...
  int max_states = 60;               // ... and at most (longer plans get a wider spacing)
  double speed_fraction = 0.8;       // the time estimate drives each joint at this × its limit
  double min_time_s = 2.0;           // shortest plan duration
  int max_failed_attempts = 3;       // more failures in a row → restart from a straight line
  double keep_abs_tolerance = 1e-3;  // absolute slack of the keep test (cost units)
  int check_per_interval = 10;       // dense collision check resolution
  double goal_position_tol_m = 0.05;
  double goal_yaw_tol_rad = 0.1;
  double goal_joint_tol = 0.02;
  double cycle_budget_ms = 250.0;  // a re-plan slower than this is discarded
  BudgetClock budget_clock = BudgetClock::kWall;
  // kModel's cost of one LM iteration per support state (HSR: ≈ 8–9 µs measured, with margin).
  double model_ms_per_state_iteration = 0.02;
  int candidates = 4;         // initialisations optimised per re-plan (1: the release's policy)
  int candidate_threads = 0;  // threads for them (0: the OpenMP setting, core/parallel.h)
  // Left/right candidates pass an obstacle at r_obstacle + r_footprint + this (r_footprint: the
  // robot's horizontal extent around its base at the current configuration).
  double pass_margin_m = 0.25;
  // Among collision-free candidates, those whose clearance reaches this are preferred (then the
  // cheapest); without one, the largest clearance wins: plans that pass predicted people with
  // room to spare beat just-in-time ones, which an early prediction error turns into a block.
  double comfort_clearance_m = 0.2;
  // The shifted previous plan is replaced by another candidate only with this much more of that
  // clearance, or as much clearance at a cost lower by this fraction: prediction noise must not
  // flip the side the robot passes a person on from one tick to the next.
  double switch_clearance_m = 0.1;
  double switch_cost_fraction = 0.2;
  EvasionParams evasion;
  template <class V>
  void visit(V& v) {
    v.group("planner", planner, "each solve (planning::PlannerParams; default rhap_hsr)");
    v.field("support_dt_s", support_dt_s, "spacing of support states");
    v.field("min_states", min_states, "support states of a plan, at least ...");
    v.field("max_states", max_states, "... and at most (longer plans get a wider spacing)");
    v.field("speed_fraction", speed_fraction,
            "the time estimate drives each joint at this × its limit");
    v.field("min_time_s", min_time_s, "shortest plan duration");
    v.field("max_failed_attempts", max_failed_attempts,
            "failures in a row before a straight-line restart");
    v.field("keep_abs_tolerance", keep_abs_tolerance,
            "absolute slack of the keep test (cost units)");
    v.field("check_per_interval", check_per_interval, "dense collision check resolution");
    v.field("goal_position_tol_m", goal_position_tol_m, "at the goal: base position within this");
    v.field("goal_yaw_tol_rad", goal_yaw_tol_rad, "... yaw within this");
    v.field("goal_joint_tol", goal_joint_tol, "... every other joint within this");
    v.field("cycle_budget_ms", cycle_budget_ms, "a re-plan slower than this is discarded");
    v.choice(
        "budget_clock", budget_clock, [](BudgetClock c) { return to_string(c); },
        parse_budget_clock, "wall or model");
    v.field("model_ms_per_state_iteration", model_ms_per_state_iteration,
            "model clock: cost of one LM iteration per support state");
    v.field("candidates", candidates, "initialisations optimised per re-plan");
    v.field("candidate_threads", candidate_threads, "threads for them (0: the OpenMP setting)");
    v.field("pass_margin_m", pass_margin_m,
            "left/right candidates pass an obstacle with this margin");
    v.field("comfort_clearance_m", comfort_clearance_m,
            "candidates with this clearance are preferred");
    v.field("switch_clearance_m", switch_clearance_m,
            "another candidate replaces the shifted plan with this much more clearance ...");
    v.field("switch_cost_fraction", switch_cost_fraction, "... or a cost lower by this fraction");
    v.group("evasion", evasion, "escaping a threat when no plan reaches the goal");
  }
  void validate() const;
};

enum class CycleAction {
  kGoalReached,            // at the goal: hold
  kKept,                   // the current trajectory is still good
  kReplanned,              // a new collision-free trajectory (warm-started)
  kRecovered,              // a new collision-free trajectory from a straight-line restart
  kKeptAfterFailedReplan,  // re-planning failed but the current trajectory is still collision-free
  kEvaded,                 // no plan to the goal: a new plan to a safe waypoint
  kStopped,                // no collision-free trajectory: hold the current configuration
};
const char* to_string(CycleAction a);

struct CycleResult {
  CycleAction action = CycleAction::kStopped;
  std::string message;
  double e_now = 0.0, e_plan = 0.0;  // the keep test's costs (when a trajectory existed)
  Timings timings;                   // "solve": wall-clock time spent in this cycle's solves
  double charged_ms = 0.0;           // ... as counted against the budget (BudgetClock)
  int solves = 0;
  int chosen_candidate = -1;  // index of the adopted goal-plan candidate (−1: none)
  bool evading = false;       // the trajectory handed out leads to an evasion waypoint
  bool budget_missed = false;
  PlanResult last_plan;  // the last solve of this cycle (when solves > 0)
};

// What one cycle plans against, handed over by the caller each cycle (the planner keeps no field
// of its own between cycles): the timed field every plan is checked against (walls and furniture
// and the people's predicted positions), and optionally the part of it that never moves (an
// escape, step 4, must keep clear of it: only people may be closer than planned) and what moves
// in it (the predicted people the composite holds; the left/right candidates of step 3).
struct CycleWorld {
  std::shared_ptr<const distance::TimedField3> field;            // required
  std::shared_ptr<const distance::DistanceField3> static_field;  // optional
  std::vector<MovingObstacle> moving_obstacles;                  // optional
};

class RecedingHorizonPlanner {
 public:
  explicit RecedingHorizonPlanner(std::shared_ptr<const robot::RobotModel> robot,
                                  RecedingHorizonParams params = {});
  // Starts a new task (forgets the current trajectory). goal_q of size dof, finite, inside the
  // joint limits (rhap::Error otherwise).
  void set_goal(const VecX& goal_q);
  // One check tick at absolute time t_s with the robot's current configuration and velocity
  // (velocities in the planner's coordinates: body frame for an SE(2) base) against this cycle's
  // world (rhap::Error when world.field is null).
  CycleResult cycle(double t_s, const VecX& q, const VecX& v, CycleWorld world);
  // What to execute: valid when has_trajectory(); after kStopped / kGoalReached, none.
  bool has_trajectory() const { return has_trajectory_; }
  const Trajectory& trajectory() const { return trajectory_; }
  bool goal_reached(const VecX& q) const;
  // Duration the planner would give a plan from q to the goal.
  double estimate_time_s(const VecX& q) const;
  // Optional: a collision-free base path (x, y points) from a position to the goal's base, used
  // to initialise the first plan and every straight-line restart (GPMP2 from a straight line
  // through a wall finds no way around it). Empty result = no guess (straight line).
  using BasePathGuess = std::function<std::vector<Vec2>(const Vec2& from_m)>;
  void set_base_path_guess(BasePathGuess guess) { base_guess_ = std::move(guess); }
  // The world of the last cycle (empty before the first).
  const CycleWorld& world() const { return world_; }
  bool evading() const { return evading_; }
  int evasions() const { return evasions_; }
  const RecedingHorizonParams& params() const { return params_; }
  int replans() const { return replans_; }
  int recoveries() const { return recoveries_; }

 private:
  // ½‖h/σ_obs‖² of the obstacle hinges of configuration q at time t_s.
  double state_obstacle_cost(double t_s, const VecX& q) const;
  // Its sum over the support states with t ≥ t_s (the keep test's cost).
  double remaining_obstacle_cost(const Trajectory& t, double t_s) const;
  // Dense collision check of t from t_s to its end (and, for an evasion, of its end configuration
  // held until hold_until_s).
  bool collision_free_from(const Trajectory& t, double t_s, double* min_clearance_m,
                           double hold_until_s = -INFINITY) const;
  // The candidate initialisations of a re-plan to the goal (warm: include the shifted previous
  // solution) and their requests.
  void goal_candidates(double t_s, const VecX& q, const VecX& v, bool warm,
                       std::vector<PlanRequest>* requests, std::vector<Trajectory>* inits) const;
  // Optimises the candidates (in parallel); index of the cheapest collision-free one, or −1.
  // incumbent: candidate 0 is the shifted previous plan (replaced only by a clear gain).
  int solve_candidates(const std::vector<PlanRequest>& requests,
                       const std::vector<Trajectory>& inits, std::vector<PlanResult>* results,
                       CycleResult* out, bool incumbent = false) const;
  double charge_ms(const PlanResult& r) const;
  // Support states of a plan of this duration (support_dt_s apart, within min/max_states).
  int states_for(double total_time_s) const;
  // Step 4: when standing still at q is unsafe, adopts an evasion (or escape) plan and fills
  // *out; false when none was adopted (evasion off, standing still safe, nothing better).
  bool evade(double t_s, const VecX& q, const VecX& v, CycleResult* out);
  // t is clear of the static field (set_static_field) from t_s on (true without one).
  bool clear_of_static(const Trajectory& t, double t_s) const;
  // Horizontal extent of the robot around its base at q.
  double footprint_radius_m(const VecX& q) const;
  void adopt(const Trajectory& t);

  std::shared_ptr<const robot::RobotModel> robot_;
  RecedingHorizonParams params_;
  CycleWorld world_;                                     // this cycle's
  std::shared_ptr<const distance::TimedField3> static_;  // world_.static_field, timed
  std::shared_ptr<const Planner<3>> planner_;            // ... and a planner on world_.field
  VecX goal_q_;
  bool has_goal_ = false;
  bool has_trajectory_ = false;
  Trajectory trajectory_;
  std::vector<double> plan_costs_;  // obstacle cost of each support state when adopted
  BasePathGuess base_guess_;
  int failed_attempts_ = 0;
  int replans_ = 0, recoveries_ = 0, evasions_ = 0;
  bool evading_ = false;
  double hold_until_s_ = -INFINITY;  // evasion: the waypoint must stay free until then
};

}  // namespace rhap::planning
