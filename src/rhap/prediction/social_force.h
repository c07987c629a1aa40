#pragma once
// Social-force trajectory predictors as the ATLAS benchmark runs them (Helbing "Sof", Zanlungo
// "Zan", Karamouzas "Kara"). Everyone in the scene is simulated jointly: at each step every
// person's force is computed from the state at the start of the step, then all are advanced by
// explicit Euler:  v ← cap(v + F/m·h),  p ← p + v·h,  h = dt / substeps,
// with the speed cap ‖v‖ ≤ speed_cap_factor·‖v0‖ (v0: the desired velocity, whose magnitude is the
// observed speed). F = m/τ·(v0 − v) (driving force) + interactions + the nearest obstacle only.
//
// Start state: p = the last observed position, v = v0 = a weighted mean of the observed step
// velocities (ATLAS `v0_mode`, default a half-Gaussian window, σ = 1.5 steps, newest heaviest).
//
// Goals (ATLAS meta `load_goal`, `goal_step`): with the shipped configs (`load_goal: false`) the
// desired velocity never changes, so there is no goal pull at all (GoalSource::kNone, the default;
// this is what EXPECTED.md's numbers use). kExtrapolated steers v0 each step towards
// p_last + goal_step·dt·v0 (ATLAS `get_goal_short`); kSceneGoals assigns each person the goal of
// scene.goals_m best aligned with their last three steps and blends v0's direction with
// (g − p)/‖g − p‖² each step (ATLAS `load_goal: true`). ATLAS's `set_goal` is read by no code.
//
// Obstacles: the nearest of (a) the 2-D field scene.obstacles — its value d and gradient ∇d give
// the nearest obstacle point p − d·∇d — and (b) the point obstacles (circles) repels; nothing else.
// Among circles ATLAS picks the nearest *centre* (PointObstacleChoice::kNearestCentre); the field
// and the chosen circle are compared by surface distance. Forces follow ATLAS's code, including
// its quirks, which are kept as documented parameters so EXPECTED.md is reproduced.
#include <string>
#include <vector>

#include "rhap/prediction/scene.h"

namespace rhap::prediction {

// How the desired (= starting) velocity is estimated from the observed step velocities.
enum class VelocityWindow {
  kGaussian,  // weights exp(−½((k − (2n−1)/2)/σ)²), k = 0…n−1, normalised (ATLAS "gaussian")
  kLinear,  // uniform mean of the n step velocities (ATLAS "linear", the paper's LVM)
  kLast,    // the last step only (ATLAS "constant", the paper's CVM)
};
const char* to_string(VelocityWindow w);
// "gaussian" | "linear" | "last" (rhap::Error otherwise).
VelocityWindow parse_velocity_window(const std::string& name);

// Where the driving force points (see the file comment).
enum class GoalSource { kNone, kExtrapolated, kSceneGoals };
const char* to_string(GoalSource g);
// "none" | "extrapolated" | "scene-goals" (rhap::Error otherwise).
GoalSource parse_goal_source(const std::string& name);

// Which circle is "the nearest point obstacle".
enum class PointObstacleChoice {
  kNearestCentre,   // smallest ‖p − c‖ (ATLAS)
  kNearestSurface,  // smallest ‖p − c‖ − r
};
const char* to_string(PointObstacleChoice c);
// "nearest-centre" | "nearest-surface" (rhap::Error otherwise).
PointObstacleChoice parse_point_obstacle_choice(const std::string& name);

// Parameters shared by the three models (ATLAS method_config_*.yaml `default` and `meta`).
struct SocialForceCommon {
  double mass_kg = 80.0;           // m
  double relaxation_time_s = 0.5;  // τ of the driving force m/τ·(v0 − v)
  double person_radius_m = 0.25;   // r_i (added to a circle's radius for obstacle contact)
  double pair_radius_m = 0.5;      // r_ij, the contact distance between two people
  double speed_cap_factor = 1.3;   // ‖v‖ ≤ factor·‖v0‖ after every step
  VelocityWindow v0_window = VelocityWindow::kGaussian;  // ATLAS meta v0_mode
  double v0_sigma_steps = 1.5;                           // σ of kGaussian, in steps (v0_sigma)
  GoalSource goal_source = GoalSource::kNone;            // ATLAS meta load_goal = false
  int goal_step = 20;             // kExtrapolated: goal this many steps ahead (goal_step)
  int substeps = 1;               // Euler steps per output step (ATLAS: 1)
  int future_horizon_steps = 40;  // Zan/Kara: time-to-collision cap = this·dt (future_horizon)
  PointObstacleChoice point_obstacle_choice = PointObstacleChoice::kNearestCentre;

