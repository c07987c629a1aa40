#pragma once
// Bayesian goal intention (paper, Sec. "Intention Recognition"). From the observed positions:
//   θ_h(t_i) = atan2(y_i − y_{i−1}, x_i − x_{i−1})                       (heading of each step)
//   δθ_k(t_i) = wrap(atan2(y_gk − y_i, x_gk − x_i) − θ_h(t_i)) ∈ (−π, π]  (bearing to goal k)
//   δθ̄_k = mean over the last N steps (a circular mean: atan2(Σ sin, Σ cos), equal to the
//          arithmetic mean when the angles do not straddle ±π)
//   p(O | G = g_k) = exp(−λ·|δθ̄_k|) / Σ_l exp(−λ·|δθ̄_l|)                  (λ: sensitivity, 1/rad)
//   p(G = g_k | O) ∝ p(G = g_k)·p(O | G = g_k);   ĝ = argmax_k p(G = g_k | O).
// The paper prints exp(+λ·δθ̄_k), which would favour goals behind the person and prefer one side;
// its text says δθ̄ = 0 means walking towards the goal and π away from it, so we implement
// exp(−λ·|δθ̄_k|), the meaning.
//
// Steps slower than min_speed_mps carry no heading and are skipped. With no heading at all (a
// person standing still, or fewer than two positions) the posterior is the prior and no goal is
// chosen (Status::kNoHeading / kTooShort). No goals → kNoGoals. A MAP probability below
// min_probability → kLowConfidence, no goal (the predictor then drops the goal factor).
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/gp/se2.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct IntentionParams {
  double lambda_per_rad = 1.0;   // λ, the softmax sensitivity (paper: 1)
  int history_steps = 5;         // N, the number of most recent steps averaged (>= 1)
  double min_speed_mps = 0.1;    // a step slower than this gives no heading (release: 0.1 m/s)
  double min_probability = 0.0;  // MAP probability below this → no goal (0: always choose one)
  bool circular_mean = true;     // false: the paper's arithmetic mean of wrapped angles

  template <class V>
  void visit(V& v) {
    v.field("lambda_per_rad", lambda_per_rad, "λ, the softmax sensitivity (paper: 1)");
    v.field("history_steps", history_steps, "the most recent steps averaged");
    v.field("min_speed_mps", min_speed_mps, "a step slower than this gives no heading");
    v.field("min_probability", min_probability, "MAP probability below this: no goal");
    v.field("circular_mean", circular_mean, "false: the paper's arithmetic mean of angles");
  }
  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

struct IntentionEstimate {
  enum class Status {
    kOk,             // a goal was chosen
    kNoGoals,        // the goal set is empty
    kTooShort,       // fewer than two positions: no heading; posterior = prior
    kNoHeading,      // every step in the window is slower than min_speed_mps; posterior = prior
    kLowConfidence,  // MAP probability below min_probability
  };
  Status status = Status::kNoGoals;
  std::vector<double> mean_relative_bearing_rad;  // δθ̄_k (empty without a heading)
  std::vector<double> likelihood;                 // p(O | G = g_k) (empty without a heading)
  std::vector<double> posterior;                  // p(G = g_k | O) (= prior without a heading)
  int goal_index = -1;                            // ĝ, or −1 when no goal is chosen
  double goal_probability = 0.0;                  // p(G = ĝ | O) (the MAP value even if refused)
  int steps_used = 0;                             // steps that carried a heading
  bool has_goal() const { return goal_index >= 0; }
};

class IntentionRecogniser {
 public:
  explicit IntentionRecogniser(IntentionParams params = {});

  // positions_m oldest first, dt_s apart; prior empty = uniform, else one finite value >= 0 per
  // goal with a positive sum (rhap::Error otherwise, also for non-finite positions or goals).
  IntentionEstimate estimate(const std::vector<Vec2>& positions_m, double dt_s,
                             const std::vector<Vec2>& goals_m,
                             const std::vector<double>& prior = {}) const;
  // The same for scene.people[person] with scene.goals_m and scene.goal_prior.
  IntentionEstimate estimate(const PredictionScene& scene, size_t person) const;

  const IntentionParams& params() const { return params_; }

 private:
  IntentionParams params_;
};

// Angle wrapped to (−π, π].
inline double wrap_angle(double a_rad) { return gp::se2::wrap_angle(a_rad); }

}  // namespace rhap::prediction
