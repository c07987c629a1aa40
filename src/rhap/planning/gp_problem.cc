#include "rhap/planning/gp_problem.h"

#include "rhap/core/error.h"
#include "rhap/gp/constant_velocity.h"
#include "rhap/planning/gp_prior_factor.h"
#include "rhap/planning/interpolated_factors.h"
#include "rhap/planning/limit_factor.h"
#include "rhap/planning/prior_factor.h"

namespace rhap::planning {
namespace {

// Interpolators for m equally spaced states inside an interval of dt (Λ(τ), Ψ(τ) built once).
std::vector<gp::GpInterpolator> interpolators(int m, double dt, const MatX& Qc) {
  std::vector<gp::GpInterpolator> out;
  for (int j = 1; j <= m; ++j) out.emplace_back(dt * j / (m + 1), dt, Qc);
  return out;
}

}  // namespace

template <int D>
GpProblem<D>::GpProblem(std::shared_ptr<const robot::RobotModel> robot, int num_states, double t0_s,
                        double dt_s, MatX Qc)
    : robot_(std::move(robot)), n_(num_states), t0_s_(t0_s), dt_s_(dt_s), Qc_(std::move(Qc)) {
  check(robot_ != nullptr, "GpProblem", "a robot model is required");
  check(n_ >= 2, "GpProblem", "needs at least 2 support states, got " + std::to_string(n_));
  check(std::isfinite(dt_s_) && dt_s_ > 0.0 && std::isfinite(t0_s_), "GpProblem",
        "t0 must be finite and dt > 0");
}

template <int D>
GpProblem<D>& GpProblem<D>::prior(int k, const VecX& q, const VecX& v, double sigma_q,
                                  double sigma_v, int yaw_index) {
  check(k >= 0 && k < n_, "GpProblem::prior", "state " + std::to_string(k) + " out of range");
  priors_.push_back(Prior{k, q, v, sigma_q, sigma_v, yaw_index});
  return *this;
}

template <int D>
GpProblem<D>& GpProblem<D>::obstacles(std::shared_ptr<const distance::TimedField<D>> field,
                                      const ObstacleCostParams& cost, int interpolated,
                                      int first_state) {
  check(interpolated >= 0 && first_state >= 0, "GpProblem::obstacles",
        "interpolated states and the first state must be >= 0");
  field_ = std::move(field);
  cost_ = cost;
  obstacle_interpolated_ = interpolated;
  first_obstacle_state_ = first_state;
  return *this;
}

template <int D>
GpProblem<D>& GpProblem<D>::velocity_limits(const LimitHinges& hinges) {
  velocity_ = true;
  velocity_hinges_ = hinges;
  return *this;
}

template <int D>
GpProblem<D>& GpProblem<D>::position_limits(const LimitHinges& hinges) {
  position_ = true;
  position_hinges_ = hinges;
  return *this;
}

template <int D>
GpProblem<D>& GpProblem<D>::extra(ExtraFactors per_state) {
  extras_.push_back(std::move(per_state));
  return *this;
}

template <int D>
graph::FactorGraph GpProblem<D>::build() const {
  const robot::BaseType base = robot_->base_type();
  graph::FactorGraph g;
  for (const Prior& p : priors_) {
    g.add(std::make_shared<StatePriorFactor>(p.k, p.q, p.v, p.sigma_q, p.sigma_v, p.yaw));
  }
  const std::vector<gp::GpInterpolator> obstacle_interp =
      field_ ? interpolators(obstacle_interpolated_, dt_s_, Qc_)
             : std::vector<gp::GpInterpolator>{};
  const std::vector<gp::GpInterpolator> velocity_interp =
      velocity_ ? interpolators(velocity_hinges_.interpolated, dt_s_, Qc_)
                : std::vector<gp::GpInterpolator>{};
  const LimitHinges& V = velocity_hinges_;
  const LimitHinges& P = position_hinges_;
  // Every interval has the same Δt: the GP prior's whitening is computed once.
  const auto gp_constants = GpPriorConstants::make(base, dt_s_, Qc_);
  for (int k = 0; k < n_; ++k) {
    const double t_k = time(k);
    if (field_ && k >= first_obstacle_state_) {
      g.add(std::make_shared<ObstacleFactor<D>>(k, robot_, field_, t_k, cost_));
    }
    if (velocity_) {
      g.add(std::make_shared<LimitFactor>(k, LimitFactor::Part::kVelocity, V.lower, V.upper,
                                          V.sigma, V.threshold));
    }
    if (position_) {
      g.add(std::make_shared<LimitFactor>(k, LimitFactor::Part::kPosition, P.lower, P.upper,
                                          P.sigma, P.threshold));
    }
    for (const ExtraFactors& extra : extras_) {
      for (auto& f : extra(k, t_k)) g.add(std::move(f));
    }
    if (k + 1 == n_) break;
    g.add(std::make_shared<GpPriorFactor>(k, k + 1, gp_constants));
    for (const auto& ip : obstacle_interp) {
      g.add(std::make_shared<InterpolatedObstacleFactor<D>>(k, k + 1, robot_, field_, t_k, ip,
                                                            cost_));
    }
    for (const auto& ip : velocity_interp) {
      g.add(std::make_shared<InterpolatedVelocityLimitFactor>(k, k + 1, base, ip, V.upper, V.sigma,
                                                              V.threshold));
    }
  }
  return g;
}

template <int D>
Trajectory GpProblem<D>::trajectory(std::vector<VecX> states) const {
  Trajectory t;
  t.t0_s = t0_s_;
  t.dt_s = dt_s_;
  t.base = robot_->base_type();
  t.Qc = Qc_;
  t.states = std::move(states);
  return t;
}

template class GpProblem<2>;
template class GpProblem<3>;

}  // namespace rhap::planning
