#include "rhap/prediction/protocol.h"

#include <gtest/gtest.h>

#include <string>

#include "rhap/core/error.h"
#include "rhap/io/datasets.h"
#include "rhap/prediction/metrics.h"

namespace rhap::prediction {
namespace {

// A track present at the given times with x = speed·t, y = y0.
TrackRecord line_track(int id, const std::vector<double>& times, double speed, double y0 = 0.0) {
  TrackRecord t;
  t.id = id;
  for (double s : times) {
    t.times_s.push_back(s);
    t.positions_m.emplace_back(speed * s, y0);
  }
  return t;
}

std::vector<double> range_s(double t0, double t1, double dt) {
  std::vector<double> out;
  for (int k = 0; t0 + k * dt <= t1 + 1e-9; ++k) out.push_back(t0 + k * dt);
  return out;
}

ProtocolParams unit_params() {
  ProtocolParams p;
  p.step_s = 1.0;
  p.grid_origin_s = 0.0;
  p.smoothing = Smoothing::kNone;
  p.max_gap_s = 0.0;
  p.observation_steps = 3;
  p.horizon_steps = {2};
  return p;
}

TEST(Resample, LinearInterpolatesAtGridTimes) {
  ProtocolParams p;
  p.resampling = Resampling::kLinear;
  p.step_s = 0.4;
  // 10 Hz samples starting 0.05 s after the origin: grid points 0.4, 0.8, … are interpolated.
  const TrackRecord t = line_track(1, range_s(0.05, 2.05, 0.1), 1.5, 2.0);
  const GridTrack g = resample_track(t, 0.0, p);
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].first_step, 1);
  ASSERT_EQ(g.segments[0].positions_m.size(), 5u);  // 0.4 … 2.0
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(g.segments[0].positions_m[i].x(), 1.5 * 0.4 * (i + 1), 1e-12);
    EXPECT_NEAR(g.segments[0].positions_m[i].y(), 2.0, 1e-12);
  }
}

TEST(Resample, LinearLeavesLongGapsOpen) {
  ProtocolParams p;
  p.resampling = Resampling::kLinear;
  p.step_s = 0.4;
  std::vector<double> times = range_s(0.0, 1.2, 0.4);
  for (double s : range_s(6.0, 6.8, 0.4)) times.push_back(s);  // 4.8 s gap > 4 s
  const GridTrack g = resample_track(line_track(1, times, 1.0), 0.0, p);
  ASSERT_EQ(g.segments.size(), 2u);
  EXPECT_EQ(g.segments[0].last_step(), 3);
  EXPECT_EQ(g.segments[1].first_step, 15);
}

TEST(Resample, AtlasBinsKeepOwnPositionsAndFillGaps) {
  ProtocolParams p;
  p.step_s = 0.4;
  // Off-grid phase (0.1 s after each grid time), as in ETH: kept in its bin, position unchanged.
  std::vector<double> times = {0.1, 0.5, 0.9, 2.9, 3.3};  // 2.0 s gap = 5 steps, filled
  const GridTrack g = resample_track(line_track(4, times, 1.0), 0.0, p);
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].first_step, 0);
  ASSERT_EQ(g.segments[0].positions_m.size(), 9u);
  EXPECT_NEAR(g.segments[0].positions_m[0].x(), 0.1, 1e-12);
  for (size_t i = 0; i < 9; ++i)
    EXPECT_NEAR(g.segments[0].positions_m[i].x(), 0.1 + 0.4 * i, 1e-12);
  // A gap just over max_gap_s stays open; exactly max_gap_s is filled.
  const GridTrack open = resample_track(line_track(4, {0.0, 0.4, 4.8, 5.2}, 1.0), 0.0, p);
  EXPECT_EQ(open.segments.size(), 2u);
  const GridTrack filled = resample_track(line_track(4, {0.0, 0.4, 4.4, 4.8}, 1.0), 0.0, p);
  ASSERT_EQ(filled.segments.size(), 1u);
  EXPECT_EQ(filled.segments[0].positions_m.size(), 13u);
}

