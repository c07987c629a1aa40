#pragma once
// Calibrated goal intention with a "none of these goals" hypothesis. The observation is the
// person's mean bearing δθ̄_k to each goal (intention.h). Walking to goal k, the heading scatters
// around the goal's direction as a Laplace density truncated to (−π, π]; walking anywhere else
// (a place not in the goal list), the heading is uniform:
//   p(O | g_k)   = λ·exp(−λ·|δθ̄_k|) / (2·(1 − e^{−λπ})),      p(O | none) = 1 / (2π)
//   p(g_k | O) ∝ (1 − ρ)·π_k·p(O | g_k),                         p(none | O) ∝ ρ·p(O | none)
// with π_k the goal prior (normalised) and ρ the prior of "none". Unlike the paper's softmax, the
// likelihoods are densities on one scale, so a person facing no goal gets a high p(none): the
// posterior says how much the goals can be trusted.
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/prediction/intention.h"

namespace rhap::prediction {

struct GoalHypothesisParams {
  double lambda_per_rad = 4.0;  // λ of the Laplace heading density (1/rad)
  double none_prior = 0.7;      // ρ = p(none) before the observation, in [0, 1]
  int history_steps = 5;        // N, the most recent steps whose bearings are averaged
  double min_speed_mps = 0.1;   // a step slower than this carries no heading

  template <class V>
  void visit(V& v) {
    v.field("lambda_per_rad", lambda_per_rad, "λ of the Laplace heading density (1/rad)");
    v.field("none_prior", none_prior, "ρ = p(none) before the observation, in [0, 1]");
    v.field("history_steps", history_steps, "the most recent steps whose bearings are averaged");
    v.field("min_speed_mps", min_speed_mps, "a step slower than this carries no heading");
  }
  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

struct GoalPosterior {
  IntentionEstimate bearings;  // δθ̄_k and the step counts (its posterior is not used)
  std::vector<double> goal;    // p(g_k | O), one per goal
  double none = 1.0;           // p(none | O); goal[k] and none sum to 1
  bool has_heading() const { return !bearings.mean_relative_bearing_rad.empty(); }
};

// positions_m oldest first, dt_s apart; prior empty = uniform, else one finite value ≥ 0 per goal
// (rhap::Error otherwise). Without a heading (fewer than two positions, or all steps slow) the
// posterior is the prior: goal[k] = (1 − ρ)·π_k, none = ρ. No goals: none = 1.
GoalPosterior goal_posterior(const std::vector<Vec2>& positions_m, double dt_s,
                             const std::vector<Vec2>& goals_m, const std::vector<double>& prior,
                             const GoalHypothesisParams& params);
// The same from given bearings δθ̄_k (e.g. to each goal's walking path, geodesic.h), one per
// goal; empty = no heading. `bearings` in the result is left default.
GoalPosterior goal_posterior(const std::vector<double>& bearings_rad, size_t goals,
                             const std::vector<double>& prior, const GoalHypothesisParams& params);
// Circular mean of the headings of the last `steps` steps faster than min_speed_mps (false when
// there is none).
bool mean_heading(const std::vector<Vec2>& positions_m, double dt_s, int steps,
                  double min_speed_mps, double* heading_rad);

}  // namespace rhap::prediction
