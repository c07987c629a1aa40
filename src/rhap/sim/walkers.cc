#include "rhap/sim/walkers.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::sim {

const char* to_string(RobotResponse r) {
  switch (r) {
    case RobotResponse::kGiveWay:
      return "give-way";
    case RobotResponse::kYieldLate:
      return "yield-late";
    case RobotResponse::kIgnore:
      return "ignore";
  }
  return "unknown";
}

RobotResponse parse_robot_response(const std::string& name) {
  if (name == "give-way") return RobotResponse::kGiveWay;
  if (name == "yield-late") return RobotResponse::kYieldLate;
  if (name == "ignore") return RobotResponse::kIgnore;
  throw Error("people '" + name + "' is unknown; allowed: give-way, yield-late, ignore");
}

void WalkerParams::validate() const {
  const std::string where = "WalkerParams";
  const auto positive = [&](double v, const char* what) { check_positive(v, where, what); };
  const auto non_negative = [&](double v, const char* what) { check_non_negative(v, where, what); };
  positive(speed_min_mps, "speed_min_mps");
  check(std::isfinite(speed_max_mps) && speed_max_mps >= speed_min_mps, where,
        "speed_max_mps must be >= speed_min_mps");
  positive(relaxation_time_s, "relaxation_time_s");
  non_negative(radius_m, "radius_m");
  positive(slow_radius_m, "slow_radius_m");
  check(min_speed_fraction > 0.0 && min_speed_fraction <= 1.0, where,
        "min_speed_fraction must be in (0, 1]");
  positive(arrival_radius_m, "arrival_radius_m");
  non_negative(pause_min_s, "pause_min_s");
  check(std::isfinite(pause_max_s) && pause_max_s >= pause_min_s, where,
        "pause_max_s must be >= pause_min_s");
  non_negative(person_repulsion_mps2, "person_repulsion_mps2");
  positive(person_range_m, "person_range_m");
  non_negative(obstacle_repulsion_mps2, "obstacle_repulsion_mps2");
  positive(obstacle_range_m, "obstacle_range_m");
  non_negative(robot_repulsion_mps2, "robot_repulsion_mps2");
  non_negative(robot_sidestep_mps2, "robot_sidestep_mps2");
  positive(robot_range_m, "robot_range_m");
  non_negative(robot_react_distance_m, "robot_react_distance_m");
  non_negative(yield_stop_distance_m, "yield_stop_distance_m");
  check(std::isfinite(yield_distance_m) && yield_distance_m > yield_stop_distance_m, where,
        "yield_distance_m must be > yield_stop_distance_m");
  non_negative(yield_reset_s, "yield_reset_s");
  check(std::isfinite(max_speed_factor) && max_speed_factor >= 1.0, where,
        "max_speed_factor must be >= 1");
  positive(max_substep_s, "max_substep_s");
}

WalkerWorld::WalkerWorld(grid::Grid<float, 2> sdf_m, std::vector<Vec2> goals_m, WalkerParams params,
                         uint64_t seed)
    : params_(params),
      field_(std::move(sdf_m), distance::Outside::kRepel),
      goals_(std::move(goals_m)),
      rng_(seed) {
  params_.validate();
  check(!goals_.empty(), "WalkerWorld", "needs at least one goal");
  arrivals_.assign(goals_.size(), 0);
  for (size_t k = 0; k < goals_.size(); ++k) {
    try {
      nav_.push_back(
          std::make_shared<NavigationField>(field_.values(), goals_[k], params_.navigation));
    } catch (const Error& e) {
      throw Error("WalkerWorld: goal " + std::to_string(k) + ": " + e.what());
    }
  }
}

void WalkerWorld::add(const WalkerSpec& spec) {
  const std::string where = "WalkerWorld::add (walker " + std::to_string(spec.id) + ")";
  check(spec.start_m.allFinite(), where, "start is not finite");
  check(field_.distance(spec.start_m) >= 0.0, where, "starts inside an obstacle");
  check(std::isfinite(spec.start_delay_s) && spec.start_delay_s >= 0, where,
        "start_delay_s must be >= 0");
  check(std::isfinite(spec.speed_mps) && spec.speed_mps >= 0, where, "speed_mps must be >= 0");
  for (int g : spec.route)
    check(g >= 0 && g < static_cast<int>(goals_.size()), where,
          "route names goal " + std::to_string(g) + "; there are " + std::to_string(goals_.size()));
  check(goals_.size() >= 2 || !spec.route.empty(), where, "random goals need at least two goals");
  specs_.push_back(spec);
  WalkerState s;
  s.id = spec.id;
  s.position_m = spec.start_m;
  states_.push_back(s);
}

