#pragma once
// The paper's prediction-from-RGB-D experiment in simulation: walkers go goal to goal in the
// Oxford-IHM-like arena (walkers.h, arena.h) while a camera — a static RealSense-like camera 2 m
// up in a corner, or the HSR head camera on a robot standing in another corner that turns its
// base (≤ 0.6 rad/s) to keep the nearest person in view —
// renders frames (rgbd_renderer.h) that the perception cycle (perception/person_perception.h)
// turns into tracks. The result holds the true trajectories (the "motion capture", exact
// positions every frame) and the perceived ones relabelled with the true ids: a track takes the
// id of the person it was matched to (within association_radius_m, minimum-distance assignment per
// frame) most often, and contributes the frames where it was matched to that person; tracks never
// matched are dropped and counted.
#include <functional>
#include <string>

#include "rhap/prediction/protocol.h"
#include "rhap/sim/perception_sequences.h"
#include "rhap/sim/rgbd_renderer.h"

namespace rhap::sim {

struct PerceivedWalkersParams {
  double duration_s = 300.0;
  int walkers = 2;
  double camera_hz = 10.0;
  SequenceCamera camera = SequenceCamera::kStatic;
  std::string backend = "truth";
  int detect_every = 1;
  double association_radius_m = 0.5;
  RenderParams render;
  uint64_t seed = 1;
  std::function<void(int frame, int frames)> progress;  // optional

  // The progress callback is left out.
  template <class V>
  void visit(V& v) {
    v.field("duration_s", duration_s, "recorded time");
    v.field("walkers", walkers, "people in the arena at once");
    v.field("camera_hz", camera_hz, "frame rate");
    v.choice(
        "camera", camera, [](SequenceCamera c) { return to_string(c); }, parse_sequence_camera,
        "static (a fixed camera) or robot (the HSR head camera)");
    v.field("backend", backend, "segmentation back-end: truth, dnn or hog");
    v.field("detect_every", detect_every, "segment every detect_every-th frame");
    v.field("association_radius_m", association_radius_m,
            "a track matches a true person within this (per frame)");
    v.group("render", render, "the rendered frames");
    v.field("seed", seed, "render and walker noise");
  }
  void validate() const;
};

struct PerceivedWalkers {
  prediction::Dataset truth;      // exact positions every frame, ids 1 … walkers
  prediction::Dataset perceived;  // perceived positions, relabelled with the true ids
  std::vector<Vec2> goals_m;
  grid::Grid<float, 2> floor_sdf_m;  // the arena's floor field (the predictor's map)
  int frames = 0;
  int tracks_started = 0, tracks_dropped = 0;  // dropped: never matched to a person
  int64_t truth_samples = 0, perceived_samples = 0;
  double mean_error_m = 0.0;  // over perceived samples, against the truth at that frame
};

// Throws rhap::Error for bad params or an unknown back-end.
PerceivedWalkers record_perceived_walkers(const PerceivedWalkersParams& params);

// Truth position of track `id` at t by linear interpolation of its samples; false outside the
// samples or across a gap longer than max_gap_s.
bool truth_at(const prediction::TrackRecord& track, double t_s, double max_gap_s, Vec2* p_m);

}  // namespace rhap::sim