TEST(Resample, AtlasBinsRejectTwoSamplesInOneStepButDownsampleKeepsGridSamples) {
  ProtocolParams p;
  p.step_s = 0.4;
  const TrackRecord fast = line_track(2, range_s(0.0, 2.0, 0.1), 1.0);
  try {
    resample_track(fast, 0.0, p);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("track 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("same"), std::string::npos) << e.what();
  }
  p.downsample = true;  // ATLAS integer downsampling: 10 Hz → 2.5 Hz keeps every 4th sample
  const GridTrack g = resample_track(fast, 0.0, p);
  ASSERT_EQ(g.segments.size(), 1u);
  ASSERT_EQ(g.segments[0].positions_m.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(g.segments[0].positions_m[i].x(), 0.4 * i, 1e-12);
  // Exact downsampling and linear interpolation agree when the samples include the grid times.
  ProtocolParams lin = p;
  lin.downsample = false;
  lin.resampling = Resampling::kLinear;
  const GridTrack l = resample_track(fast, 0.0, lin);
  ASSERT_EQ(l.segments[0].positions_m.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR((l.segments[0].positions_m[i] - g.segments[0].positions_m[i]).norm(), 0.0, 1e-12);
  }
}

TEST(Resample, RejectsBadTracks) {
  ProtocolParams p;
  TrackRecord t = line_track(9, {0.0, 0.8, 0.4}, 1.0);
  EXPECT_THROW(resample_track(t, 0.0, p), Error);
  t = line_track(9, {0.0, 0.4}, 1.0);
  t.positions_m[1].x() = std::nan("");
  EXPECT_THROW(resample_track(t, 0.0, p), Error);
  p.smoothing_points = 4;
  EXPECT_THROW(p.validate(), Error);
  EXPECT_TRUE(resample_track(TrackRecord{}, 0.0, ProtocolParams{}).segments.empty());
}

TEST(Smoothing, CentredKeepsTwoRawPointsAtEachEnd) {
  std::vector<Vec2> x;
  for (double v : {0.0, 1.0, 5.0, 3.0, 4.0, 10.0, 6.0}) x.emplace_back(v, -v);
  const std::vector<Vec2> y = smooth_centred(x, 5);
  ASSERT_EQ(y.size(), x.size());
  EXPECT_EQ(y[0], x[0]);
  EXPECT_EQ(y[1], x[1]);
  EXPECT_EQ(y[5], x[5]);
  EXPECT_EQ(y[6], x[6]);
  EXPECT_NEAR(y[2].x(), (0 + 1 + 5 + 3 + 4) / 5.0, 1e-12);
  EXPECT_NEAR(y[3].x(), (1 + 5 + 3 + 4 + 10) / 5.0, 1e-12);
  EXPECT_NEAR(y[4].y(), -(5 + 3 + 4 + 10 + 6) / 5.0, 1e-12);
  // ATLAS smooths only runs longer than the window: 5 or fewer points stay raw.
  const std::vector<Vec2> five(x.begin(), x.begin() + 5);
  EXPECT_EQ(smooth_centred(five, 5), five);
  // A straight, evenly spaced line is unchanged.
  std::vector<Vec2> line;
  for (int i = 0; i < 9; ++i) line.emplace_back(0.3 * i, 1.0 - 0.1 * i);
  const std::vector<Vec2> ly = smooth_centred(line, 5);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR((ly[i] - line[i]).norm(), 0.0, 1e-12);
}

TEST(Smoothing, CausalUsesPastSamplesOnly) {
  std::vector<Vec2> x;
  for (double v : {0.0, 1.0, 5.0, 3.0, 4.0, 10.0}) x.emplace_back(v, 0.0);
  const std::vector<Vec2> y = smooth_causal(x, 5);
  EXPECT_NEAR(y[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(y[1].x(), 0.5, 1e-12);
  EXPECT_NEAR(y[2].x(), 2.0, 1e-12);
  EXPECT_NEAR(y[4].x(), 13.0 / 5, 1e-12);
  EXPECT_NEAR(y[5].x(), 23.0 / 5, 1e-12);
  // Changing the last sample changes no earlier output.
  std::vector<Vec2> x2 = x;
  x2.back().x() = 100.0;
  const std::vector<Vec2> y2 = smooth_causal(x2, 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(y2[i], y[i]);
}

TEST(Windows, CompletenessRules) {
  const ProtocolParams p = unit_params();
  Dataset d;
  d.name = "hand";
  d.tracks.push_back(line_track(1, range_s(0, 9, 1), 1.0, 0.0));  // A: steps 0..9
  d.tracks.push_back(line_track(2, range_s(4, 9, 1), 1.0, 5.0));  // B: steps 4..9
  ExtractionStats stats;
  std::vector<PredictionProblem> pr = extract_problems(d, p, &stats);
  // s=0,1: only A observed (B first appears during the horizon: not evaluated);
  // s=2,3: B partly observed → dropped; s=4,5: A and B.
  ASSERT_EQ(pr.size(), 4u);
  EXPECT_EQ(pr[0].first_step, 0);
  EXPECT_EQ(pr[1].first_step, 1);
  EXPECT_EQ(pr[2].first_step, 4);
  EXPECT_EQ(pr[3].first_step, 5);
  EXPECT_EQ(pr[0].scene.people.size(), 1u);
  EXPECT_EQ(pr[2].scene.people.size(), 2u);
  EXPECT_EQ(stats.windows, 6);
  EXPECT_EQ(stats.dropped_partial_observation, 2);
  EXPECT_DOUBLE_EQ(pr[2].scene.t_now_s, 6.0);
  EXPECT_DOUBLE_EQ(pr[2].scene.dt_s, 1.0);
  ASSERT_EQ(pr[2].scene.people[1].positions_m.size(), 3u);
  EXPECT_EQ(pr[2].scene.people[1].id, 2);
  EXPECT_EQ(pr[2].scene.people[1].positions_m[2], Vec2(6, 5));
  ASSERT_EQ(pr[2].futures_m[1].size(), 2u);
  EXPECT_EQ(pr[2].futures_m[1][0], Vec2(7, 5));
  EXPECT_EQ(pr[2].futures_m[1][1], Vec2(8, 5));

  // A person who leaves before the end of the horizon drops the window.
  Dataset c = d;
  c.tracks.push_back(line_track(3, range_s(0, 3, 1), 1.0, 9.0));  // C: steps 0..3
  pr = extract_problems(c, p, &stats);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[0].first_step, 4);
  EXPECT_EQ(stats.dropped_incomplete_future, 2);

  // Minimum number of people, and the stride.
  ProtocolParams two = p;
  two.min_people = 2;
  EXPECT_EQ(extract_problems(d, two).size(), 2u);
  ProtocolParams stride = p;
  stride.stride_steps = 2;
  pr = extract_problems(d, stride);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[1].first_step, 4);

  // The longest horizon decides completeness: with 5 future steps only s=0 and s=1 remain
  // (A ends at step 9; s=4 would need step 11).
  ProtocolParams longer = p;
  longer.horizon_steps = {2, 5};
  pr = extract_problems(d, longer);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[1].futures_m[0].size(), 5u);

  // A gap inside a track that is not filled makes the windows across it partial.
  Dataset gap;
  gap.tracks.push_back(line_track(1, {0, 1, 2, 3, 5, 6, 7, 8, 9}, 1.0));
  pr = extract_problems(gap, p);  // s=5 only (obs 5..7, future 8..9)
  ASSERT_EQ(pr.size(), 1u);
  EXPECT_EQ(pr[0].first_step, 5);
  ProtocolParams fill = p;
  fill.max_gap_s = 4.0;
  EXPECT_EQ(extract_problems(gap, fill).size(), 6u);

  EXPECT_TRUE(extract_problems(Dataset{}, p).empty());
}

TEST(Windows, EmptyStretchesAreCountedNotWalked) {
  // Two people 40 steps apart with nobody in between, then one sample at t = 1e12 s: the empty
  // windows are counted (dropped for too few people) as one window at a time would count them,
  // and the far sample costs nothing (2.5e11 windows at 0.4 s steps used to be walked one by one).
  const ProtocolParams p = unit_params();  // 3 observed + 2 future steps
  Dataset d;
  d.tracks.push_back(line_track(1, range_s(0, 9, 1), 1.0, 0.0));    // steps 0..9: windows 0..5
  d.tracks.push_back(line_track(2, range_s(50, 59, 1), 1.0, 5.0));  // steps 50..59: 50..55
  ExtractionStats stats;
  std::vector<PredictionProblem> pr = extract_problems(d, p, &stats);
  ASSERT_EQ(pr.size(), 12u);
  EXPECT_EQ(pr[6].first_step, 50);
  EXPECT_EQ(stats.windows, 56);  // s = 0 … 55
  // Windows 6 … 7 see person 1 with no full future; 8 … 9 see them only partly; 10 … 47 see nobody;
  // 48 … 49 see person 2 only partly.
  EXPECT_EQ(stats.dropped_too_few_people, 38);
  EXPECT_EQ(stats.dropped_partial_observation + stats.dropped_incomplete_future, 6);
  EXPECT_EQ(stats.windows, static_cast<int64_t>(pr.size()) + stats.dropped_too_few_people +
                               stats.dropped_partial_observation + stats.dropped_incomplete_future);

  Dataset far = d;
  far.tracks.push_back(line_track(3, {1e12}, 1.0, 9.0));
  ExtractionStats far_stats;
  const std::vector<PredictionProblem> far_pr = extract_problems(far, p, &far_stats);
  ASSERT_EQ(far_pr.size(), pr.size());
  for (size_t i = 0; i < pr.size(); ++i) EXPECT_EQ(far_pr[i].first_step, pr[i].first_step);
  EXPECT_GT(far_stats.windows, int64_t{999'999'999'990});
}

TEST(Windows, PerAgentCompletenessKeepsWindowsAndMarksContextPeople) {
  ProtocolParams p = unit_params();
  p.completeness = Completeness::kAgent;
  Dataset d;
  d.tracks.push_back(line_track(1, range_s(0, 9, 1), 1.0, 0.0));  // A: steps 0..9
  d.tracks.push_back(line_track(2, range_s(4, 9, 1), 1.0, 5.0));  // B: steps 4..9
  d.tracks.push_back(line_track(3, range_s(0, 3, 1), 1.0, 9.0));  // C: steps 0..3
  ExtractionStats stats;
  const std::vector<PredictionProblem> pr = extract_problems(d, p, &stats);
  // Every window s = 0..5 has A complete; none is dropped.
  ASSERT_EQ(pr.size(), 6u);
  // s=0: A scored, C (ends at 3, obs 0..2) context with an empty future.
  ASSERT_EQ(pr[0].scene.people.size(), 2u);
  EXPECT_EQ(pr[0].futures_m[0].size(), 2u);
  EXPECT_EQ(pr[0].scene.people[1].id, 3);
  EXPECT_TRUE(pr[0].futures_m[1].empty());
  // s=2: obs 2..4. B appeared at 4: context with one observed position; C gone by 4: left out.
  ASSERT_EQ(pr[2].scene.people.size(), 2u);
  EXPECT_EQ(pr[2].scene.people[1].id, 2);
  EXPECT_EQ(pr[2].scene.people[1].positions_m, std::vector<Vec2>{Vec2(4, 5)});
  EXPECT_TRUE(pr[2].futures_m[1].empty());
  // s=4: A and B both scored.
  EXPECT_EQ(pr[4].futures_m[1].size(), 2u);
  EXPECT_GT(stats.context_partial_observation + stats.context_incomplete_future, 0);
  EXPECT_EQ(stats.dropped_partial_observation, 0);
  EXPECT_NE(p.describe().find("per-agent"), std::string::npos);
}

TEST(Windows, ScoringSkipsContextPeople) {
  const Prediction predicted = {{Vec2(1, 0)}, {Vec2(50, 50)}};
  const std::vector<std::vector<Vec2>> truth = {{Vec2(1, 1)}, {}};
  const ProblemError e = problem_error(predicted, truth, 1);
  ASSERT_EQ(e.people.size(), 1u);
  EXPECT_EQ(e.index, std::vector<size_t>{0});
  EXPECT_DOUBLE_EQ(e.mean.ade_m, 1.0);
  EXPECT_THROW(problem_error(predicted, {{}, {}}, 1), Error);
}

TEST(Windows, SimulatedDatasetsWithAtlasDownsampling) {
  const std::string data = std::string(RHAP_SOURCE_DIR) + "/data";
  const io::AtlasDatasetConfig cfg =
      io::read_atlas_dataset_config(data + "/atlas_cfg/dataset_config_simulated_crossing.yaml");
  const ProtocolParams p = io::atlas_protocol(cfg);
  EXPECT_NEAR(p.step_s, 0.4, 1e-12);
  EXPECT_TRUE(p.downsample);
  const Dataset d = io::read_atlas_ndjson(data + "/atlas_synthetic/simulated_crossing.ndjson",
                                          cfg.frame_period_s());
  const std::vector<PredictionProblem> pr = extract_problems(d, p);
  ASSERT_FALSE(pr.empty());
  EXPECT_EQ(pr[0].scene.people.size(), 2u);
  EXPECT_EQ(pr[0].scene.people[0].positions_m.size(), 8u);
  EXPECT_EQ(pr[0].futures_m[0].size(), 12u);
}

}  // namespace
}  // namespace rhap::prediction
