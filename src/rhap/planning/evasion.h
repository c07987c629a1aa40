#pragma once
// Evasion targets: when no collision-free plan to the goal exists, the receding-horizon planner
// plans to a nearby safe waypoint instead of holding still in a person's path. Candidates are
// the current configuration with its base moved by r·(cos a_i, sin a_i), a_i = 2π·i/M, r in
// radii_m. A target's score is its worst clearance over its approach and a hold there:
//   c(w) = min over τ ∈ [t, t + t_arrive + hold_s] (every sample_dt_s) of min over spheres of
//          d(FK(q(τ)), τ) − r_sphere,  q(τ) the straight line q → w at speed_mps, then w;
// targets are ranked by c(w) (ties: the nearer one first). The best few are handed to GPMP2.
#include <vector>

#include "rhap/core/types.h"
#include "rhap/distance/field.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

struct EvasionParams {
  bool enabled = true;  // false: no evasion (stop when no plan exists)
  // Evade only when standing still is unsafe: the current configuration, held, would come closer
  // than threat_clearance_m to something within threat_horizon_s (else hold: a safe stop).
  double threat_horizon_s = 6.0;
  double threat_clearance_m = 0.05;
  std::vector<double> radii_m = {0.4, 0.8, 1.2};  // base offsets tried ...
  int directions = 8;                             // ... in this many directions each
  double hold_s = 4.0;        // a waypoint must stay free this long after the robot reaches it
  double sample_dt_s = 0.25;  // time step of the clearance scan
  int max_tries = 3;          // best-ranked targets handed to GPMP2 per cycle
  // No waypoint stays free: escape along the plan with the most clearance when it has at least
  // this much more than holding still (the robot never hands out a plan that is predicted to come
  // closer to anything than standing where it is would).
  double escape_gain_m = 0.02;
  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "false: no evasion (stop when no plan exists)");
    v.field("threat_horizon_s", threat_horizon_s, "evade when holding still comes closer ...");
    v.field("threat_clearance_m", threat_clearance_m,
            "... than this to something within the horizon");
    v.field("radii_m", radii_m, "base offsets tried ...");
    v.field("directions", directions, "... in this many directions each");
    v.field("hold_s", hold_s, "a waypoint must stay free this long after arrival");
    v.field("sample_dt_s", sample_dt_s, "time step of the clearance scan");
    v.field("max_tries", max_tries, "best-ranked targets handed to GPMP2 per cycle");
    v.field("escape_gain_m", escape_gain_m,
            "escape when a plan keeps this much more clearance than holding");
  }
  void validate() const;
};

struct EvasionTarget {
  VecX q;                    // the waypoint configuration
  double arrive_s = 0.0;     // time to get there along the straight line
  double clearance_m = 0.0;  // c(w), the score
};

// Targets ranked best first (SE(2)-base robots; empty for others). speed_mps: the base speed of
// the approach (> 0).
std::vector<EvasionTarget> rank_evasion_targets(const robot::RobotModel& robot,
                                                const distance::TimedField3& field, double t_s,
                                                const VecX& q, double speed_mps,
                                                const EvasionParams& params);

// Worst clearance (min over spheres of d − r) of configuration q held from t_from_s to t_to_s,
// sampled every dt_s (both ends included).
double hold_clearance(const robot::RobotModel& robot, const distance::TimedField3& field,
                      const VecX& q, double t_from_s, double t_to_s, double dt_s);

}  // namespace rhap::planning
