// Rendered perception sequences and their CLEAR-MOT evaluation with the truth back-end (the
// issue's target: MOTA ≥ 95 %, MOTP ≤ 0.05 m), plus the closed loop from rendered frames.
#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/perception/segmenter.h"
#include "rhap/sim/perceived_walkers.h"
#include "rhap/sim/perception_eval.h"

namespace rhap::sim {
namespace {

TEST(PerceptionSequence, ScriptedPeopleWalkTheirPolylinesBackAndForth) {
  const PerceptionSequence s = make_perception_sequence("back_and_forth");
  ASSERT_EQ(s.people.size(), 1u);
  const Vec2 a = s.people[0].waypoints_m[0], b = s.people[0].waypoints_m[1];
  const double L = (b - a).norm(), v = s.people[0].speed_mps, pause = s.people[0].turn_pause_s;
  EXPECT_NEAR((s.people_at(0.0)[0].position_m - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.people_at(L / v)[0].position_m - b).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.people_at(L / v + 0.5 * pause)[0].position_m - b).norm(), 0.0, 1e-9);
  EXPECT_EQ(s.people_at(L / v + 0.5 * pause)[0].speed_mps, 0.0);  // turning round
  EXPECT_NEAR((s.people_at(2 * L / v + pause)[0].position_m - a).norm(), 0.0, 1e-9);
  const PersonTruth mid_back = s.people_at(1.5 * L / v + pause)[0];
  EXPECT_NEAR((mid_back.position_m - 0.5 * (a + b)).norm(), 0.0, 1e-9);
  const Vec2 back_dir = (a - b).normalized();
  EXPECT_NEAR(std::atan2(back_dir.y(), back_dir.x()), mid_back.heading_rad, 1e-9);
  EXPECT_EQ(make_perception_sequence("group").people.size(), 4u);
  EXPECT_THROW(make_perception_sequence("jumping"), Error);
  // The robot camera moves; the static one does not.
  EXPECT_GT((s.camera_pose(0.0).translation() - s.camera_pose(3.0).translation()).norm(), 0.05);
  const PerceptionSequence st = make_perception_sequence("running", SequenceCamera::kStatic);
  EXPECT_NEAR((st.camera_pose(0.0).translation() - st.camera_pose(3.0).translation()).norm(), 0.0,
              1e-12);
}

TEST(PerceptionEval, TruthBackendMeetsTheTargetsOnTheRenderedSequences) {
  for (const std::string name : {"back_and_forth", "running"}) {  // running: seen side-on
    const PerceptionSequence s = make_perception_sequence(name);
    PerceptionEvalParams p;
    p.duration_s = 6.0;
    const PerceptionEvalResult r = evaluate_perception(s, perception::make_segmenter("truth"), p);
    ASSERT_GT(r.tracks.ground_truth, 40) << name;
    EXPECT_GE(r.tracks.mota(), 0.95) << name;
    EXPECT_LE(r.tracks.motp_m(), 0.05) << name;
    EXPECT_LE(r.detections.motp_m(), 0.05) << name;
    EXPECT_EQ(r.tracks.id_switches, 0) << name;
    EXPECT_EQ(r.frames, 91);
  }
}

TEST(PerceptionEval, DetectingEveryThirdFrameStillTracks) {
  const PerceptionSequence s = make_perception_sequence("back_and_forth");
  PerceptionEvalParams p;
  p.duration_s = 6.0;
  p.perception.detect_every = 3;
  const PerceptionEvalResult r = evaluate_perception(s, perception::make_segmenter("truth"), p);
  EXPECT_EQ(r.segmented_frames, 31);
  EXPECT_GE(r.tracks.mota(), 0.85);
  EXPECT_LE(r.tracks.motp_m(), 0.10);
}

TEST(PerceivedWalkers, TruthInterpolatesAndTheStaticCameraTracksTheWalkers) {
  prediction::TrackRecord tr{1, {0.0, 1.0, 3.0}, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 2)}};
  Vec2 p;
  ASSERT_TRUE(truth_at(tr, 0.5, 1.5, &p));
  EXPECT_NEAR((p - Vec2(0.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(truth_at(tr, 2.0, 1.5, &p));  // across a 2 s gap
  EXPECT_FALSE(truth_at(tr, 3.5, 1.5, &p));  // after the last sample
  PerceivedWalkersParams params;
  params.duration_s = 15.0;
  params.camera_hz = 5.0;
  const PerceivedWalkers w = record_perceived_walkers(params);
  EXPECT_EQ(w.frames, 76);
  EXPECT_EQ(w.truth.tracks.size(), 2u);
  EXPECT_GT(w.perceived_samples, 0.5 * w.truth_samples);
  EXPECT_LT(w.mean_error_m, 0.15);
  for (const auto& t : w.perceived.tracks) EXPECT_TRUE(t.id == 1 || t.id == 2);
  params.walkers = 0;
  EXPECT_THROW(record_perceived_walkers(params), Error);
}

}  // namespace
}  // namespace rhap::sim
