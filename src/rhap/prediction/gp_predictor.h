#pragma once
// The paper's predictor (Sec. "Human Trajectory Optimisation"): intention recognition weighs the
// goals, then GPMP2 on a 2-D point gives, per hypothesis, the MAP trajectory of support states
// x_k = [p_k; ṗ_k] under
//   f_start(x_0) f_goal(x_N) Π f_gp(x_k, x_{k+1}) Π_{k≥1} f_obs(x_k) f_robot(x_k)
//   f_start: x_0 = [p_now; v_now] (σ_start);   f_goal: p_N = ĝ (σ_goal; velocity free by default)
//   f_gp:    constant-velocity prior with Qc·I₂;  f_obs: h = max(0, ε − d(p_k)) / σ_obs on the 2-D
//            field (plus GP-interpolated states between supports);  f_robot: h = max(0, ε_r −
//            ‖p_k − r(t_k)‖) / σ_r against the robot's position at the state's time.
// Duration T = ‖ĝ − p_now‖ / s̄ (s̄: the mean observed speed over the last speed_steps steps,
// raised towards a preferred walking speed while the history is short, speed_prior.h); the
// person stays at ĝ after T. The "none of these goals" hypothesis spans the horizon with no goal
// factor: constant velocity bent only by obstacles and the robot. With a full history, each
// path is then re-timed by the observed speed trend, p_h(t) ← p_h(w(t)) (speed_trend.h): a
// person slowing down or speeding up goes on doing so for about a second; and the "none" path
// goes on turning as the person was turning (turn_trend.h). (The robot factor sees the path
// before both.)
//
// Hypotheses (calibrated intention, goal_hypotheses.h): p(g_k | O) and p(none | O). The up to
// max_goal_hypotheses most probable goals above min_hypothesis_probability are solved, plus
// "none"; with blend on, the prediction is the posterior-weighted mean of their paths,
//   p̂(t) = Σ_h w_h·p_h(t) / Σ_h w_h,
// so an uncertain intention leans towards the obstacle-aware constant velocity instead of
// switching at a threshold. With use_calibrated_intention off the paper's softmax intention
// (IntentionParams, with its min_probability) picks one hypothesis. Every path is then kept out
// of obstacles (free_space.h).
//
// Defined behaviour on awkward input: no observed position or a non-finite one → rhap::Error;
// one position, or a speed below min_speed_mps → the person stands still (Mode::kStationary);
// goals within arrival_radius_m of the person are not candidates; a goal inside an obstacle
// (d < 0; a map drawn with the goal's furniture, a door in a wall) is moved along the field's
// gradient to 0.3 m outside it (the paper's intention: skipped). Both are counted in
// PersonPrediction, so a caller can report them; a person outside the field's map
// sees whatever the field answers there (use distance::Outside::kFree for "nothing beyond").
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/graph/levenberg_marquardt.h"
#include "rhap/planning/trajectory.h"
#include "rhap/prediction/free_space.h"
#include "rhap/prediction/goal_hypotheses.h"
#include "rhap/prediction/intention.h"
#include "rhap/prediction/scene.h"
#include "rhap/prediction/speed_prior.h"
#include "rhap/prediction/speed_trend.h"
#include "rhap/prediction/turn_trend.h"

