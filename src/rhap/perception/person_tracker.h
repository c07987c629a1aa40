#pragma once
// Multi-person tracking on the floor plane: one constant-velocity Kalman filter per track,
//   x = [p; v],  x⁺ = F·x,  F = [I, Δt·I; 0, I],  Q = q_a²·[Δt⁴/4·I, Δt³/2·I; Δt³/2·I, Δt²·I],
//   z = p + n,  n ~ N(0, σ_z²·I),
// detections associated to tracks by minimum-cost assignment (assignment.h) on the distance
// between predicted and detected positions, gated at gate_m (+ the growth of the predicted
// uncertainty while a track is unseen). Unmatched detections start tentative tracks, confirmed
// after confirm_hits detections; a track unseen for longer than max_unseen_s dies. Ids are stable
// through occlusions shorter than that.
#include <functional>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::perception {

struct TrackerParams {
  double gate_m = 0.8;                   // association gate on predicted-vs-detected distance
  double gate_growth_mps = 1.0;          // the gate widens by this per second unseen
  int confirm_hits = 2;                  // detections before a track is reported
  double max_unseen_s = 1.5;             // a track unseen this long is deleted
  double acceleration_sigma_mps2 = 4.0;  // q_a: white-noise acceleration (starts, stops, turns)
  double measurement_sigma_m = 0.05;     // σ_z of a detection
  double initial_speed_sigma_mps = 1.0;  // prior velocity uncertainty of a new track
  double max_speed_mps = 3.0;            // a fitted velocity faster than this is capped (counted)
  template <class V>
  void visit(V& v) {
    v.field("gate_m", gate_m, "association gate on predicted-vs-detected distance");
    v.field("gate_growth_mps", gate_growth_mps, "the gate widens by this per second unseen");
    v.field("confirm_hits", confirm_hits, "detections before a track is reported");
    v.field("max_unseen_s", max_unseen_s, "a track unseen this long is deleted");
    v.field("acceleration_sigma_mps2", acceleration_sigma_mps2, "white-noise acceleration");
    v.field("measurement_sigma_m", measurement_sigma_m, "σ of a detection");
    v.field("initial_speed_sigma_mps", initial_speed_sigma_mps,
            "prior velocity uncertainty of a new track");
    v.field("max_speed_mps", max_speed_mps, "a faster fitted velocity is capped");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct PersonTrack {
  int id = 0;
  Vec2 position_m = Vec2::Zero();  // filtered position at last_update_s
  Vec2 velocity_mps = Vec2::Zero();
  double last_seen_s = 0.0;  // time of the last associated detection
  int hits = 0;              // associated detections so far
  bool confirmed = false;
};

class PersonTracker {
 public:
  explicit PersonTracker(TrackerParams params = {});
  // One frame's detections (floor positions in `map`) at t_s, which must not decrease. Returns
  // for each detection the id of the track it was associated with or started. Throws
  // rhap::Error for non-finite detections or a time going backwards.
  std::vector<int> update(double t_s, const std::vector<Vec2>& detections_m);
  // The same, with a measurement model that depends on the track's state: a detection j matched
  // to a track is replaced by refine(j, the track's predicted velocity) before the Kalman update
  // (the gating and assignment use detections_m). Births use detections_m.
  using Refine = std::function<Vec2(int detection, const Vec2& velocity_mps)>;
  std::vector<int> update(double t_s, const std::vector<Vec2>& detections_m, const Refine& refine);
  // Confirmed tracks, with positions predicted to t_s (≥ the last update).
  std::vector<PersonTrack> confirmed(double t_s) const;
  // All live tracks including tentative ones, at their last update.
  const std::vector<PersonTrack>& tracks() const { return tracks_; }
  int tracks_started() const { return next_id_; }
  const TrackerParams& params() const { return params_; }

 private:
  struct Filter {
    Eigen::Vector4d x;
    Eigen::Matrix4d P;
    double t_s;
  };
  void predict(Filter& f, double t_s) const;
  TrackerParams params_;
  std::vector<PersonTrack> tracks_;
  std::vector<Filter> filters_;
  double last_t_s_ = -INFINITY;
  int next_id_ = 0;
};

}  // namespace rhap::perception
