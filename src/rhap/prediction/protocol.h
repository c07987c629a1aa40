#pragma once
// The ATLAS evaluation protocol (data/README.md, "How the ATLAS benchmark evaluates"):
// raw tracks → a common step grid t_k = t₀ + k·step → gaps ≤ max_gap filled linearly → each
// continuous segment smoothed → one window per stride: `observation_steps` observed samples and a
// ground-truth future, kept only when everyone seen in the observation is complete.
//
// Centred smoothing (the `atlas` default) of a segment x₀…x_{n−1}, window w = 2h+1, n > w:
//   y_i = (1/w)·Σ_{j=−h..h} x_{i+j} for h ≤ i < n−h,  y_i = x_i at the h first/last samples.
// Causal smoothing: y_i = mean(x_{max(0,i−w+1)} … x_i) (past samples only; lags (w−1)/2 steps).
//
// Matches ATLAS (Dataset.interpolate/smooth/extract_scenarios) except three quirks of its code,
// none of which touches ETH, Hotel or the test scenes: ATLAS never inspects a track's last
// frame interval (a gap there is neither filled nor splits smoothing), never smooths the segment
// after a track's last unfilled gap, and measures gaps against each track's own minimum interval;
// rhap treats every interval and segment alike and measures gaps against step_s.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

// One person's raw samples as read from a file: times strictly increasing, positions in metres.
struct TrackRecord {
  int id = 0;
  std::vector<double> times_s;
  std::vector<Vec2> positions_m;
};

// A recording: tracks in order of first appearance in the file (ATLAS's order of people).
struct Dataset {
  std::string name;
  double frame_period_s = 0.0;  // seconds per file frame unit (0 when rows carry times)
  std::vector<TrackRecord> tracks;
};

enum class Resampling {
  // ATLAS: each sample goes to the step bin it falls in, k = ⌊(t − t₀)/step⌋, keeping its own
  // position (ATLAS's half-open windows [start, start + n·step)); with `downsample` only samples
  // lying exactly on the grid are kept (ATLAS's integer downsampling). Two samples of one track in
  // one bin are an error.
  kAtlasBins,
  // Linear interpolation of the raw samples at the grid times t₀ + k·step (between samples at most
  // max_gap_s apart).
  kLinear,
};
const char* to_string(Resampling r);
// "bins" | "linear" (rhap::Error otherwise).
Resampling parse_resampling(const std::string& name);

enum class Smoothing {
  kNone,
  kCentred,  // ATLAS: moving average over the whole segment, first/last h samples raw
  kCausal,   // trailing moving average (past samples only), shorter windows at a segment start
};
const char* to_string(Smoothing s);
// "none" | "centred" | "causal" (rhap::Error otherwise).
Smoothing parse_smoothing(const std::string& name);

// Which windows survive when someone in view is only partly observed or leaves early.
enum class Completeness {
  // ATLAS / the README: the whole window is dropped.
  kWindow,
  // Per agent: the window is kept; each person with a full observation and a full future is
  // scored; a person present at the last observed step with a shorter observation or future is
  // given to the predictor as context only (shorter history, empty ground truth); a person gone
  // before it is left out. More problems on data cut into short tracklets; not ATLAS-comparable.
  kAgent,
};
const char* to_string(Completeness c);
// "window" | "agent" (rhap::Error otherwise).
Completeness parse_completeness(const std::string& name);

// ProtocolParams::grid_origin_s as text: the number, or "earliest" for NaN (the earliest sample);
// parsing refuses anything else (rhap::Error).
std::string format_grid_origin(double origin_s);
double parse_grid_origin(const std::string& text);

struct ProtocolParams {
  double step_s = 0.4;                             // protocol sample spacing (ATLAS: 2.5 Hz)
  Resampling resampling = Resampling::kAtlasBins;  // how raw samples reach the grid
  bool downsample = false;  // kAtlasBins only: keep only samples on the grid (ATLAS downsample)
  // Grid origin t₀; NaN = the earliest sample of the dataset (ATLAS's min_frame).
  double grid_origin_s = std::numeric_limits<double>::quiet_NaN();
  double max_gap_s = 4.0;                           // gaps up to this long are filled linearly
  Smoothing smoothing = Smoothing::kCentred;        // applied to every continuous segment
  int smoothing_points = 5;                         // odd window length w (1 = no smoothing)
  int observation_steps = 8;                        // observed samples per person (3.2 s)
  std::vector<int> horizon_steps = {4, 8, 12, 20};  // evaluated horizons (1.6/3.2/4.8/8.0 s)
  int stride_steps = 1;                             // a window starts every stride_steps steps
  int min_people = 1;  // windows with fewer evaluated people are dropped
  Completeness completeness = Completeness::kWindow;

