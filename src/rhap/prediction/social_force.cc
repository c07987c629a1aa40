#include "rhap/prediction/social_force.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Small constants ATLAS adds to denominators; kept so results match its code.
constexpr double kHeadingEps = 1e-6;      // ê = v/(‖v‖ + ε)
constexpr double kPairEps = 1e-8;         // n_ij = Δp/(d + ε)
constexpr double kGoalEps = 1e-5;         // goal direction normalisation
constexpr double kInsideOffset_m = 1e-3;  // repelling point when inside the field's obstacle

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// One simulated person.
struct Agent {
  Vec2 p = Vec2::Zero();
  Vec2 v = Vec2::Zero();
  Vec2 v0 = Vec2::Zero();  // desired velocity
  Vec2 goal = Vec2::Zero();
  bool steer_to_goal = false;
  bool blend_goal = false;  // kSceneGoals' direction blending (else: point straight at the goal)
};

// The one obstacle that repels a person.
struct NearestObstacle {
  bool found = false;
  bool is_circle = false;
  Vec2 point_m = Vec2::Zero();  // circle centre, or the field's nearest obstacle point
  Vec2 normal = Vec2::Zero();   // unit, from the obstacle towards the person
  double distance_m = kInf;     // circle: ‖p − c‖; field: the signed field value d
  double radius_m = 0.0;        // circle radius (0 for the field)
  double surface_m = kInf;      // distance to the obstacle's surface (selection key)
};

NearestObstacle nearest_obstacle(const PredictionScene& scene, const Vec2& p,
                                 PointObstacleChoice choice) {
  NearestObstacle best;
  if (!scene.point_obstacles.empty()) {
    double key_best = kInf;
    const PointObstacle* chosen = nullptr;
    for (const PointObstacle& o : scene.point_obstacles) {
      const double dc = (p - o.centre_m).norm();
      const double key = choice == PointObstacleChoice::kNearestCentre ? dc : dc - o.radius_m;
      if (key < key_best) {
        key_best = key;
        chosen = &o;
      }
    }
    if (chosen != nullptr) {
      const Vec2 diff = p - chosen->centre_m;
      const double dc = diff.norm();
      best.found = true;
      best.is_circle = true;
      best.point_m = chosen->centre_m;
      best.normal = dc > 0.0 ? Vec2(diff / dc) : Vec2(1.0, 0.0);
      best.distance_m = dc;
      best.radius_m = chosen->radius_m;
      best.surface_m = dc - chosen->radius_m;
    }
  }
  if (scene.obstacles) {
    Vec2 grad = Vec2::Zero();
    const double d = scene.obstacles->distance(p, &grad);
    const double gn = grad.norm();
    // An empty field answers +inf; a zero gradient gives no direction to push: no force.
    if (std::isfinite(d) && gn > 0.0 && d < best.surface_m) {
      best.found = true;
      best.is_circle = false;
      best.normal = grad / gn;
      best.point_m = p - std::max(d, kInsideOffset_m) * best.normal;
      best.distance_m = d;
      best.radius_m = 0.0;
      best.surface_m = d;
    }
  }
  return best;
}

double anisotropy(double lambda, bool front_heavy, const Vec2& heading, const Vec2& n) {
  const double cos_phi = front_heavy ? -heading.dot(n) : heading.dot(n);
  return lambda + (1.0 - lambda) * (1.0 + cos_phi) / 2.0;
}

Vec2 heading_of(const Vec2& v) { return v / (v.norm() + kHeadingEps); }

