#include "rhap/prediction/protocol.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/core/params.h"

namespace rhap::prediction {
namespace {

// Relative tolerance (in steps) for "this time lies on the grid" and "this gap is ≤ max_gap".
constexpr double kGridTolerance = 1e-6;

std::string track_where(const TrackRecord& track) {
  return "protocol: track " + std::to_string(track.id);
}

void check_track(const TrackRecord& track) {
  const std::string where = track_where(track);
  check(track.times_s.size() == track.positions_m.size(), where,
        "times_s and positions_m differ in length (" + std::to_string(track.times_s.size()) +
            " vs " + std::to_string(track.positions_m.size()) + ")");
  for (size_t i = 0; i < track.times_s.size(); ++i) {
    check(std::isfinite(track.times_s[i]) && track.positions_m[i].allFinite(), where,
          "sample " + std::to_string(i) + " is not finite");
    check(i == 0 || track.times_s[i] > track.times_s[i - 1], where,
          "times must increase strictly (sample " + std::to_string(i) +
              " at t=" + std::to_string(track.times_s[i]) +
              " s follows t=" + std::to_string(i ? track.times_s[i - 1] : 0.0) + " s)");
  }
}

// Samples placed on the grid (index, position, time), before gap filling.
struct Placed {
  int64_t step;
  Vec2 position_m;
  double time_s;
};

// Turns a sorted list of placed samples into segments, filling gaps ≤ max_gap_s linearly.
GridTrack fill_gaps(int id, const std::vector<Placed>& placed, const ProtocolParams& params) {
  GridTrack out;
  out.id = id;
  const double gap_limit_s = params.max_gap_s + kGridTolerance * params.step_s;
  for (size_t i = 0; i < placed.size(); ++i) {
    const Placed& p = placed[i];
    if (i == 0) {
      out.segments.push_back({p.step, {p.position_m}});
      continue;
    }
    const Placed& q = placed[i - 1];
    const int64_t d = p.step - q.step;
    if (d > 1 && p.time_s - q.time_s <= gap_limit_s) {
      for (int64_t k = 1; k < d; ++k) {
        const double a = static_cast<double>(k) / static_cast<double>(d);
        out.segments.back().positions_m.push_back((1.0 - a) * q.position_m + a * p.position_m);
      }
    }
    if (d > 1 && p.time_s - q.time_s > gap_limit_s) {
      out.segments.push_back({p.step, {p.position_m}});
    } else {
      out.segments.back().positions_m.push_back(p.position_m);
    }
  }
  return out;
}

}  // namespace

const char* to_string(Resampling r) {
  switch (r) {
    case Resampling::kAtlasBins:
      return "bins";
    case Resampling::kLinear:
      return "linear";
  }
  return "unknown";
}

Resampling parse_resampling(const std::string& name) {
  for (Resampling r : {Resampling::kAtlasBins, Resampling::kLinear})
    if (name == to_string(r)) return r;
  throw Error("resampling '" + name + "' is unknown; use bins or linear");
}

const char* to_string(Smoothing s) {
  switch (s) {
    case Smoothing::kNone:
      return "none";
    case Smoothing::kCentred:
      return "centred";
    case Smoothing::kCausal:
      return "causal";
  }
  return "unknown";
}

Smoothing parse_smoothing(const std::string& name) {
  for (Smoothing s : {Smoothing::kNone, Smoothing::kCentred, Smoothing::kCausal})
    if (name == to_string(s)) return s;
  throw Error("smoothing '" + name + "' is unknown; use none, centred or causal");
}

const char* to_string(Completeness c) {
  switch (c) {
    case Completeness::kWindow:
      return "window";
    case Completeness::kAgent:
      return "agent";
  }
  return "unknown";
}

Completeness parse_completeness(const std::string& name) {
  for (Completeness c : {Completeness::kWindow, Completeness::kAgent})
    if (name == to_string(c)) return c;
  throw Error("completeness '" + name + "' is unknown; use window or agent");
}

std::string format_grid_origin(double origin_s) {
  return std::isnan(origin_s) ? "earliest" : format_exact(origin_s);
}

double parse_grid_origin(const std::string& text) {
  if (text == "earliest") return std::numeric_limits<double>::quiet_NaN();
  try {
    return parse_param_number(text, "grid origin");
  } catch (const Error&) {
    throw Error("'" + text + "' is not a time in seconds or earliest");
  }
}

ProtocolParams ProtocolParams::atlas_causal() {
  ProtocolParams p;
  p.smoothing = Smoothing::kCausal;
  return p;
}

ProtocolParams ProtocolParams::atlas_test() {
  ProtocolParams p;
  p.step_s = 0.25;
  p.observation_steps = 6;
  p.horizon_steps = {3};
  return p;
}

int ProtocolParams::longest_horizon_steps() const {
  int longest = 0;
  for (int h : horizon_steps) longest = std::max(longest, h);
  return longest;
}

void ProtocolParams::validate() const {
  const std::string where = "ProtocolParams";
  check(std::isfinite(step_s) && step_s > 0.0, where, "step_s must be > 0");
  check(std::isfinite(max_gap_s) && max_gap_s >= 0.0, where, "max_gap_s must be >= 0");
  check(std::isnan(grid_origin_s) || std::isfinite(grid_origin_s), where,
        "grid_origin_s must be finite or NaN (= earliest sample)");
  check(smoothing_points >= 1 && smoothing_points % 2 == 1, where,
        "smoothing_points must be odd and >= 1 (got " + std::to_string(smoothing_points) + ")");
  check(observation_steps >= 1, where, "observation_steps must be >= 1");
  check(!horizon_steps.empty(), where, "horizon_steps must not be empty");
  for (int h : horizon_steps) check(h >= 1, where, "every horizon must be >= 1 step");
  check(stride_steps >= 1, where, "stride_steps must be >= 1");
  check(min_people >= 1, where, "min_people must be >= 1");
  check(!downsample || resampling == Resampling::kAtlasBins, where,
        "downsample applies to Resampling::kAtlasBins only");
}

std::string ProtocolParams::describe() const {
  std::ostringstream s;
  s << (resampling == Resampling::kAtlasBins ? (downsample ? "atlas-downsample" : "atlas-bins")
                                             : "linear")
    << "/";
  switch (smoothing) {
    case Smoothing::kNone:
      s << "unsmoothed";
      break;
    case Smoothing::kCentred:
      s << "centred" << smoothing_points;
      break;
    case Smoothing::kCausal:
      s << "causal" << smoothing_points;
      break;
  }
  s << "/obs" << observation_steps << "/step" << step_s << "s/gap" << max_gap_s << "s";
  if (completeness == Completeness::kAgent) s << "/per-agent";
  return s.str();
}

double grid_origin_s(const Dataset& dataset, const ProtocolParams& params) {
  if (!std::isnan(params.grid_origin_s)) return params.grid_origin_s;
  double t0 = std::numeric_limits<double>::infinity();
  for (const TrackRecord& t : dataset.tracks) {
    if (!t.times_s.empty()) t0 = std::min(t0, t.times_s.front());
  }
  check(std::isfinite(t0), "protocol: dataset '" + dataset.name + "'", "has no samples");
  return t0;
}

GridTrack resample_track(const TrackRecord& track, double origin_s, const ProtocolParams& params) {
  params.validate();
  check_track(track);
  const double step = params.step_s;
  std::vector<Placed> placed;
  if (params.resampling == Resampling::kAtlasBins) {
    for (size_t i = 0; i < track.times_s.size(); ++i) {
      const double u = (track.times_s[i] - origin_s) / step;
      const double nearest = std::round(u);
      const bool on_grid = std::abs(u - nearest) <= kGridTolerance;
      if (params.downsample && !on_grid) continue;
      const int64_t k = static_cast<int64_t>(on_grid ? nearest : std::floor(u));
      if (!placed.empty() && placed.back().step == k) {
        throw Error(track_where(track) + ": samples at t=" + std::to_string(placed.back().time_s) +
                    " s and t=" + std::to_string(track.times_s[i]) + " s fall into the same " +
                    std::to_string(step) + " s step (grid index " + std::to_string(k) +
                    "); Resampling::kAtlasBins needs at most one sample per step: use "
                    "downsample = true for an integer downsample, or Resampling::kLinear");
      }
      placed.push_back({k, track.positions_m[i], track.times_s[i]});
    }
    return fill_gaps(track.id, placed, params);
  }
  // kLinear: interpolate at every grid time inside the track, across gaps ≤ max_gap_s only.
  GridTrack out;
  out.id = track.id;
  if (track.times_s.empty()) return out;
  const double tol = kGridTolerance * step;
  const int64_t k_first =
      static_cast<int64_t>(std::ceil((track.times_s.front() - origin_s - tol) / step));
  const int64_t k_last =
      static_cast<int64_t>(std::floor((track.times_s.back() - origin_s + tol) / step));
  size_t j = 0;  // times_s[j] <= t_k < times_s[j+1] (or t_k at the last sample)
  int64_t previous = std::numeric_limits<int64_t>::min();
  for (int64_t k = k_first; k <= k_last; ++k) {
    const double t = origin_s + static_cast<double>(k) * step;
    while (j + 1 < track.times_s.size() && track.times_s[j + 1] <= t + tol) ++j;
    Vec2 p;
    if (std::abs(track.times_s[j] - t) <= tol) {
      p = track.positions_m[j];
    } else if (j + 1 < track.times_s.size() &&
               track.times_s[j + 1] - track.times_s[j] <= params.max_gap_s + tol) {
      const double a = (t - track.times_s[j]) / (track.times_s[j + 1] - track.times_s[j]);
      p = (1.0 - a) * track.positions_m[j] + a * track.positions_m[j + 1];
    } else {
      continue;  // inside an unfilled gap
    }
    if (k != previous + 1) out.segments.push_back({k, {}});
    out.segments.back().positions_m.push_back(p);
    previous = k;
  }
  return out;
}

std::vector<Vec2> smooth_centred(const std::vector<Vec2>& x, int points) {
  const int n = static_cast<int>(x.size());
  // ATLAS smooths only runs longer than the window; shorter runs stay raw.
  if (points <= 1 || n <= points) return x;
  const int h = points / 2;
  std::vector<Vec2> y = x;
  for (int i = h; i < n - h; ++i) {
    Vec2 s = Vec2::Zero();
    for (int j = -h; j <= h; ++j) s += x[i + j];
    y[i] = s / points;
  }
  return y;
}

std::vector<Vec2> smooth_causal(const std::vector<Vec2>& x, int points) {
  std::vector<Vec2> y(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const size_t first = i + 1 >= static_cast<size_t>(points) ? i + 1 - points : 0;
    Vec2 s = Vec2::Zero();
    for (size_t j = first; j <= i; ++j) s += x[j];
    y[i] = s / static_cast<double>(i - first + 1);
  }
  return y;
}

void smooth_track(GridTrack& track, const ProtocolParams& params) {
  for (GridSegment& seg : track.segments) {
    switch (params.smoothing) {
      case Smoothing::kNone:
        break;
      case Smoothing::kCentred:
        seg.positions_m = smooth_centred(seg.positions_m, params.smoothing_points);
        break;
      case Smoothing::kCausal:
        seg.positions_m = smooth_causal(seg.positions_m, params.smoothing_points);
        break;
    }
  }
}

std::vector<PredictionProblem> extract_problems(const Dataset& dataset,
                                                const ProtocolParams& params, int future_steps,
                                                ExtractionStats* stats_out) {
  params.validate();
  check(future_steps >= 1, "extract_problems", "future_steps must be >= 1");
  ExtractionStats stats;
  std::vector<PredictionProblem> problems;
  if (dataset.tracks.empty()) {
    if (stats_out) *stats_out = stats;
    return problems;
  }
  const double t0 = grid_origin_s(dataset, params);
  std::vector<GridTrack> grid;
  grid.reserve(dataset.tracks.size());
  // The grid steps in which somebody is in view, as merged intervals (first, last), in order:
  // windows that see nobody are counted in one go, so a recording with a long gap (a sample at
  // t = 1e12 s) costs nothing.
  std::vector<std::pair<int64_t, int64_t>> busy;
  for (const TrackRecord& t : dataset.tracks) {
    GridTrack g = resample_track(t, t0, params);
    smooth_track(g, params);
    for (const GridSegment& seg : g.segments) busy.emplace_back(seg.first_step, seg.last_step());
    grid.push_back(std::move(g));
  }
  if (busy.empty()) {
    if (stats_out) *stats_out = stats;
    return problems;
  }
  std::sort(busy.begin(), busy.end());
  std::vector<std::pair<int64_t, int64_t>> merged = {busy.front()};
  for (const auto& iv : busy) {
    if (iv.first <= merged.back().second + 1)
      merged.back().second = std::max(merged.back().second, iv.second);
    else
      merged.push_back(iv);
  }
  const int64_t k_min = merged.front().first, k_max = merged.back().second;
  const int obs = params.observation_steps;
  size_t b = 0;
  const int64_t last_start = k_max - obs - future_steps + 1;
  // Windows are anchored at the first grid step (ATLAS: range(min_frame, max_frame, interval)).
  for (int64_t s = k_min; s <= last_start; s += params.stride_steps) {
    const int64_t obs_last = s + obs - 1;
    while (b < merged.size() && merged[b].second < s) ++b;
    if (b == merged.size() || merged[b].first > obs_last) {
      // Nobody in view in [s, obs_last] here and up to the last start before the next interval:
      // each such window would be dropped for too few people.
      const int64_t until =
          b == merged.size() ? last_start : std::min(last_start, merged[b].first - obs);
      const int64_t n = (until - s) / params.stride_steps + 1;
      stats.windows += n;
      stats.dropped_too_few_people += n;
      s += (n - 1) * params.stride_steps;
      continue;
    }
    ++stats.windows;
    const int64_t fut_last = obs_last + future_steps;
    PredictionProblem problem;
    bool drop = false;
    int scored = 0;
    const bool per_agent = params.completeness == Completeness::kAgent;
    for (const GridTrack& g : grid) {
      // Number of observed steps of this track inside [s, obs_last].
      int64_t seen = 0;
      const GridSegment* covering = nullptr;
      const GridSegment* present = nullptr;  // the segment holding obs_last, if any
      for (const GridSegment& seg : g.segments) {
        const int64_t lo = std::max(seg.first_step, s);
        const int64_t hi = std::min(seg.last_step(), obs_last);
        if (hi >= lo) {
          seen += hi - lo + 1;
          if (seg.first_step <= s && seg.last_step() >= obs_last) covering = &seg;
          if (seg.first_step <= obs_last && seg.last_step() >= obs_last) present = &seg;
        }
      }
      if (seen == 0) continue;  // not in view (first appearing later is not evaluated)
      const bool complete = covering != nullptr && covering->last_step() >= fut_last;
      if (!complete && !per_agent) {
        ++(covering == nullptr ? stats.dropped_partial_observation
                               : stats.dropped_incomplete_future);
        drop = true;
        break;
      }
      if (!complete && present == nullptr) continue;  // per agent: gone before the present
      const GridSegment* seg = complete ? covering : present;
      ObservedTrack observed;
      observed.id = g.id;
      const auto at = [&](int64_t k) { return seg->positions_m[k - seg->first_step]; };
      for (int64_t k = std::max(s, seg->first_step); k <= obs_last; ++k)
        observed.positions_m.push_back(at(k));
      std::vector<Vec2> future;
      if (complete) {
        for (int64_t k = obs_last + 1; k <= fut_last; ++k) future.push_back(at(k));
        ++scored;
      } else {
        ++(covering == nullptr ? stats.context_partial_observation
                               : stats.context_incomplete_future);
      }
      problem.scene.people.push_back(std::move(observed));
      problem.futures_m.push_back(std::move(future));
    }
    if (drop) continue;
    if (scored < params.min_people) {
      ++stats.dropped_too_few_people;
      continue;
    }
    problem.scene.dt_s = params.step_s;
    problem.scene.t_now_s = t0 + static_cast<double>(obs_last) * params.step_s;
    problem.first_step = s;
    problems.push_back(std::move(problem));
  }
  if (stats_out) *stats_out = stats;
  return problems;
}

std::vector<PredictionProblem> extract_problems(const Dataset& dataset,
                                                const ProtocolParams& params,
                                                ExtractionStats* stats_out) {
  params.validate();
  return extract_problems(dataset, params, params.longest_horizon_steps(), stats_out);
}

}  // namespace rhap::prediction
