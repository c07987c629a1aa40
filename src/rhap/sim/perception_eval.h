#pragma once
// Person perception scored against the rendered ground truth with CLEAR-MOT (clear_mot.h): a
// sequence (perception_sequences.h) is rendered frame by frame (rgbd_renderer.h), run through the
// perception cycle (perception/person_perception.h) and both the tracks (with identities) and the
// raw per-frame detections (no identities — the paper's protocol, which did not track) are
// matched to the people who are visible: a person is ground truth in a frame when at least
// min_visible_pixels of them are the first hit and half that many of those have a depth return
// (so fully occluded, out-of-view and out-of-range people — whom no RGB-D method can place — are
// not counted as misses).
#include <functional>
#include <set>
#include <string>

#include "rhap/perception/clear_mot.h"
#include "rhap/perception/person_perception.h"
#include "rhap/sim/perception_sequences.h"
#include "rhap/sim/rgbd_renderer.h"

namespace rhap::sim {

struct PerceptionEvalParams {
  perception::PersonPerceptionParams perception;
  perception::ClearMotParams mot;
  RenderParams render;
  int min_visible_pixels = 300;  // fewer visible pixels: not ground truth in that frame
  double duration_s = 0.0;       // 0: the sequence's own
  uint64_t seed = 1;             // render noise
  std::function<void(int frame, int frames)> progress;  // optional

  // The progress callback is left out.
  template <class V>
  void visit(V& v) {
    v.group("perception", perception, "the perception cycle");
    v.group("mot", mot, "CLEAR-MOT matching");
    v.group("render", render, "the rendered frames");
    v.field("min_visible_pixels", min_visible_pixels,
            "fewer visible pixels: not ground truth in that frame");
    v.field("duration_s", duration_s, "0: the sequence's own");
    v.field("seed", seed, "render noise");
  }
};

// A perceived track point, for writing perceived trajectories (CSV) and prediction experiments.
struct PerceivedPoint {
  double t_s = 0.0;
  int track_id = 0;
  Vec2 position_m = Vec2::Zero();
};

struct PerceptionEvalResult {
  std::string sequence, backend, camera;
  int frames = 0, segmented_frames = 0;
  perception::ClearMotResult tracks;      // confirmed tracks vs visible people, every frame
  perception::ClearMotResult detections;  // per-frame detections (no ids), segmented frames
  double render_ms = 0.0, segment_ms = 0.0, localize_ms = 0.0, remove_ms = 0.0,
         track_ms = 0.0;  // medians per frame (segment/localize/remove: segmented frames)
  std::vector<PerceivedPoint> perceived;                           // every reported track position
  std::vector<std::pair<double, std::vector<PersonTruth>>> truth;  // per frame, all people
};

// Ids of the people a rendered frame shows well enough to be located: at least min_pixels
// first-hit truth pixels, half that many of them with a depth return (the ground truth above).
std::set<int> locatable_people(const perception::RgbdFrame& frame, int min_pixels);

// Throws rhap::Error for bad params or a back-end that cannot be created.
PerceptionEvalResult evaluate_perception(const PerceptionSequence& sequence,
                                         std::unique_ptr<perception::Segmenter> segmenter,
                                         const PerceptionEvalParams& params = {});

}  // namespace rhap::sim