namespace rhap::prediction {

struct GpPredictorParams {
  std::string name = "RHAP";        // Predictor::name()
  double qc = 0.05;                 // Qc·I₂ of the GP prior (paper: 0.2 Oxford-IHM, 0.05 THÖR)
  double obstacle_epsilon_m = 0.4;  // ε: obstacle hinge starts this far from an obstacle
  // ε of a goal hypothesis that starts on a walking path around obstacles (which keeps its own
  // clearance, geodesic.h): the hinge then only keeps the path out of them.
  double route_obstacle_epsilon_m = 0.2;
  double obstacle_sigma = 0.1;       // Σ_obs
  double robot_epsilon_m = 0.8;      // ε_r: how close a person lets the robot come
  double robot_sigma = 0.1;          // Σ_r (= Σ_obs in the paper)
  double start_sigma = 1e-3;         // σ of the start prior on position and velocity
  double goal_sigma = 1e-3;          // σ of the goal prior on position
  double goal_velocity_sigma = 0.0;  // σ of a zero-velocity prior at the goal (0 = velocity free)
  double goal_radius_m = 0.0;        // a goal is a place: the path ends this far before its point
  double support_dt_s = 0.4;         // target spacing of support states (the last interval fits T)
  int max_intervals = 40;            // more would be needed for T: the spacing grows instead
  int check_inter = 2;               // GP-interpolated obstacle states per interval
  int velocity_steps = 1;            // v_now = mean step velocity over the last this many steps
  int speed_steps = 4;               // s̄ = mean step speed over the last this many steps
  double min_speed_mps = 0.1;        // slower: the person is predicted to stand still
  // A history shorter than speed_prior.full_history_s walks the person at ŝ, s̄ raised towards the
  // preferred speed (speed_prior.h), and v_now keeps its direction at speed ŝ: someone who just
  // appeared or set off is still accelerating.
  SpeedPriorParams speed_prior;  // s_pref = 1.3 m/s, full from 1.6 s of history
  // With a full history, a speed change over the last steps carries on for τ (speed_trend.h):
  // every hypothesis's path is re-timed by w(t). τ = 1 s, k = 3 steps, s_max = 1.5 m/s.
  SpeedTrendParams speed_trend;
  // With a full history, the "none" path goes on turning as the person was turning, for τ
  // (turn_trend.h): τ = 0.5 s, k = 3 steps of at least 0.3 m/s.
  TurnTrendParams turn_trend;
  double arrival_radius_m = 0.5;  // goals this close to the person are not candidates
  double max_duration_s = 60.0;   // T is capped here (a very slow walker towards a far goal)
  // The MAP goal is refused (no goal factor) when the person's mean bearing to it, |δθ̄|, exceeds
  // this: nobody walks to a goal they are not facing (π = never refuse).
  double max_goal_bearing_rad = M_PI;
  bool use_goals = true;  // false: no intention, no goal factor (rhap-no-intent)
  bool use_robot = true;  // false: no robot factor (rhap-no-robot)
  bool use_map = true;    // false: the scene's obstacles are ignored (rhap-no-map)
  // true: calibrated p(g_k | O), p(none | O) (hypotheses); false: the paper's softmax (intention)
  bool use_calibrated_intention = true;
  GoalHypothesisParams hypotheses;  // λ = 4 /rad, ρ = p(none) = 0.7
  // ρ when scene.goals_discovered: places where people were slow are weaker evidence of where
  // people go than a list of destinations.
  double discovered_none_prior = 0.9;
  // the paper's goal posterior (λ = 1, the MAP goal kept when its posterior is ≥ 0.3)
  IntentionParams intention{.min_probability = 0.3};
  bool blend = true;            // false: the most probable hypothesis alone (rhap-no-blend)
  int max_goal_hypotheses = 3;  // k: goals solved besides "none" (most probable first)
  double min_hypothesis_probability = 0.02;  // goals less probable than this are not solved
  bool keep_free = true;                     // keep every path out of obstacles (free_space.h)
  // With scene.goal_paths: bearings to, durations along and initial guesses on each goal's
  // walking path around obstacles (geodesic.h) instead of the straight line.
  bool use_walking_paths = true;
  double path_dt_s = 0.1;                      // spacing of the sampled paths
  graph::LmParams lm{.lambda_initial = 0.01};  // λ₀ = 0.01 (paper)
  // The paper's method and values with Qc = 0.2 (Oxford-IHM) / 0.05 (THÖR): its softmax
  // intention, one hypothesis (the MAP goal when its posterior is ≥ 0.3), no blend, no speed
  // prior; the paths are still kept out of obstacles.
  static GpPredictorParams paper_oxford_ihm();
  static GpPredictorParams paper_thor();
  template <class V>
  void visit(V& v) {
    v.field("qc", qc, "Qc·I₂ of the GP prior");
    v.field("obstacle_epsilon_m", obstacle_epsilon_m, "ε: the obstacle hinge starts this far out");
    v.field("route_obstacle_epsilon_m", route_obstacle_epsilon_m,
            "ε of a goal hypothesis on a walking path");
    v.field("obstacle_sigma", obstacle_sigma, "σ_obs");
    v.field("robot_epsilon_m", robot_epsilon_m, "ε_r: how close a person lets the robot come");
    v.field("robot_sigma", robot_sigma, "σ_r");
    v.field("start_sigma", start_sigma, "σ of the start prior on position and velocity");
    v.field("goal_sigma", goal_sigma, "σ of the goal prior on position");
    v.field("goal_velocity_sigma", goal_velocity_sigma,
            "σ of a zero-velocity goal prior (0: free)");
    v.field("goal_radius_m", goal_radius_m, "a path ends this far before its goal point");
    v.field("support_dt_s", support_dt_s, "target spacing of support states");
    v.field("max_intervals", max_intervals, "at most this many intervals (the spacing grows)");
    v.field("check_inter", check_inter, "GP-interpolated obstacle states per interval");
    v.field("velocity_steps", velocity_steps, "v_now: mean step velocity over this many steps");
    v.field("speed_steps", speed_steps, "s̄: mean step speed over this many steps");
    v.field("min_speed_mps", min_speed_mps, "slower: the person stands still");
    v.group("speed_prior", speed_prior, "a short history walks towards the preferred speed");
    v.group("speed_trend", speed_trend, "an observed speed change carries on for a while");
    v.group("turn_trend", turn_trend, "an observed turn carries on for a while");
    v.field("arrival_radius_m", arrival_radius_m, "goals this close are not candidates");
    v.field("max_duration_s", max_duration_s, "cap of the time to a goal");
    v.field("max_goal_bearing_rad", max_goal_bearing_rad,
            "the MAP goal is refused beyond this bearing");
    v.field("use_goals", use_goals, "false: rhap-no-intent");
    v.field("use_robot", use_robot, "false: no robot factor");
    v.field("use_map", use_map, "false: rhap-no-map");
    v.field("use_calibrated_intention", use_calibrated_intention, "false: the paper's softmax");
    v.group("hypotheses", hypotheses, "calibrated intention");
    v.field("discovered_none_prior", discovered_none_prior, "ρ for discovered goals");
    v.group("intention", intention, "the paper's softmax intention");
    v.field("blend", blend, "false: the most probable hypothesis alone");
    v.field("max_goal_hypotheses", max_goal_hypotheses, "k: goals solved besides none");
    v.field("min_hypothesis_probability", min_hypothesis_probability,
            "goals less probable are not solved");
    v.field("keep_free", keep_free, "keep every path out of obstacles");
    v.field("use_walking_paths", use_walking_paths, "walking paths around obstacles to goals");
    v.field("path_dt_s", path_dt_s, "spacing of the sampled paths");
    v.group("lm", lm, "the solver");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

// One solved hypothesis: a goal (or none) with its probability and path.
struct PredictedHypothesis {
  int goal_index = -1;              // into scene.goals_m; −1 = "none of these goals"
  Vec2 goal_m = Vec2::Zero();       // where the path ends (the goal, moved out of an obstacle)
  std::vector<Vec2> route_m;        // the walking path the GP starts from (empty: a straight line)
  double probability = 0.0;         // posterior, renormalised over the solved hypotheses
  SampledPath path;                 // from t_now, in free space when keep_free
  planning::Trajectory trajectory;  // the GP support states
  graph::SolveResult solve;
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
  int goals_in_obstacles = 0;         // goals inside an obstacle (moved out, or skipped)
  bool goal_refused_bearing = false;  // the MAP goal lay beyond max_goal_bearing_rad
  GoalPosterior posterior;            // calibrated intention (empty when not used)
  planning::Trajectory trajectory;    // the most probable hypothesis (empty when stationary)
  graph::SolveResult solve;           // its LM result (default when stationary)
  std::vector<PredictedHypothesis> hypotheses;  // most probable first (empty when stationary)
  SampledPath path;  // the prediction (blend or the most probable), free space
  // Position at absolute time t_s on `path` (before t_now: the start; after its end: its last
  // position, e.g. the goal).
  Vec2 position_at(double t_s) const;
};

class GpPredictor final : public Predictor {
 public:
  explicit GpPredictor(GpPredictorParams params = {});
  std::string name() const override { return params_.name; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;
  // The blend as the mean and every solved hypothesis with its probability.
  Forecast forecast(const PredictionScene& scene, int horizon_steps) const override;
  // One person's full prediction covering at least horizon_s seconds after scene.t_now_s.
  PersonPrediction predict_person(const PredictionScene& scene, size_t person,
                                  double horizon_s) const;
  const GpPredictorParams& params() const { return params_; }

 private:
  GpPredictorParams params_;
  void solve(const PredictionScene& scene, const distance::DistanceField2* obstacles,
             PersonPrediction& person, PredictedHypothesis& h, double duration_s,
             double horizon_s) const;
};

}  // namespace rhap::prediction
