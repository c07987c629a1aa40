#pragma once
// One GPMP2 problem (Mukadam et al. 2018), as the planner and the trajectory predictor both pose
// it: N support states x_k = [q_k; q̇_k] at t_k = t0 + k·Δt and the factor graph
//   Π priors(x_k) · Π_k f_gp(x_k, x_k+1) · Π_{k ≥ first} f_obs(x_k) · Π_k Π_j f_obs(x(t_k + τ_j))
//   · Π_k f_vlim(x_k) f_plim(x_k) · Π_k Π_j f_vlim(x(t_k + τ_j)) · Π_k extra(k),
// f_gp the constant-velocity GP prior with Qc, x(t_k + τ_j) the GP-interpolated states (j = 1 …
// m, τ_j = j·Δt/(m + 1)), f_obs the sphere hinges against a timed field, f_vlim / f_plim the limit
// hinges and extra(k) whatever else the caller attaches to state k (e.g. a person's hinge on the
// robot). Factors are laid out state by state (priors first), so the graph is block-banded.
#include <functional>
#include <memory>
#include <vector>

#include "rhap/distance/field.h"
#include "rhap/graph/factor_graph.h"
#include "rhap/planning/obstacle_factor.h"
#include "rhap/planning/trajectory.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

struct LimitHinges {
  VecX lower, upper;        // per joint (±inf: unbounded); velocity: −v_max, v_max
  double sigma = 1e-3;      // σ of the hinges
  double threshold = 1e-3;  // the hinge starts this far inside the limit (limit units)
  int interpolated = 0;     // velocity only: also on this many interpolated states per interval
};

template <int D>
class GpProblem {
 public:
  // num_states >= 2, dt_s > 0, Qc dof × dof (checked by the GP prior).
  GpProblem(std::shared_ptr<const robot::RobotModel> robot, int num_states, double t0_s,
            double dt_s, MatX Qc);

  // A prior on x_k = [q; v] with σ_q, σ_v (σ_v = 0: the velocity is free); yaw_index ≥ 0 wraps that
  // coordinate's error to (−π, π].
  GpProblem& prior(int k, const VecX& q, const VecX& v, double sigma_q, double sigma_v,
                   int yaw_index = -1);
  // Sphere hinges against `field` at the support states k ≥ first_state and on `interpolated`
  // GP-interpolated states in every interval.
  GpProblem& obstacles(std::shared_ptr<const distance::TimedField<D>> field,
                       const ObstacleCostParams& cost, int interpolated, int first_state = 0);
  GpProblem& velocity_limits(const LimitHinges& hinges);
  GpProblem& position_limits(const LimitHinges& hinges);
  // Called once per support state with (k, t_k); returns the factors to attach to it.
  using ExtraFactors =
      std::function<std::vector<std::shared_ptr<const graph::Factor>>(int, double)>;
  GpProblem& extra(ExtraFactors per_state);

  graph::FactorGraph build() const;
  // The problem's time layout around given support states (t0, Δt, Qc, the robot's base).
  Trajectory trajectory(std::vector<VecX> states) const;

  int num_states() const { return n_; }
  double dt_s() const { return dt_s_; }
  double time(int k) const { return t0_s_ + k * dt_s_; }

 private:
  struct Prior {
    int k;
    VecX q, v;
    double sigma_q, sigma_v;
    int yaw;
  };
  std::shared_ptr<const robot::RobotModel> robot_;
  int n_;
  double t0_s_, dt_s_;
  MatX Qc_;
  std::vector<Prior> priors_;
  std::shared_ptr<const distance::TimedField<D>> field_;
  ObstacleCostParams cost_;
  int obstacle_interpolated_ = 0, first_obstacle_state_ = 0;
  bool velocity_ = false, position_ = false;
  LimitHinges velocity_hinges_, position_hinges_;
  std::vector<ExtraFactors> extras_;
};

}  // namespace rhap::planning
