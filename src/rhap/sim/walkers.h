#pragma once
// Simulated people who walk goal to goal around obstacles: a social-force-like rule per walker,
//   a = (v_des − v)/τ + Σ_j A_p·e^{(r_i + r_j − d_ij)/B_p}·n_ij + A_o·e^{(r_i − d_o)/B_o}·∇d_o
//       + [d_r < react] (A_r·n_r + A_s·(−n_r·ê)·s·ê⊥)·e^{(r_i − d_r)/B_r},
//   v_des = s·dir_nav(p),  s = s_pref·max(min_fraction, min(1, D_goal/slow_radius)),
// with dir_nav from the goal's geodesic NavigationField, ‖v‖ ≤ max_speed_factor·s_pref, explicit
// Euler substeps. A walker reaching its goal (geodesic distance < arrival_radius_m, or held up for
// 2 s within slow_radius_m of it) pauses for a uniform random time, then walks to the next goal of
// its route (or a random other goal, preferring goals no one else is at or heading for). The
// robot is avoided only within robot_react_distance_m (d_r: distance to the nearest robot disc's
// edge, n_r away from it, ê the walking direction, ê⊥ its right, s = +1 unless the walker is
// already left of the robot's centroid, chosen once per encounter): people give way at close range
// and step around a robot in their way; they are not scripted to dodge. That is the kGiveWay
// response; two others (RobotResponse):
//   kYieldLate (the paper's participants): no push, no sidestep; a robot part in the walker's
//     corridor ahead (|lateral offset| < r_i + r_disc, ahead along ê) with edge distance d_r <
//     yield_distance_m caps the forward speed at s·clamp((d_r − d_stop)/(d_yield − d_stop), 0, 1):
//     they brake, never step aside. Each onset of such a forced slow-down is a forced yield;
//   kIgnore: the robot is not seen at all.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rhap/core/shapes.h"
#include "rhap/distance/grid_field.h"
#include "rhap/sim/navigation.h"