void WalkerWorld::start_trip(size_t i) {
  const WalkerSpec& spec = specs_[i];
  WalkerState& s = states_[i];
  if (!spec.route.empty()) {
    if (s.route_position >= static_cast<int>(spec.route.size())) {
      if (!spec.loop) {
        s.phase = WalkerState::Phase::kDone;
        s.velocity_mps.setZero();
        return;
      }
      s.route_position = 0;
    }
    s.goal = spec.route[s.route_position++];
  } else {
    // A random goal other than this one, preferring goals nobody else is at or walking to.
    std::vector<int> free, other;
    for (int g = 0; g < static_cast<int>(goals_.size()); ++g) {
      if (g == s.goal) continue;
      other.push_back(g);
      bool taken = false;
      for (size_t j = 0; j < states_.size(); ++j)
        taken |= j != i && states_[j].present() && states_[j].goal == g;
      if (!taken) free.push_back(g);
    }
    const std::vector<int>& pool = free.empty() ? other : free;
    std::uniform_int_distribution<size_t> pick(0, pool.size() - 1);
    s.goal = pool[pick(rng_)];
  }
  std::uniform_real_distribution<double> speed(params_.speed_min_mps, params_.speed_max_mps);
  s.preferred_speed_mps = spec.speed_mps > 0 ? spec.speed_mps : speed(rng_);
  s.phase = WalkerState::Phase::kWalking;
}

namespace {

// The walker's heading for braking: its desired direction, else its velocity's.
Vec2 heading_of(const Vec2& v_des, const Vec2& v) {
  if (v_des.norm() > 1e-6) return v_des.normalized();
  if (v.norm() > 1e-6) return v.normalized();
  return Vec2::Zero();
}

}  // namespace

Vec2 WalkerWorld::yield_heading(const WalkerState& s) const {
  Vec2 v_des = Vec2::Zero();
  if (s.phase == WalkerState::Phase::kWalking) v_des = nav_[s.goal]->direction(s.position_m);
  return heading_of(v_des, s.velocity_mps);
}

double WalkerWorld::yield_cap(const WalkerState& s, const Vec2& v_des,
                              const std::vector<Disc>& robot) const {
  const WalkerParams& P = params_;
  const Vec2 ahead = heading_of(v_des, s.velocity_mps);
  if (ahead.isZero()) return INFINITY;
  const Vec2 left(-ahead.y(), ahead.x());
  double nearest = INFINITY;  // surface-to-surface distance of the nearest part in the corridor
  for (const Disc& r : robot) {
    const Vec2 diff = r.centre_m - s.position_m;
    if (diff.dot(ahead) <= 0.0) continue;                               // behind
    if (std::abs(diff.dot(left)) >= P.radius_m + r.radius_m) continue;  // beside the corridor
    nearest = std::min(nearest, diff.norm() - r.radius_m - P.radius_m);
  }
  if (nearest >= P.yield_distance_m) return INFINITY;
  const double f = std::clamp(
      (nearest - P.yield_stop_distance_m) / (P.yield_distance_m - P.yield_stop_distance_m), 0.0,
      1.0);
  return f * std::max(s.preferred_speed_mps, P.speed_min_mps);
}

Vec2 WalkerWorld::give_way(WalkerState& s, const Vec2& v_des,
                           const std::vector<Disc>& robot) const {
  const WalkerParams& P = params_;
  Vec2 a = Vec2::Zero();
  // The robot, only at close range: pushed away from its nearest part, and, when it is ahead,
  // sideways around it (to the side the walker is already on; the right when head-on).
  double nearest = INFINITY;
  Vec2 away = Vec2::Zero();
  for (const Disc& r : robot) {
    const Vec2 diff = s.position_m - r.centre_m;
    const double d = diff.norm() - r.radius_m;  // to the disc's edge
    if (d > P.robot_react_distance_m || diff.norm() < 1e-9) continue;
    const double w = std::exp((P.radius_m - d) / P.robot_range_m);
    a += P.robot_repulsion_mps2 * w * diff / diff.norm();
    if (d < nearest) {
      nearest = d;
      away = diff / diff.norm();
    }
  }
  if (!std::isfinite(nearest)) {
    s.pass_side = 0;  // out of range: the next encounter chooses again
  } else if (v_des.norm() > 1e-6) {
    const Vec2 ahead = v_des.normalized();
    const Vec2 right(ahead.y(), -ahead.x());
    if (s.pass_side == 0) {
      // Chosen once per encounter, from the robot's centroid: the side the walker is already
      // on, the right when nearly head-on (no flipping between spheres).
      Vec2 c = Vec2::Zero();
      for (const Disc& r : robot) c += r.centre_m;
      c /= static_cast<double>(robot.size());
      s.pass_side = (s.position_m - c).dot(right) < -0.1 ? -1 : 1;
    }
    if (away.dot(ahead) < 0.0) {  // the robot is in front
      const double w = std::exp((P.radius_m - nearest) / P.robot_range_m);
      a += P.robot_sidestep_mps2 * w * (-away.dot(ahead)) * s.pass_side * right;
    }
  }
  return a;
}

