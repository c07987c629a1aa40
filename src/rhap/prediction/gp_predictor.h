#pragma once
// The paper's predictor (Sec. "Human Trajectory Optimisation"): intention recognition picks a goal,
// then GPMP2 on a 2-D point gives the MAP trajectory of support states x_k = [p_k; ṗ_k] under
//   f_start(x_0) f_goal(x_N) Π f_gp(x_k, x_{k+1}) Π_{k≥1} f_obs(x_k) f_robot(x_k)
//   f_start: x_0 = [p_now; v_now] (σ_start);   f_goal: p_N = ĝ (σ_goal; velocity free by default)
//   f_gp:    constant-velocity prior with Qc·I₂;  f_obs: h = max(0, ε − d(p_k)) / σ_obs on the 2-D
//            field (plus GP-interpolated states between supports);  f_robot: h = max(0, ε_r −
//            ‖p_k − r(t_k)‖) / σ_r against the robot's position at the state's time.
// Duration T = ‖ĝ − p_now‖ / ‖v_now‖; the person stays at ĝ after T. Without a goal (none given,
// none probable, or use_goals off) the trajectory spans the horizon with no goal factor: constant
// velocity bent only by obstacles and the robot. Positions at any time come from GP interpolation.
//
// Defined behaviour on awkward input: no observed position or a non-finite one → rhap::Error;
// one position, or a speed below min_speed_mps → the person stands still (Mode::kStationary);
// goals within arrival_radius_m of the person, or inside an obstacle (d < 0), are not candidates
// (counted in PersonPrediction, so a caller can report them); a person outside the field's map
// sees whatever the field answers there (use distance::Outside::kFree for "nothing beyond").
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/graph/levenberg_marquardt.h"
#include "rhap/planning/trajectory.h"
#include "rhap/prediction/intention.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct GpPredictorParams {
  std::string name = "RHAP";         // Predictor::name()
  double qc = 0.2;                   // Qc·I₂ of the GP prior (paper: 0.2 Oxford-IHM, 0.05 THÖR)
  double obstacle_epsilon_m = 0.4;   // ε: obstacle hinge starts this far from an obstacle
  double obstacle_sigma = 0.1;       // Σ_obs
  double robot_epsilon_m = 0.8;      // ε_r: how close a person lets the robot come
  double robot_sigma = 0.1;          // Σ_r (= Σ_obs in the paper)
  double start_sigma = 1e-3;         // σ of the start prior on position and velocity
  double goal_sigma = 1e-3;          // σ of the goal prior on position
  double goal_velocity_sigma = 0.0;  // σ of a zero-velocity prior at the goal (0 = velocity free)
  double support_dt_s = 0.4;         // target spacing of support states (the last interval fits T)
  int max_intervals = 40;            // more would be needed for T: the spacing grows instead
  int check_inter = 2;               // GP-interpolated obstacle states per interval
  int velocity_steps = 1;            // v_now = mean step velocity over the last this many steps
  double min_speed_mps = 0.1;        // slower: the person is predicted to stand still
  double arrival_radius_m = 0.5;     // goals this close to the person are not candidates
  double max_duration_s = 60.0;      // T is capped here (a very slow walker towards a far goal)
  // The MAP goal is refused (no goal factor) when the person's mean bearing to it, |δθ̄|, exceeds
  // this: nobody walks to a goal they are not facing (π = never refuse).
  double max_goal_bearing_rad = M_PI;
  bool use_goals = true;      // false: no intention, no goal factor (rhap-no-intent)
  bool use_robot = true;      // false: no robot factor (rhap-no-robot)
  IntentionParams intention;  // goal posterior (λ = 1)
  graph::LmParams lm;         // λ₀ = 0.01 (paper)
  GpPredictorParams();
  // The paper's values with Qc = 0.2 (Oxford-IHM) / 0.05 (THÖR).
  static GpPredictorParams paper_oxford_ihm();
  static GpPredictorParams paper_thor();
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct PersonPrediction {
  enum class Mode {
    kGoal,        // GP trajectory to the MAP goal
    kNoGoal,      // GP trajectory without a goal factor
    kStationary,  // standing still (one sample, or slower than min_speed_mps)
  };
  Mode mode = Mode::kStationary;
  int id = 0;
  Vec2 start_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();  // v_now
  IntentionEstimate intention;       // over the candidate goals (empty when use_goals is off)
  std::vector<int> candidate_goals;  // indices into scene.goals_m the intention ran over
  int goal_index = -1;               // into scene.goals_m, −1 without a goal
  Vec2 goal_m = Vec2::Zero();
  int goals_too_close = 0;            // goals skipped for lying within arrival_radius_m
  int goals_in_obstacles = 0;         // goals skipped for lying inside an obstacle
  bool goal_refused_bearing = false;  // the MAP goal lay beyond max_goal_bearing_rad
  planning::Trajectory trajectory;    // support states (empty when stationary)
  graph::SolveResult solve;           // the LM result (default when stationary)
  // Position at absolute time t_s (t ≥ t_now; before the trajectory starts: the start; after its
  // end: the last support state, i.e. the goal).
  Vec2 position_at(double t_s) const;
};

class GpPredictor final : public Predictor {
 public:
  explicit GpPredictor(GpPredictorParams params = {});
  std::string name() const override { return params_.name; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;
  // One person's full prediction covering at least horizon_s seconds after scene.t_now_s.
  PersonPrediction predict_person(const PredictionScene& scene, size_t person,
                                  double horizon_s) const;
  const GpPredictorParams& params() const { return params_; }

 private:
  GpPredictorParams params_;
};

}  // namespace rhap::prediction