namespace rhap::sim {

// How walkers respond to the robot (see the header comment).
enum class RobotResponse { kGiveWay, kYieldLate, kIgnore };
const char* to_string(RobotResponse r);
// "give-way" | "yield-late" | "ignore" (rhap::Error otherwise).
RobotResponse parse_robot_response(const std::string& name);

struct WalkerParams {
  RobotResponse robot_response = RobotResponse::kYieldLate;  // the paper's participants
  double speed_min_mps = 1.0;  // preferred speed s_pref ~ U[min, max], drawn per trip
  double speed_max_mps = 1.4;
  double relaxation_time_s = 0.5;    // τ
  double radius_m = 0.3;             // r_i (the person cylinder)
  double slow_radius_m = 1.2;        // walkers slow down this close (geodesic) to a goal
  double min_speed_fraction = 0.25;  // ... to no less than this fraction of s_pref
  double arrival_radius_m = 0.25;    // a goal this close is reached
  double pause_min_s = 1.0;          // pause at a goal ~ U[min, max]
  double pause_max_s = 5.0;
  double person_repulsion_mps2 = 2.0;    // A_p
  double person_range_m = 0.3;           // B_p
  double obstacle_repulsion_mps2 = 3.0;  // A_o
  double obstacle_range_m = 0.12;        // B_o
  double robot_repulsion_mps2 = 4.0;     // A_r
  double robot_range_m = 0.25;           // B_r
  double robot_sidestep_mps2 = 3.0;      // A_s: sideways push around a robot ahead
  // The robot is ignored farther than this from its edge: with the person radius 0.3 m, a person
  // reacts once about 0.8 m from the robot, the predictor's own ε_r (paper).
  double robot_react_distance_m = 0.5;
  // kYieldLate: a robot part in the corridor ahead closer than this (edge to the person's surface,
  // i.e. d_r − r_i) slows the walker, ...
  double yield_distance_m = 0.5;
  double yield_stop_distance_m = 0.05;  // ... to a stop at this surface distance
  // A yield ends once no robot part has been in the corridor within yield_distance_m for this
  // long; the next slow-down is a new forced yield.
  double yield_reset_s = 1.0;
  double max_speed_factor = 1.3;  // ‖v‖ ≤ this·s_pref
  double max_substep_s = 0.05;    // Euler substep
  NavigationParams navigation;    // walkable clearance, lookahead
  template <class V>
  void visit(V& v) {
    v.choice(
        "robot_response", robot_response, [](RobotResponse r) { return to_string(r); },
        parse_robot_response, "give-way, yield-late or ignore");
    v.field("speed_min_mps", speed_min_mps, "preferred speed ~ U[min, max], drawn per trip");
    v.field("speed_max_mps", speed_max_mps, "");
    v.field("relaxation_time_s", relaxation_time_s, "τ");
    v.field("radius_m", radius_m, "r_i, the person cylinder");
    v.field("slow_radius_m", slow_radius_m, "walkers slow down this close to a goal ...");
    v.field("min_speed_fraction", min_speed_fraction, "... to no less than this × s_pref");
    v.field("arrival_radius_m", arrival_radius_m, "a goal this close is reached");
    v.field("pause_min_s", pause_min_s, "pause at a goal ~ U[min, max]");
    v.field("pause_max_s", pause_max_s, "");
    v.field("person_repulsion_mps2", person_repulsion_mps2, "A_p");
    v.field("person_range_m", person_range_m, "B_p");
    v.field("obstacle_repulsion_mps2", obstacle_repulsion_mps2, "A_o");
    v.field("obstacle_range_m", obstacle_range_m, "B_o");
    v.field("robot_repulsion_mps2", robot_repulsion_mps2, "A_r");
    v.field("robot_range_m", robot_range_m, "B_r");
    v.field("robot_sidestep_mps2", robot_sidestep_mps2, "A_s: sideways push around a robot");
    v.field("robot_react_distance_m", robot_react_distance_m,
            "the robot is ignored farther than this from its edge");
    v.field("yield_distance_m", yield_distance_m,
            "yield-late: a robot part this close ahead slows the walker ...");
    v.field("yield_stop_distance_m", yield_stop_distance_m, "... to a stop at this distance");
    v.field("yield_reset_s", yield_reset_s, "a yield ends after this long with the way clear");
    v.field("max_speed_factor", max_speed_factor, "‖v‖ ≤ this × s_pref");
    v.field("max_substep_s", max_substep_s, "Euler substep");
    v.group("navigation", navigation, "walkable clearance, lookahead");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

// One simulated person.
struct WalkerSpec {
  int id = 0;
  Vec2 start_m = Vec2::Zero();
  std::vector<int> route;      // goal indices in order; empty = random goals forever
  bool loop = false;           // restart the route after its last goal
  double start_delay_s = 0.0;  // stands still (not yet present) until this time
  double speed_mps = 0.0;      // preferred speed; 0 = drawn from [speed_min, speed_max] per trip
};

struct WalkerState {
  // kWaiting: not yet present; kDone: standing at the route's last goal (still present).
  enum class Phase { kWaiting, kWalking, kPausing, kDone };
  int id = 0;
  Phase phase = Phase::kWaiting;
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();
  int goal = -1;           // index of the goal walked to (or paused at), −1 before the first
  int route_position = 0;  // next entry of the route
  double preferred_speed_mps = 0.0;
  double pause_left_s = 0.0;
  double stalled_s = 0.0;  // time walking at < 0.1 m/s (held up near a goal counts as arrival)
  int pass_side = 0;       // +1 / −1: passing the robot on the right / left (0: not near it)
  int goals_reached = 0;
  bool yielding = false;     // kYieldLate: slowed by the robot now (or within yield_reset_s)
  double clear_for_s = 0.0;  // time since the robot last slowed this walker
  int forced_yields = 0;     // onsets of forced slow-downs
  bool present() const { return phase != Phase::kWaiting; }
};

// Copyable: a copy shares the navigation fields and carries on with the same random stream, so
// stepping a copy without the robot gives the future the walkers follow when nothing obstructs
// them.
class WalkerWorld {
 public:
  // sdf_m: the floor's signed distance field (the walkers' map); goals must be walkable-reachable
  // points inside it (rhap::Error otherwise, naming the goal).
  WalkerWorld(grid::Grid<float, 2> sdf_m, std::vector<Vec2> goals_m, WalkerParams params,
              uint64_t seed);
  // Adds a walker (rhap::Error for a start inside an obstacle, an unknown goal index, a
  // negative delay or speed).
  void add(const WalkerSpec& spec);
  // Advances the world by dt_s; `robot` are the robot's discs (base footprint) at this time.
  void step(double dt_s, const std::vector<Disc>& robot = {});
  double time_s() const { return time_s_; }
  const std::vector<WalkerState>& walkers() const { return states_; }
  const std::vector<Vec2>& goals() const { return goals_; }
  // Arrivals per goal so far.
  const std::vector<int>& arrivals() const { return arrivals_; }
  const WalkerParams& params() const { return params_; }
  const NavigationField& navigation(int goal) const { return *nav_[goal]; }
  const distance::GridDistanceField2& field() const { return field_; }

 private:
  void start_trip(size_t i);
  void substep(double h, const std::vector<Disc>& robot);
  // kGiveWay: the push away from the robot and the sidestep around it (updates pass_side).
  Vec2 give_way(WalkerState& s, const Vec2& v_des, const std::vector<Disc>& robot) const;
  // kYieldLate: the forward speed cap for a robot part in the corridor ahead (inf: none).
  double yield_cap(const WalkerState& s, const Vec2& v_des, const std::vector<Disc>& robot) const;
  Vec2 yield_heading(const WalkerState& s) const;

  WalkerParams params_;
  distance::GridDistanceField2 field_;
  std::vector<Vec2> goals_;
  std::vector<std::shared_ptr<const NavigationField>> nav_;  // shared by copies of the world
  std::vector<WalkerSpec> specs_;
  std::vector<WalkerState> states_;
  std::vector<int> arrivals_;
  std::mt19937_64 rng_;
  double time_s_ = 0.0;
};

}  // namespace rhap::sim