void validate_scene(const PredictionScene& scene, int horizon_steps, const std::string& where) {
  check(std::isfinite(scene.dt_s) && scene.dt_s > 0.0, where,
        "scene.dt_s = " + format_number(scene.dt_s) + " must be finite and > 0");
  check(horizon_steps >= 0, where,
        "horizon_steps = " + std::to_string(horizon_steps) + " must be >= 0");
  for (size_t i = 0; i < scene.people.size(); ++i) {
    const ObservedTrack& t = scene.people[i];
    check(!t.positions_m.empty(), where,
          "person " + std::to_string(i) + " (id " + std::to_string(t.id) +
              ") has no observed position; at least one is required");
    for (size_t k = 0; k < t.positions_m.size(); ++k)
      check(finite(t.positions_m[k]), where,
            "person " + std::to_string(i) + " (id " + std::to_string(t.id) + ") position " +
                std::to_string(k) + " is not finite");
  }
  for (size_t g = 0; g < scene.goals_m.size(); ++g)
    check(finite(scene.goals_m[g]), where, "goal " + std::to_string(g) + " is not finite");
  for (size_t o = 0; o < scene.point_obstacles.size(); ++o) {
    const PointObstacle& ob = scene.point_obstacles[o];
    check(finite(ob.centre_m) && std::isfinite(ob.radius_m) && ob.radius_m >= 0.0, where,
          "point obstacle " + std::to_string(o) +
              " must have a finite centre and a finite radius >= 0 (radius " +
              format_number(ob.radius_m) + ")");
  }
}

// ATLAS's goal assignment: the goal whose direction from the last position best matches the sum
// of the last three steps (people with fewer than four observations get none).
int assign_goal(const std::vector<Vec2>& obs, const std::vector<Vec2>& goals) {
  if (goals.empty() || obs.size() < 4) return -1;
  const size_t n = obs.size();
  Vec2 dir = obs[n - 1] - obs[n - 4];
  dir /= dir.norm() + kHeadingEps;
  int best = -1;
  double best_cos = -kInf;
  for (size_t g = 0; g < goals.size(); ++g) {
    const Vec2 to = goals[g] - obs[n - 1];
    const double c = dir.dot(to / std::max(to.norm(), 1e-12));
    if (c > best_cos) {
      best_cos = c;
      best = static_cast<int>(g);
    }
  }
  return best;
}

std::vector<Agent> initial_agents(const PredictionScene& scene, const SocialForceCommon& c) {
  std::vector<Agent> agents(scene.people.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    const std::vector<Vec2>& obs = scene.people[i].positions_m;
    Agent& a = agents[i];
    a.p = obs.back();
    a.v0 = observed_velocity(obs, scene.dt_s, c.v0_window, c.v0_sigma_steps);
    a.v = a.v0;
    const Vec2 extrapolated = a.p + c.goal_step * scene.dt_s * a.v0;
    switch (c.goal_source) {
      case GoalSource::kNone:
        break;
      case GoalSource::kExtrapolated:
        a.steer_to_goal = true;
        a.goal = extrapolated;
        break;
      case GoalSource::kSceneGoals: {
        a.steer_to_goal = true;
        a.blend_goal = true;
        const int g = assign_goal(obs, scene.goals_m);
        a.goal = g >= 0 ? scene.goals_m[static_cast<size_t>(g)] : extrapolated;
        break;
      }
    }
  }
  return agents;
}

// Turns v0 towards the goal, keeping its magnitude (ATLAS's two update rules).
void steer(std::vector<Agent>& agents) {
  for (Agent& a : agents) {
    if (!a.steer_to_goal) continue;
    const double speed = a.v0.norm();
    const Vec2 to = a.goal - a.p;
    if (a.blend_goal) {
      const Vec2 pull = to / (to.squaredNorm() + kGoalEps);
      const Vec2 mixed = a.v0 / (speed + kGoalEps) + pull;
      a.v0 = mixed / (mixed.norm() + kGoalEps) * speed;
    } else {
      a.v0 = to / (to.norm() + kGoalEps) * speed;
    }
  }
}

Vec2 cap_speed(const Vec2& v, double max_speed) {
  const double s = v.norm();
  return s <= max_speed ? v : Vec2(max_speed * v / s);
}

