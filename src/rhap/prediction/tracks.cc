#include "rhap/prediction/tracks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

constexpr double kTimeSlack_s = 1e-9;  // end-point tolerance of resampling times

}  // namespace

void TrackParams::validate(const std::string& where) const {
  auto positive = [&](double v, const char* name) { check_positive(v, where, name); };
  auto non_negative = [&](double v, const char* name) { check_non_negative(v, where, name); };
  positive(window_s, "window_s");
  positive(velocity_window_s, "velocity_window_s");
  check(!std::isnan(velocity_time_constant_s) && velocity_time_constant_s > 0.0, where,
        "velocity_time_constant_s = " + format_number(velocity_time_constant_s) +
            " must be > 0 (+inf for an unweighted fit)");
  check(min_velocity_samples >= 2, where,
        "min_velocity_samples = " + std::to_string(min_velocity_samples) + " must be >= 2");
  non_negative(min_velocity_span_s, "min_velocity_span_s");
  non_negative(duplicate_time_tolerance_s, "duplicate_time_tolerance_s");
  non_negative(duplicate_position_tolerance_m, "duplicate_position_tolerance_m");
  positive(max_gap_s, "max_gap_s");
}

TrackHistory::TrackHistory(TrackParams params, int id) : params_(params), id_(id) {
  params_.validate("TrackHistory");
}

bool TrackHistory::add(double t_s, const Vec2& p_m) {
  const std::string where = "TrackHistory::add (track " + std::to_string(id_) + ")";
  check(std::isfinite(t_s), where, "timestamp " + format_number(t_s) + " is not finite");
  check(std::isfinite(p_m.x()) && std::isfinite(p_m.y()), where,
        "position at t = " + format_number(t_s) + " s is not finite");
  if (!samples_.empty()) {
    const TrackSample& last = samples_.back();
    if (std::abs(t_s - last.t_s) <= params_.duplicate_time_tolerance_s) {
      const double moved = (p_m - last.p_m).norm();
      check(moved <= params_.duplicate_position_tolerance_m, where,
            "two different positions for t = " + format_number(t_s) + " s (" +
                format_number(moved) + " m apart); one position per timestamp is allowed");
      ++duplicates_ignored_;
      return false;
    }
    check(t_s > last.t_s, where,
          "timestamp " + format_number(t_s) + " s is older than the latest " +
              format_number(last.t_s) + " s; samples must arrive in increasing time");
  }
  samples_.push_back({t_s, p_m});
  prune(t_s);
  return true;
}

void TrackHistory::prune(double t_now_s) {
  check(std::isfinite(t_now_s), "TrackHistory::prune", "t_now_s is not finite");
  const double oldest = t_now_s - params_.window_s;
  while (!samples_.empty() && samples_.front().t_s < oldest) samples_.pop_front();
}

void TrackHistory::clear() {
  samples_.clear();
  duplicates_ignored_ = 0;
}

const TrackSample& TrackHistory::latest() const {
  check(!samples_.empty(), "TrackHistory::latest (track " + std::to_string(id_) + ")",
        "the history is empty");
  return samples_.back();
}

std::vector<Vec2> TrackHistory::extrapolate(double t0_s, double dt_s, int count) const {
  const TrackSample& last = latest();
  const Vec2 v = velocity().velocity_mps;
  std::vector<Vec2> out;
  for (int k = 0; k < count; ++k) out.push_back(last.p_m + v * (t0_s - last.t_s + k * dt_s));
  return out;
}

VelocityEstimate TrackHistory::velocity() const {
  VelocityEstimate est;
  if (samples_.empty()) return est;
  const double t_last = samples_.back().t_s;
  const double t_from = t_last - params_.velocity_window_s - kTimeSlack_s;
  double sw = 0.0, st = 0.0;
  Vec2 sp = Vec2::Zero();
  double t_first = t_last;
  int n = 0;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->t_s >= t_from; ++it) {
    const double age = t_last - it->t_s;
    const double w = std::exp(-age / params_.velocity_time_constant_s);
    sw += w;
    st += w * (it->t_s - t_last);
    sp += w * it->p_m;
    t_first = it->t_s;
    ++n;
  }
  est.samples_used = n;
  if (n < params_.min_velocity_samples || t_last - t_first < params_.min_velocity_span_s)
    return est;
  const double tm = st / sw;
  const Vec2 pm = sp / sw;
  double stt = 0.0;
  Vec2 stp = Vec2::Zero();
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->t_s >= t_from; ++it) {
    const double w = std::exp(-(t_last - it->t_s) / params_.velocity_time_constant_s);
    const double dt = (it->t_s - t_last) - tm;
    stt += w * dt * dt;
    stp += w * dt * (it->p_m - pm);
  }
  if (!(stt > 0.0)) return est;
  est.velocity_mps = stp / stt;
  est.status = VelocityEstimate::Status::kOk;
  return est;
}