void WalkerWorld::step(double dt_s, const std::vector<Disc>& robot) {
  check(std::isfinite(dt_s) && dt_s > 0, "WalkerWorld::step", "dt_s must be > 0");
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / params_.max_substep_s - 1e-9)));
  for (int k = 0; k < n; ++k) substep(dt_s / n, robot);
}

void WalkerWorld::substep(double h, const std::vector<Disc>& robot) {
  const WalkerParams& P = params_;
  std::vector<Vec2> accel(states_.size(), Vec2::Zero());
  std::vector<double> speed_cap(states_.size(), INFINITY);  // forward speed cap (kYieldLate)
  std::vector<double> desired(states_.size(), 0.0);         // ‖v_des‖
  for (size_t i = 0; i < states_.size(); ++i) {
    WalkerState& s = states_[i];
    if (s.phase == WalkerState::Phase::kWaiting && time_s_ >= specs_[i].start_delay_s)
      start_trip(i);
    if (s.phase == WalkerState::Phase::kWaiting || s.phase == WalkerState::Phase::kDone) continue;
    Vec2 v_des = Vec2::Zero();
    if (s.phase == WalkerState::Phase::kWalking) {
      const NavigationField& nav = *nav_[s.goal];
      const double d_goal = nav.distance_m(s.position_m);
      const double fraction = std::clamp(d_goal / P.slow_radius_m, P.min_speed_fraction, 1.0);
      v_des = s.preferred_speed_mps * fraction * nav.direction(s.position_m);
    }
    Vec2 a = (v_des - s.velocity_mps) / P.relaxation_time_s;
    for (size_t j = 0; j < states_.size(); ++j) {
      const WalkerState& o = states_[j];
      if (j == i || !o.present()) continue;
      const Vec2 diff = s.position_m - o.position_m;
      const double d = diff.norm();
      if (d < 1e-9 || d > 3.0) continue;
      a += P.person_repulsion_mps2 * std::exp((2 * P.radius_m - d) / P.person_range_m) * diff / d;
    }
    Vec2 grad;
    const double d_o = field_.distance(s.position_m, &grad);
    if (std::isfinite(d_o) && d_o < P.radius_m + 5 * P.obstacle_range_m)
      a += P.obstacle_repulsion_mps2 * std::exp((P.radius_m - d_o) / P.obstacle_range_m) * grad;
    if (P.robot_response == RobotResponse::kGiveWay) a += give_way(s, v_des, robot);
    accel[i] = a;
    desired[i] = v_des.norm();
    if (P.robot_response == RobotResponse::kYieldLate) speed_cap[i] = yield_cap(s, v_des, robot);
  }
  for (size_t i = 0; i < states_.size(); ++i) {
    WalkerState& s = states_[i];
    if (s.phase == WalkerState::Phase::kWaiting || s.phase == WalkerState::Phase::kDone) continue;
    s.velocity_mps += h * accel[i];
    const double cap = P.max_speed_factor * std::max(s.preferred_speed_mps, P.speed_min_mps);
    const double speed = s.velocity_mps.norm();
    if (speed > cap) s.velocity_mps *= cap / speed;
    // kYieldLate: brake (the forward component) for a robot in the way; count each onset.
    if (std::isfinite(speed_cap[i])) {
      const Vec2 ahead = yield_heading(s);
      const double forward = s.velocity_mps.dot(ahead);
      if (forward > speed_cap[i]) s.velocity_mps -= (forward - speed_cap[i]) * ahead;
    }
    // A forced yield: the robot holds them below the speed they want.
    if (speed_cap[i] < desired[i] - 1e-3) {
      if (!s.yielding) ++s.forced_yields;
      s.yielding = true;
      s.clear_for_s = 0.0;
    } else if (s.yielding) {
      s.clear_for_s += h;
      if (s.clear_for_s >= P.yield_reset_s) s.yielding = false;
    }
    s.position_m += h * s.velocity_mps;
    // Arrived: within arrival_radius_m, or held up close to the goal (someone is standing there).
    bool arrived = false;
    if (s.phase == WalkerState::Phase::kWalking) {
      const double d_goal = nav_[s.goal]->distance_m(s.position_m);
      s.stalled_s = s.velocity_mps.norm() < 0.1 ? s.stalled_s + h : 0.0;
      arrived = d_goal < P.arrival_radius_m || (d_goal < P.slow_radius_m && s.stalled_s > 2.0);
    }
    if (arrived) {
      s.stalled_s = 0.0;
      s.phase = WalkerState::Phase::kPausing;
      ++s.goals_reached;
      ++arrivals_[s.goal];
      std::uniform_real_distribution<double> pause(P.pause_min_s, P.pause_max_s);
      s.pause_left_s = pause(rng_);
    } else if (s.phase == WalkerState::Phase::kPausing) {
      s.pause_left_s -= h;
      if (s.pause_left_s <= 0) start_trip(i);
    }
  }
  time_s_ += h;
}

}  // namespace rhap::sim