  template <class V>
  void visit(V& v) {
    v.field("mass_kg", mass_kg, "m");
    v.field("relaxation_time_s", relaxation_time_s, "τ of the driving force m/τ·(v0 − v)");
    v.field("person_radius_m", person_radius_m, "r_i (added to a circle's radius for contact)");
    v.field("pair_radius_m", pair_radius_m, "r_ij, the contact distance between two people");
    v.field("speed_cap_factor", speed_cap_factor, "‖v‖ ≤ factor·‖v0‖ after every step");
    v.choice(
        "v0_window", v0_window, [](VelocityWindow w) { return to_string(w); },
        parse_velocity_window, "gaussian, linear or last (ATLAS v0_mode)");
    v.field("v0_sigma_steps", v0_sigma_steps, "σ of the gaussian window, in steps");
    v.choice(
        "goal_source", goal_source, [](GoalSource g) { return to_string(g); }, parse_goal_source,
        "none, extrapolated or scene-goals (ATLAS load_goal: none)");
    v.field("goal_step", goal_step, "extrapolated: goal this many steps ahead");
    v.field("substeps", substeps, "Euler steps per output step");
    v.field("future_horizon_steps", future_horizon_steps,
            "Zan/Kara: time-to-collision cap = this·dt");
    v.choice(
        "point_obstacle_choice", point_obstacle_choice,
        [](PointObstacleChoice c) { return to_string(c); }, parse_point_obstacle_choice,
        "nearest-centre (ATLAS) or nearest-surface");
  }

  // Throws rhap::Error naming `where` and the offending field.
  void validate(const std::string& where) const;
};

// Helbing & Molnár (1995) with ATLAS's anisotropy and obstacle terms. Per other person j (d = ‖p_i
// − p_j‖, n = (p_i − p_j)/d) and for the nearest obstacle (distance d_o, normal n_o, contact radius
// r_o): f = w·a·e^{−|r_ij − d|/b}·n + K·max(0, r_ij − d)·n,  f_o = g·w·a_o·e^{−|r_o − d_o|/b_o}·n_o
// + K_o·max(0, r_o − d_o)·n_o,  w = λ + (1 − λ)(1 + cos φ)/2, cos φ = ê_i·n (ATLAS's sign; see
// below).
struct SofParams {
  SocialForceCommon common;
  double K = 215.0;                // body (contact) force between people, N/m
  double Ko = 750.0;               // body (contact) force from an obstacle, N/m
  double a = 13.4;                 // person–person social strength, N
  double ao = 518.0;               // obstacle social strength, N
  double b = 4.15;                 // person–person range, m
  double bo = 0.12;                // obstacle range, m
  double anisotropy_lambda = 0.7;  // λ of w (sf_anisotropic_lambda); 1 = isotropic
  // false (ATLAS): cos φ = ê_i·n_ij, so a person *behind* weighs 1 and one ahead λ; true: Helbing's
  // cos φ = −ê_i·n_ij (the person ahead weighs most).
  bool anisotropy_front_heavy = false;
  double field_obstacle_radius_m = 0.5;  // r_o for the 2-D field (ATLAS uses r_ij)
  double point_obstacle_gain = 1.5;      // g for circles (ATLAS multiplies their social term)
  // (for circles r_o = r_i + radius measured from the centre; g = 1 for the field)