  template <class V>
  void visit(V& v) {
    v.field("step_s", step_s, "protocol sample spacing (ATLAS: 2.5 Hz)");
    v.choice(
        "resampling", resampling, [](Resampling r) { return to_string(r); }, parse_resampling,
        "bins (ATLAS) or linear: how raw samples reach the grid");
    v.field("downsample", downsample, "bins only: keep only samples on the grid");
    v.choice("grid_origin_s", grid_origin_s, format_grid_origin, parse_grid_origin,
             "grid origin t₀, or earliest (the dataset's earliest sample)");
    v.field("max_gap_s", max_gap_s, "gaps up to this long are filled linearly");
    v.choice(
        "smoothing", smoothing, [](Smoothing s) { return to_string(s); }, parse_smoothing,
        "none, centred or causal, applied to every continuous segment");
    v.field("smoothing_points", smoothing_points, "odd window length (1 = no smoothing)");
    v.field("observation_steps", observation_steps, "observed samples per person");
    v.field("horizon_steps", horizon_steps, "evaluated horizons, in steps");
    v.field("stride_steps", stride_steps, "a window starts every stride_steps steps");
    v.field("min_people", min_people, "windows with fewer evaluated people are dropped");
    v.choice(
        "completeness", completeness, [](Completeness c) { return to_string(c); },
        parse_completeness, "window (ATLAS) or agent: who must be complete");
  }

  // The README's protocol with whole-track centred smoothing (comparable to published numbers).
  static ProtocolParams atlas() { return {}; }
  // The same with causal (trailing) smoothing: no future leaks into the observation.
  static ProtocolParams atlas_causal();
  // ATLAS's own unit-test extraction (EXPECTED.md): 4 Hz data (0.25 s, not downsampled),
  // observation 6, prediction 3.
  static ProtocolParams atlas_test();

  int longest_horizon_steps() const;
  // Throws rhap::Error naming the bad field.
  void validate() const;
  // "atlas-bins/centred5/obs8/step0.4" — which variant produced a table.
  std::string describe() const;
};

// A track on the step grid: one or more continuous segments (present at every step from
// first_step to first_step + positions_m.size() − 1), separated by unfilled gaps.
struct GridSegment {
  int64_t first_step = 0;
  std::vector<Vec2> positions_m;
  int64_t last_step() const { return first_step + static_cast<int64_t>(positions_m.size()) - 1; }
};
struct GridTrack {
  int id = 0;
  std::vector<GridSegment> segments;  // increasing, non-adjacent
};

// The grid origin the protocol uses for `dataset` (params.grid_origin_s, or its earliest sample).
double grid_origin_s(const Dataset& dataset, const ProtocolParams& params);

// Resampling + gap filling of one track (no smoothing). Throws rhap::Error naming the track on
// unsorted or non-finite samples or (kAtlasBins) two samples in one step bin.
GridTrack resample_track(const TrackRecord& track, double origin_s, const ProtocolParams& params);
// Smooths every segment in place as params.smoothing says.
void smooth_track(GridTrack& track, const ProtocolParams& params);
// Smoothing of one continuous run of samples.
std::vector<Vec2> smooth_centred(const std::vector<Vec2>& x, int points);
std::vector<Vec2> smooth_causal(const std::vector<Vec2>& x, int points);

// One evaluation problem: what the predictor sees, and the ground truth it is scored against.
struct PredictionProblem {
  PredictionScene scene;  // people, dt_s = step, t_now_s = grid time of the last observed step
  // futures_m[i][k]: person scene.people[i] at t_now + (k+1)·dt, k < future_steps; empty for a
  // context-only person (Completeness::kAgent), who is predicted but not scored.
  std::vector<std::vector<Vec2>> futures_m;
  int64_t first_step = 0;  // grid index of the first observed sample
};

struct ExtractionStats {
  int64_t windows = 0;                      // windows considered
  int64_t dropped_partial_observation = 0;  // someone seen but not for all observed steps
  int64_t dropped_incomplete_future = 0;    // an observed person lacks the full future
  int64_t dropped_too_few_people = 0;       // fewer than min_people complete people
  int64_t context_partial_observation = 0;  // kAgent: people kept as context, partly observed
  int64_t context_incomplete_future = 0;    // kAgent: people kept as context, future too short
};

// Every valid window of the dataset with ground truth for `future_steps` steps (in window order).
// Throws rhap::Error on invalid params or tracks.
std::vector<PredictionProblem> extract_problems(const Dataset& dataset,
                                                const ProtocolParams& params, int future_steps,
                                                ExtractionStats* stats_out = nullptr);
// The same with future_steps = params.longest_horizon_steps() (the README's completeness rule).
std::vector<PredictionProblem> extract_problems(const Dataset& dataset,
                                                const ProtocolParams& params,
                                                ExtractionStats* stats_out = nullptr);

}  // namespace rhap::prediction