bool TrackHistory::position_at(double t_s, Vec2* p_m, std::string* why) const {
  const double t0 = samples_.front().t_s, t1 = samples_.back().t_s;
  if (t_s < t0 - kTimeSlack_s || t_s > t1 + kTimeSlack_s) {
    *why = "t = " + format_number(t_s) + " s is outside the history [" + format_number(t0) + ", " +
           format_number(t1) + "] s";
    return false;
  }
  // First sample at or after t.
  auto hi = std::lower_bound(samples_.begin(), samples_.end(), t_s - kTimeSlack_s,
                             [](const TrackSample& s, double t) { return s.t_s < t; });
  if (hi == samples_.end()) hi = std::prev(samples_.end());
  if (std::abs(hi->t_s - t_s) <= kTimeSlack_s || hi == samples_.begin()) {
    *p_m = hi->p_m;
    return true;
  }
  const auto lo = std::prev(hi);
  const double gap = hi->t_s - lo->t_s;
  if (gap > params_.max_gap_s) {
    *why = "a gap of " + format_number(gap) + " s (from t = " + format_number(lo->t_s) +
           " s) exceeds max_gap_s = " + format_number(params_.max_gap_s);
    return false;
  }
  const double u = (t_s - lo->t_s) / gap;
  *p_m = (1.0 - u) * lo->p_m + u * hi->p_m;
  return true;
}

ResampledTrack TrackHistory::resample(double t_end_s, double dt_s, int count) const {
  const std::string where = "TrackHistory::resample (track " + std::to_string(id_) + ")";
  check(std::isfinite(t_end_s), where, "t_end_s is not finite");
  check(std::isfinite(dt_s) && dt_s > 0.0, where, "dt_s = " + format_number(dt_s) + " must be > 0");
  check(count >= 1, where, "count = " + std::to_string(count) + " must be >= 1");
  ResampledTrack out;
  if (samples_.empty()) {
    out.message = "no samples";
    return out;
  }
  std::vector<Vec2> pts(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = t_end_s - (count - 1 - k) * dt_s;
    std::string why;
    if (!position_at(t, &pts[static_cast<size_t>(k)], &why)) {
      const bool gap = why.find("gap") != std::string::npos;
      out.status = gap ? ResampledTrack::Status::kGap : ResampledTrack::Status::kTooShort;
      out.message = why;
      return out;
    }
  }
  out.status = ResampledTrack::Status::kOk;
  out.positions_m = std::move(pts);
  return out;
}

ResampledTrack TrackHistory::resample_available(double t_end_s, double dt_s, int max_count) const {
  const std::string where = "TrackHistory::resample_available (track " + std::to_string(id_) + ")";
  check(std::isfinite(t_end_s), where, "t_end_s is not finite");
  check(std::isfinite(dt_s) && dt_s > 0.0, where, "dt_s = " + format_number(dt_s) + " must be > 0");
  check(max_count >= 1, where, "max_count = " + std::to_string(max_count) + " must be >= 1");
  ResampledTrack out;
  if (samples_.empty()) {
    out.message = "no samples";
    return out;
  }
  std::vector<Vec2> rev;  // newest first
  std::string why;
  for (int k = 0; k < max_count; ++k) {
    Vec2 p;
    if (!position_at(t_end_s - k * dt_s, &p, &why)) break;
    rev.push_back(p);
  }
  if (rev.empty()) {
    out.status = why.find("gap") != std::string::npos ? ResampledTrack::Status::kGap
                                                      : ResampledTrack::Status::kTooShort;
    out.message = why;
    return out;
  }
  out.status = ResampledTrack::Status::kOk;
  out.positions_m.assign(rev.rbegin(), rev.rend());
  return out;
}

}  // namespace rhap::prediction