// Runs the joint simulation; `force(i, agents, obstacle, h)` gives person i's total force.
template <typename ForceFn>
Prediction simulate(const PredictionScene& scene, int horizon_steps, const SocialForceCommon& c,
                    bool steer_before_step, const ForceFn& force) {
  std::vector<Agent> agents = initial_agents(scene, c);
  Prediction out(agents.size());
  for (auto& o : out) o.reserve(static_cast<size_t>(horizon_steps));
  const double h = scene.dt_s / c.substeps;
  std::vector<Agent> next = agents;
  for (int k = 0; k < horizon_steps; ++k) {
    for (int s = 0; s < c.substeps; ++s) {
      if (steer_before_step) steer(agents);
      for (size_t i = 0; i < agents.size(); ++i) {
        const Agent& a = agents[i];
        const NearestObstacle obs = nearest_obstacle(scene, a.p, c.point_obstacle_choice);
        const Vec2 f = force(i, agents, obs, h);
        next[i] = a;
        next[i].v = cap_speed(a.v + f / c.mass_kg * h, c.speed_cap_factor * a.v0.norm());
        next[i].p = a.p + next[i].v * h;
      }
      std::swap(agents, next);
      if (!steer_before_step) steer(agents);
    }
    for (size_t i = 0; i < agents.size(); ++i) out[i].push_back(agents[i].p);
  }
  return out;
}

Vec2 driving_force(const SocialForceCommon& c, const Agent& a) {
  return c.mass_kg / c.relaxation_time_s * (a.v0 - a.v);
}

// Zanlungo's time to closest approach along `rel_v` for separation `to` (from i to the other),
// contact radius r and the cone cos_limit; kInf when not approaching.
double zan_time(const Vec2& rel_v, const Vec2& to, double r, double cos_limit, double t_min,
                double t_max) {
  const double speed = rel_v.norm();
  const double dist = to.norm();
  const double cos_theta = rel_v.dot(to) / (speed * dist + 1e-9);
  if (cos_theta < cos_limit) return kInf;
  if (dist < r) return t_min;
  const double t = cos_theta * (dist - r) / speed;
  if (t < 0.0) return kInf;
  return std::clamp(t, t_min, t_max);
}

// Karamouzas's first time at which ‖to − rel_v·t‖ = radius; returns {t1, t2} or {inf, inf}.
std::pair<double, double> kara_times(const Vec2& rel_v, const Vec2& to, double radius) {
  const double a = rel_v.dot(rel_v);
  const double b = -2.0 * to.dot(rel_v);
  const double cc = to.dot(to) - radius * radius;
  const double disc = b * b - 4.0 * a * cc;
  if (a == 0.0 || disc < 0.0) return {kInf, kInf};
  const double sq = std::sqrt(disc);
  return {(-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)};
}