  template <class V>
  void visit(V& v) {
    v.group("common", common, "shared by the three models");
    v.field("K", K, "body (contact) force between people, N/m");
    v.field("Ko", Ko, "body (contact) force from an obstacle, N/m");
    v.field("a", a, "person–person social strength, N");
    v.field("ao", ao, "obstacle social strength, N");
    v.field("b", b, "person–person range, m");
    v.field("bo", bo, "obstacle range, m");
    v.field("anisotropy_lambda", anisotropy_lambda, "λ of w; 1 = isotropic");
    v.field("anisotropy_front_heavy", anisotropy_front_heavy,
            "true: Helbing's cos φ (the person ahead weighs most); false: ATLAS");
    v.field("field_obstacle_radius_m", field_obstacle_radius_m, "r_o for the 2-D field");
    v.field("point_obstacle_gain", point_obstacle_gain, "g for circles (× their social term)");
  }

  static SofParams atlas_default();  // method_config_sof.yaml `default`
  static SofParams thor_tuned();     // `optimal: thor1` (THÖR Ex.1, the paper's "one obstacle")
  static SofParams thor3_tuned();    // `optimal: thor3`
  void validate(const std::string& where) const;
};

// Zanlungo, Ikeda & Kanda (2011) "collision prediction" as in ATLAS. Time to the closest approach
// t_i = min_j cos θ_ij·(d_ij − r_ij)/‖v_i − v_j‖ (only j with cos θ_ij ≥ cos 45°, clamped to
// [0.2 s, future_horizon·dt]); with d'_ij the separation predicted at t_i:
// f_ij = w·a_z·‖v_i‖/t_i·e^{−|r_ij − d'|/b_z}·n' + K·max(0, r_ij − d')·n'; obstacles alike
// (cone cos 60°, a_zo, b_zo, K_o, contact radius r_o, circles' social term × point_obstacle_gain).
struct ZanParams {
  SocialForceCommon common;
  double K = 115.0;                // body force between people, N/m
  double Ko = 1188.0;              // body force from an obstacle, N/m
  double a_z = 8.8;                // person–person strength, N·s/(m/s) (multiplied by ‖v‖/t)
  double a_zo = 225.0;             // obstacle strength, same unit
  double b_z = 0.015;              // person–person range, m
  double b_zo = 0.11;              // obstacle range, m
  double anisotropy_lambda = 0.7;  // λ of w, as in SofParams
  bool anisotropy_front_heavy = false;   // as in SofParams (ATLAS: false)
  double min_collision_time_s = 0.2;     // lower clamp of t (ATLAS 0.2)
  double field_obstacle_radius_m = 0.5;  // r_o for the field (ATLAS: r_ij)
  double point_obstacle_gain = 2.0;      // circles' social term multiplier (ATLAS 2)

  template <class V>
  void visit(V& v) {
    v.group("common", common, "shared by the three models");
    v.field("K", K, "body force between people, N/m");
    v.field("Ko", Ko, "body force from an obstacle, N/m");
    v.field("a_z", a_z, "person–person strength, N·s/(m/s) (× ‖v‖/t)");
    v.field("a_zo", a_zo, "obstacle strength, same unit");
    v.field("b_z", b_z, "person–person range, m");
    v.field("b_zo", b_zo, "obstacle range, m");
    v.field("anisotropy_lambda", anisotropy_lambda, "λ of w, as for sof");
    v.field("anisotropy_front_heavy", anisotropy_front_heavy, "as for sof (ATLAS: false)");
    v.field("min_collision_time_s", min_collision_time_s, "lower clamp of t");
    v.field("field_obstacle_radius_m", field_obstacle_radius_m, "r_o for the field");
    v.field("point_obstacle_gain", point_obstacle_gain, "circles' social term multiplier");
  }

