#pragma once
// One person's timestamped position history, its velocity and its resampling to the fixed step
// the predictors use.
//
// Velocity: a weighted least-squares line p(t) ≈ a + v·(t − t_last) over the samples in the last
// velocity_window_s, weights w_k = exp(−(t_last − t_k)/velocity_time_constant_s); v is the slope,
//   v = Σ w_k (t_k − t̄)(p_k − p̄) / Σ w_k (t_k − t̄)²  (t̄, p̄: weighted means).
// Real timestamps are used, so dropouts (missing samples) do not bias it; jitter averages out.
//
// Resampling: linear interpolation between the samples that bracket each time t_end − k·dt; never
// extrapolates, and refuses to bridge a gap longer than max_gap_s (ATLAS fills gaps up to 4 s).
#include <deque>
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::prediction {

struct TrackSample {
  double t_s = 0.0;
  Vec2 p_m = Vec2::Zero();
};

struct TrackParams {
  double window_s = 30.0;                 // add() drops samples older than t_latest − window_s
  double velocity_window_s = 1.2;         // samples used by velocity(): t_last − this … t_last
  double velocity_time_constant_s = 0.8;  // age weighting of the fit (+inf: unweighted)
  int min_velocity_samples = 3;           // fewer in the window → zero velocity, kTooFewSamples
  double min_velocity_span_s = 0.05;      // window spanning less time → kTooFewSamples
  double duplicate_time_tolerance_s = 1e-9;      // |Δt| below this is the same timestamp
  double duplicate_position_tolerance_m = 1e-6;  // same timestamp and within this: a duplicate
  double max_gap_s = 4.0;  // resample(): a longer gap between samples is not bridged

  template <class V>
  void visit(V& v) {
    v.field("window_s", window_s, "samples older than t_latest − this are dropped");
    v.field("velocity_window_s", velocity_window_s, "samples the velocity fit uses");
    v.field("velocity_time_constant_s", velocity_time_constant_s,
            "age weighting of the fit (inf: unweighted)");
    v.field("min_velocity_samples", min_velocity_samples, "fewer in the window: zero velocity");
    v.field("min_velocity_span_s", min_velocity_span_s, "a shorter window: zero velocity");
    v.field("duplicate_time_tolerance_s", duplicate_time_tolerance_s,
            "|Δt| below this is the same timestamp");
    v.field("duplicate_position_tolerance_m", duplicate_position_tolerance_m,
            "same timestamp and within this: a duplicate");
    v.field("max_gap_s", max_gap_s, "resampling does not bridge a longer gap");
  }

  // Throws rhap::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

struct VelocityEstimate {
  enum class Status {
    kOk,
    kTooFewSamples,  // fewer than min_velocity_samples in the window, or too short a span
  };
  Status status = Status::kTooFewSamples;
  Vec2 velocity_mps = Vec2::Zero();  // zero unless kOk
  int samples_used = 0;
  bool ok() const { return status == Status::kOk; }
};

struct ResampledTrack {
  enum class Status {
    kOk,
    kEmpty,     // no samples
    kTooShort,  // the history does not reach back to t_end − (count − 1)·dt, or ends before t_end
    kGap,       // a gap longer than max_gap_s lies inside the span
  };
  Status status = Status::kEmpty;
  std::string message;            // says why, when not kOk
  std::vector<Vec2> positions_m;  // oldest first, at t_end − (count − 1 − k)·dt; empty unless kOk
  bool ok() const { return status == Status::kOk; }
};

// Policy of add():
//  - timestamps must increase: an older timestamp than the latest throws rhap::Error (a tracker
//    that reorders must sort before feeding; silently dropping would hide it);
//  - the same timestamp (within duplicate_time_tolerance_s) with the same position (within
//    duplicate_position_tolerance_m) is ignored and counted (duplicates_ignored()); with a
//    different position it throws rhap::Error (two answers for one instant: the caller decides);
//  - a non-finite time or position throws rhap::Error.
class TrackHistory {
 public:
  explicit TrackHistory(TrackParams params = {}, int id = 0);

  // Appends a sample (see the policy above); returns false when it was an ignored duplicate.
  // Prunes samples older than t_s − window_s.
  bool add(double t_s, const Vec2& p_m);
  // Drops samples older than t_now_s − window_s (t_now_s finite, else rhap::Error).
  void prune(double t_now_s);
  void clear();

  int id() const { return id_; }
  const TrackParams& params() const { return params_; }
  const std::deque<TrackSample>& samples() const { return samples_; }
  size_t size() const { return samples_.size(); }
  bool empty() const { return samples_.empty(); }
  int duplicates_ignored() const { return duplicates_ignored_; }
  // Latest sample (rhap::Error when empty).
  const TrackSample& latest() const;

  // Velocity at the latest sample (see the file comment).
  VelocityEstimate velocity() const;
  // Constant velocity from the latest sample at t0_s + k·dt_s, k = 0 … count − 1:
  // p_k = p_last + v·(t0_s − t_last + k·dt_s), v = velocity() (the live pipeline's "cvm";
  // baselines.h holds the benchmark's fixed-step CVMs). rhap::Error when empty.
  std::vector<Vec2> extrapolate(double t0_s, double dt_s, int count) const;

  // `count` positions dt_s apart ending at t_end_s (count >= 1, dt_s > 0, else rhap::Error).
  ResampledTrack resample(double t_end_s, double dt_s, int count) const;
  // As many steps (at most max_count) as the history covers back from t_end_s without a gap;
  // kOk with at least one position, or the reason there is none.
  ResampledTrack resample_available(double t_end_s, double dt_s, int max_count) const;

 private:
  // Position at time t inside [first, last] (linear between the bracketing samples); false if t
  // is outside or the bracketing gap exceeds max_gap_s.
  bool position_at(double t_s, Vec2* p_m, std::string* why) const;

  TrackParams params_;
  int id_ = 0;
  std::deque<TrackSample> samples_;
  int duplicates_ignored_ = 0;
};

}  // namespace rhap::prediction