double kara_fe(const KaraParams& k, double D) {
  D = std::max(D, 1e-9);  // k/D at a predicted exact contact: huge but finite (the cap limits it)
  const double d_mid = k.d_min_m + k.d_mid_offset_m;
  const double d_max = d_mid + k.d_max_offset_m;
  const double a1 = k.k / (k.d_min_m * (d_mid - d_max));
  const double b1 = -a1 * d_max;
  if (D < k.d_min_m) return k.k / D;
  if (D < d_mid) return k.k / k.d_min_m;
  if (D < d_max) return a1 * D + b1;
  return 0.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
const char* to_string(VelocityWindow w) {
  switch (w) {
    case VelocityWindow::kGaussian:
      return "gaussian";
    case VelocityWindow::kLinear:
      return "linear";
    case VelocityWindow::kLast:
      return "last";
  }
  return "unknown";
}

VelocityWindow parse_velocity_window(const std::string& name) {
  for (VelocityWindow w :
       {VelocityWindow::kGaussian, VelocityWindow::kLinear, VelocityWindow::kLast})
    if (name == to_string(w)) return w;
  throw Error("velocity window '" + name + "' is unknown; use gaussian, linear or last");
}

const char* to_string(GoalSource g) {
  switch (g) {
    case GoalSource::kNone:
      return "none";
    case GoalSource::kExtrapolated:
      return "extrapolated";
    case GoalSource::kSceneGoals:
      return "scene-goals";
  }
  return "unknown";
}

GoalSource parse_goal_source(const std::string& name) {
  for (GoalSource g : {GoalSource::kNone, GoalSource::kExtrapolated, GoalSource::kSceneGoals})
    if (name == to_string(g)) return g;
  throw Error("goal source '" + name + "' is unknown; use none, extrapolated or scene-goals");
}

const char* to_string(PointObstacleChoice c) {
  switch (c) {
    case PointObstacleChoice::kNearestCentre:
      return "nearest-centre";
    case PointObstacleChoice::kNearestSurface:
      return "nearest-surface";
  }
  return "unknown";
}

PointObstacleChoice parse_point_obstacle_choice(const std::string& name) {
  for (PointObstacleChoice c :
       {PointObstacleChoice::kNearestCentre, PointObstacleChoice::kNearestSurface})
    if (name == to_string(c)) return c;
  throw Error("point obstacle choice '" + name +
              "' is unknown; use nearest-centre or nearest-surface");
}

std::vector<double> velocity_window_weights(VelocityWindow window, double sigma_steps, int n) {
  check(n >= 1, "velocity_window_weights", "n = " + std::to_string(n) + " must be >= 1");
  std::vector<double> w(static_cast<size_t>(n), 0.0);
  switch (window) {
    case VelocityWindow::kLinear:
      std::fill(w.begin(), w.end(), 1.0 / n);
      break;
    case VelocityWindow::kLast:
      w.back() = 1.0;
      break;
    case VelocityWindow::kGaussian: {
      check(std::isfinite(sigma_steps) && sigma_steps > 0.0, "velocity_window_weights",
            "sigma_steps = " + format_number(sigma_steps) + " must be finite and > 0");
      const double centre = (2.0 * n - 1.0) / 2.0;
      for (int k = 0; k < n; ++k) {
        const double z = (k - centre) / sigma_steps;
        w[static_cast<size_t>(k)] = std::exp(-0.5 * z * z);
      }
      const double sum = std::accumulate(w.begin(), w.end(), 0.0);
      for (double& x : w) x /= sum;
      break;
    }
  }
  return w;
}

Vec2 observed_velocity(const std::vector<Vec2>& positions_m, double dt_s, VelocityWindow window,
                       double sigma_steps) {
  if (positions_m.size() < 2) return Vec2::Zero();
  const int n = static_cast<int>(positions_m.size()) - 1;
  const std::vector<double> w = velocity_window_weights(window, sigma_steps, n);
  Vec2 v = Vec2::Zero();
  for (int k = 0; k < n; ++k)
    v += w[static_cast<size_t>(k)] * (positions_m[k + 1] - positions_m[k]) / dt_s;
  return v;
}

void SocialForceCommon::validate(const std::string& where) const {
  check_positive(mass_kg, where, "mass_kg");
  check_positive(relaxation_time_s, where, "relaxation_time_s");
  check_non_negative(person_radius_m, where, "person_radius_m");
  check_non_negative(pair_radius_m, where, "pair_radius_m");
  check_positive(speed_cap_factor, where, "speed_cap_factor");
  check_positive(v0_sigma_steps, where, "v0_sigma_steps");
  check(goal_step >= 1, where, "goal_step = " + std::to_string(goal_step) + " must be >= 1");
  check(substeps >= 1, where, "substeps = " + std::to_string(substeps) + " must be >= 1");
  check(future_horizon_steps >= 1, where,
        "future_horizon_steps = " + std::to_string(future_horizon_steps) + " must be >= 1");
}

// --- Sof ---------------------------------------------------------------------------------------
SofParams SofParams::atlas_default() { return SofParams{}; }

SofParams SofParams::thor_tuned() {
  SofParams p;
  p.K = 1156.8041061586553;
  p.Ko = 1056.5293093129544;
  p.a = 330.4844057875491;
  p.ao = 14.170482830607707;
  p.b = 0.005543494508121004;
  p.bo = 9.564352262222998;
  return p;
}

SofParams SofParams::thor3_tuned() {
  SofParams p;
  p.K = 35.07095155066985;
  p.Ko = 1430.570723946058;
  p.a = 113.45980265463842;
  p.ao = 960.7191834106316;
  p.b = 0.11274008601837235;
  p.bo = 0.14725708982452743;
  return p;
}

void SofParams::validate(const std::string& where) const {
  common.validate(where);
  check_non_negative(K, where, "K");
  check_non_negative(Ko, where, "Ko");
  check_non_negative(a, where, "a");
  check_non_negative(ao, where, "ao");
  check_positive(b, where, "b");
  check_positive(bo, where, "bo");
  check(std::isfinite(anisotropy_lambda) && anisotropy_lambda >= 0.0 && anisotropy_lambda <= 1.0,
        where, "anisotropy_lambda = " + format_number(anisotropy_lambda) + " must be in [0, 1]");
  check_non_negative(field_obstacle_radius_m, where, "field_obstacle_radius_m");
  check_non_negative(point_obstacle_gain, where, "point_obstacle_gain");
}

SofPredictor::SofPredictor(SofParams params) : params_(std::move(params)) {
  params_.validate("SofPredictor");
}

Prediction SofPredictor::predict(const PredictionScene& scene, int horizon_steps) const {
  validate_scene(scene, horizon_steps, "SofPredictor::predict");
  const SofParams& P = params_;
  const SocialForceCommon& c = P.common;
  auto force = [&](size_t i, const std::vector<Agent>& agents, const NearestObstacle& ob,
                   double /*h*/) {
    const Agent& a = agents[i];
    const Vec2 e = heading_of(a.v);
    Vec2 f = driving_force(c, a);
    for (size_t j = 0; j < agents.size(); ++j) {
      if (j == i) continue;
      const Vec2 diff = a.p - agents[j].p;
      const double d = diff.norm();
      const Vec2 n = diff / (d + kPairEps);
      const double w = anisotropy(P.anisotropy_lambda, P.anisotropy_front_heavy, e, n);
      f += (w * P.a * std::exp(-std::abs(c.pair_radius_m - d) / P.b) +
            P.K * std::max(0.0, c.pair_radius_m - d)) *
           n;
    }
    if (ob.found) {
      const double r = ob.is_circle ? c.person_radius_m + ob.radius_m : P.field_obstacle_radius_m;
      const double gain = ob.is_circle ? P.point_obstacle_gain : 1.0;
      const double w = anisotropy(P.anisotropy_lambda, P.anisotropy_front_heavy, e, ob.normal);
      f += (gain * w * P.ao * std::exp(-std::abs(r - ob.distance_m) / P.bo) +
            P.Ko * std::max(0.0, r - ob.distance_m)) *
           ob.normal;
    }
    return f;
  };
  return simulate(scene, horizon_steps, c, /*steer_before_step=*/false, force);
}

// --- Zan ---------------------------------------------------------------------------------------
ZanParams ZanParams::atlas_default() { return ZanParams{}; }

ZanParams ZanParams::thor_tuned() {
  ZanParams p;
  p.K = 2.043753386480031;
  p.Ko = 1479.42189671872;
  p.a_z = 15.230215532141273;
  p.a_zo = 228.74037531582334;
  p.b_z = 0.14115401840919625;
  p.b_zo = 0.14228878063115163;
  return p;
}

ZanParams ZanParams::thor3_tuned() {
  ZanParams p;
  p.K = 759.1788656768662;
  p.Ko = 1404.8335225316036;
  p.a_z = 3.8227987170767763;
  p.a_zo = 466.2126066224591;
  p.b_z = 9.465438971421584;
  p.b_zo = 0.10396981228797884;
  return p;
}

void ZanParams::validate(const std::string& where) const {
  common.validate(where);
  check_non_negative(K, where, "K");
  check_non_negative(Ko, where, "Ko");
  check_non_negative(a_z, where, "a_z");
  check_non_negative(a_zo, where, "a_zo");
  check_positive(b_z, where, "b_z");
  check_positive(b_zo, where, "b_zo");
  check(std::isfinite(anisotropy_lambda) && anisotropy_lambda >= 0.0 && anisotropy_lambda <= 1.0,
        where, "anisotropy_lambda = " + format_number(anisotropy_lambda) + " must be in [0, 1]");
  check_positive(min_collision_time_s, where, "min_collision_time_s");
  check_non_negative(field_obstacle_radius_m, where, "field_obstacle_radius_m");
  check_non_negative(point_obstacle_gain, where, "point_obstacle_gain");
}

ZanPredictor::ZanPredictor(ZanParams params) : params_(std::move(params)) {
  params_.validate("ZanPredictor");
}

Prediction ZanPredictor::predict(const PredictionScene& scene, int horizon_steps) const {
  validate_scene(scene, horizon_steps, "ZanPredictor::predict");
  const ZanParams& P = params_;
  const SocialForceCommon& c = P.common;
  const double t_max = c.future_horizon_steps * scene.dt_s;
  const double cos_people = std::cos(M_PI / 4.0);
  const double cos_obstacle = std::cos(M_PI / 3.0);
  auto force = [&](size_t i, const std::vector<Agent>& agents, const NearestObstacle& ob,
                   double /*h*/) {
    const Agent& a = agents[i];
    const double speed = a.v.norm();
    const Vec2 e = heading_of(a.v);
    Vec2 f = driving_force(c, a);
    // The first predicted encounter sets one time for all others.
    double t_i = kInf;
    for (size_t j = 0; j < agents.size(); ++j) {
      if (j == i) continue;
      t_i = std::min(t_i, zan_time(a.v - agents[j].v, agents[j].p - a.p, c.pair_radius_m,
                                   cos_people, P.min_collision_time_s, t_max));
    }
    if (std::isfinite(t_i)) {
      for (size_t j = 0; j < agents.size(); ++j) {
        if (j == i) continue;
        const Vec2 diff = (a.p + a.v * t_i) - (agents[j].p + agents[j].v * t_i);
        const double d = diff.norm();
        const Vec2 n = diff / (d + 1e-12);
        const double w = anisotropy(P.anisotropy_lambda, P.anisotropy_front_heavy, e, n);
        f += (w * P.a_z * speed / t_i * std::exp(-std::abs(c.pair_radius_m - d) / P.b_z) +
              P.K * std::max(0.0, c.pair_radius_m - d)) *
             n;
      }
    }
    if (ob.found) {
      const double r = ob.is_circle ? c.person_radius_m + ob.radius_m : P.field_obstacle_radius_m;
      const double gain = ob.is_circle ? P.point_obstacle_gain : 1.0;
      const double t_o =
          zan_time(a.v, ob.point_m - a.p, r, cos_obstacle, P.min_collision_time_s, t_max);
      if (std::isfinite(t_o)) {
        const Vec2 diff = a.p + a.v * t_o - ob.point_m;
        const double d = diff.norm();
        const Vec2 n = diff / (d + 1e-12);
        const double w = anisotropy(P.anisotropy_lambda, P.anisotropy_front_heavy, e, n);
        f += (gain * w * P.a_zo * speed / t_o * std::exp(-std::abs(r - d) / P.b_zo) +
              P.Ko * std::max(0.0, r - d)) *
             n;
      }
    }
    return f;
  };
  return simulate(scene, horizon_steps, c, /*steer_before_step=*/false, force);
}

// --- Kara --------------------------------------------------------------------------------------
KaraParams KaraParams::atlas_default() { return KaraParams{}; }

KaraParams KaraParams::thor_tuned() {
  KaraParams p;
  p.d_max_offset_m = 38.41981774880909;
  p.d_mid_offset_m = 29.934326084895666;
  p.d_min_m = 1.9789742967402841;
  p.k = 1.3574775146167013;
  p.obstacle_scale = 48.65617142806604;
  return p;
}

KaraParams KaraParams::thor3_tuned() {
  KaraParams p;
  p.d_max_offset_m = 0.2271576704989596;
  p.d_mid_offset_m = 18.564899836161015;
  p.d_min_m = 3.277572366781998;
  p.k = 1.4402760521085887;
  p.obstacle_scale = 85.4728550798466;
  return p;
}

void KaraParams::validate(const std::string& where) const {
  common.validate(where);
  check(N >= 0, where, "N = " + std::to_string(N) + " must be >= 0");
  check_positive(d_min_m, where, "d_min_m");
  check_non_negative(d_mid_offset_m, where, "d_mid_offset_m");
  check_positive(d_max_offset_m, where, "d_max_offset_m");
  check_non_negative(k, where, "k");
  check_non_negative(obstacle_scale, where, "obstacle_scale");
  check_non_negative(safe_distance_m, where, "safe_distance_m");
  check_non_negative(field_obstacle_radius_m, where, "field_obstacle_radius_m");
  check(std::isfinite(point_obstacle_shrink_m), where,
        "point_obstacle_shrink_m = " + format_number(point_obstacle_shrink_m) + " must be finite");
  check_non_negative(overlap_obstacle_time_s, where, "overlap_obstacle_time_s");
}

KaraPredictor::KaraPredictor(KaraParams params) : params_(std::move(params)) {
  params_.validate("KaraPredictor");
}

Prediction KaraPredictor::predict(const PredictionScene& scene, int horizon_steps) const {
  validate_scene(scene, horizon_steps, "KaraPredictor::predict");
  const KaraParams& P = params_;
  const SocialForceCommon& c = P.common;
  const double t_alpha = c.future_horizon_steps * scene.dt_s;
  auto force = [&](size_t i, const std::vector<Agent>& agents, const NearestObstacle& ob,
                   double h) {
    const Agent& a = agents[i];
    const Vec2 f_goal = driving_force(c, a);
    const Vec2 v_des = a.v + f_goal / c.mass_kg * h;
    // Collision times with everyone else (0 when already inside the safe zone).
    std::vector<std::pair<double, size_t>> tc;
    for (size_t j = 0; j < agents.size(); ++j) {
      if (j == i) continue;
      const auto [t1, t2] =
          kara_times(v_des - agents[j].v, agents[j].p - a.p, P.safe_distance_m + c.person_radius_m);
      double t = kInf;
      if (t1 > 0.0 && t1 < t_alpha)
        t = t1;
      else if (t1 < 0.0 && t2 > 0.0)
        t = 0.0;
      if (std::isfinite(t)) tc.emplace_back(t, j);
    }
    std::stable_sort(tc.begin(), tc.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    if (static_cast<int>(tc.size()) > P.N) tc.resize(static_cast<size_t>(P.N));
    Vec2 f_people = Vec2::Zero();
    if (!tc.empty()) {
      // Soonest collision weighs most: the v0 window reversed.
      const std::vector<double> w =
          velocity_window_weights(c.v0_window, c.v0_sigma_steps, static_cast<int>(tc.size()));
      for (size_t r = 0; r < tc.size(); ++r) {
        const auto [t, j] = tc[r];
        const Vec2 ci = a.p + t * v_des;
        const Vec2 cj = agents[j].p + t * agents[j].v;
        const Vec2 n = (ci - cj) / ((ci - cj).norm() + kHeadingEps);
        const double D = std::abs((ci - a.p).norm() + (ci - cj).norm() - c.pair_radius_m);
        f_people += w[w.size() - 1 - r] * kara_fe(P, D) * n;
      }
    }
    Vec2 f_obstacle = Vec2::Zero();
    if (ob.found) {
      const double r_o =
          ob.is_circle ? ob.radius_m - P.point_obstacle_shrink_m : P.field_obstacle_radius_m;
      const auto [t1, t2] = kara_times(v_des, ob.point_m - a.p, P.safe_distance_m + r_o);
      double t = kInf;
      if (t1 > 0.0 && t1 < t_alpha)
        t = t1;
      else if (t1 < 0.0 && t2 > 0.0)
        t = P.overlap_obstacle_time_s;
      if (std::isfinite(t)) {
        const Vec2 ci = a.p + t * v_des;
        const Vec2 n = (ci - ob.point_m) / ((ci - ob.point_m).norm() + kHeadingEps);
        const double D = std::abs((ci - a.p).norm() + (ci - ob.point_m).norm() - c.person_radius_m);
        f_obstacle = P.obstacle_scale * kara_fe(P, D) * n;
      }
    }
    return Vec2(f_goal + f_people + f_obstacle);
  };
  return simulate(scene, horizon_steps, c, /*steer_before_step=*/true, force);
}

}  // namespace rhap::prediction