  static ZanParams atlas_default();
  static ZanParams thor_tuned();   // `optimal: thor1`
  static ZanParams thor3_tuned();  // `optimal: thor3`
  void validate(const std::string& where) const;
};

// Karamouzas et al. (2009) predictive avoidance as in ATLAS. With the desired velocity after the
// driving force v* = v + (v0 − v)·h/τ, the collision time t_c with j solves ‖Δp − (v* − v_j)t‖ =
// safe + r_j; the N soonest give f_j = f_e(D)·n (D = ‖v*‖t_c + ‖c_i − c_j‖ − r_ij at the predicted
// centres), f_e piecewise (k/D below d_min, flat to d_mid, linear to 0 at d_max), combined with
// the reversed v0 window's weights (they sum to 1); the nearest obstacle adds scale·f_e(D)·n.
struct KaraParams {
  SocialForceCommon common;
  int N = 4;                     // people considered (the soonest collisions)
  double d_min_m = 1.0;          // f_e = k/D below this
  double d_mid_offset_m = 2.6;   // flat part ends at d_min + this (ATLAS `d_mid`, an increment)
  double d_max_offset_m = 5.6;   // f_e reaches 0 at d_min + d_mid + this (ATLAS `d_max`)
  double k = 0.8;                // avoidance strength, N·m (no scale on person forces: ATLAS)
  double obstacle_scale = 37.0;  // multiplier of f_e for obstacles (kara_scale)
  double safe_distance_m = 0.7;  // added to the other's radius in the collision test (safe_di)
  double field_obstacle_radius_m = 0.25;  // r_o for the field (ATLAS: r_j = r_i)
  double point_obstacle_shrink_m = 0.4;   // circles use r_o = radius − this (ATLAS r − 0.4)
  double overlap_obstacle_time_s = 0.1;   // t_c when already inside an obstacle's safe zone

  template <class V>
  void visit(V& v) {
    v.group("common", common, "shared by the three models");
    v.field("N", N, "people considered (the soonest collisions)");
    v.field("d_min_m", d_min_m, "f_e = k/D below this");
    v.field("d_mid_offset_m", d_mid_offset_m, "flat part ends at d_min + this");
    v.field("d_max_offset_m", d_max_offset_m, "f_e reaches 0 at d_min + d_mid + this");
    v.field("k", k, "avoidance strength, N·m");
    v.field("obstacle_scale", obstacle_scale, "multiplier of f_e for obstacles");
    v.field("safe_distance_m", safe_distance_m,
            "added to the other's radius in the collision test");
    v.field("field_obstacle_radius_m", field_obstacle_radius_m, "r_o for the field");
    v.field("point_obstacle_shrink_m", point_obstacle_shrink_m, "circles use r_o = radius − this");
    v.field("overlap_obstacle_time_s", overlap_obstacle_time_s,
            "t_c when already inside an obstacle's safe zone");
  }

  static KaraParams atlas_default();
  static KaraParams thor_tuned();   // `optimal: thor1`
  static KaraParams thor3_tuned();  // `optimal: thor3`
  void validate(const std::string& where) const;
};

// All three throw rhap::Error on a bad scene: dt_s not finite or <= 0, horizon_steps < 0, a person
// with no observation, a non-finite position, goal or obstacle, a negative obstacle radius.
// (scene.goal_prior and robot_positions_m are not used.) A person with one observation has zero
// velocity; a person with zero desired speed is capped to zero speed and stays put (ATLAS's cap).
class SofPredictor final : public Predictor {
 public:
  explicit SofPredictor(SofParams params = SofParams::atlas_default());
  std::string name() const override { return "sof"; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;
  const SofParams& params() const { return params_; }

 private:
  SofParams params_;
};

class ZanPredictor final : public Predictor {
 public:
  explicit ZanPredictor(ZanParams params = ZanParams::atlas_default());
  std::string name() const override { return "zan"; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;
  const ZanParams& params() const { return params_; }

 private:
  ZanParams params_;
};

class KaraPredictor final : public Predictor {
 public:
  explicit KaraPredictor(KaraParams params = KaraParams::atlas_default());
  std::string name() const override { return "kara"; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;
  const KaraParams& params() const { return params_; }

 private:
  KaraParams params_;
};

// The normalised weights of a velocity window over n ≥ 1 samples, oldest first (exposed for
// tests and for CVM/LVM baselines that want ATLAS's "gaussian" v0).
std::vector<double> velocity_window_weights(VelocityWindow window, double sigma_steps, int n);

// The desired velocity of one observed track sampled every dt_s (zero for fewer than two samples).
Vec2 observed_velocity(const std::vector<Vec2>& positions_m, double dt_s, VelocityWindow window,
                       double sigma_steps);

}  // namespace rhap::prediction
