#pragma once
// The perception cycle for people (paper Fig. flowchart, left half): segment the RGB image (a
// back-end, segmenter.h) → keep masks scoring ≥ α_mask → person positions from mask and depth
// (person_localizer.h) → tracks (person_tracker.h), and the depth image with the dilated person
// masks removed for the static map. The segmenter may run on every detect_every-th frame only;
// between those frames the tracks are predicted (constant velocity) and no depth is handed to the
// map (people could not be removed from it).
#include <memory>

#include "rhap/core/timer.h"
#include "rhap/perception/person_localizer.h"
#include "rhap/perception/person_tracker.h"

namespace rhap::perception {

struct PersonPerceptionParams {
  LocalizerParams localizer;  // its score_threshold is replaced by the back-end's default ...
  bool use_backend_threshold = true;  // ... unless this is false
  TrackerParams tracker;
  // A detection matched to a track moving at least this fast is placed with the track's heading
  // (position_with_heading); slower tracks and new ones: heading unknown. ∞ turns it off.
  double heading_min_speed_mps = 0.3;
  int detect_every = 1;  // run the segmenter on every N-th frame (1 = every frame)
  // Confirmed tracks are reported when they were seen at the last segmented frame or at most
  // this long before it; tracks of people out of view or occluded live on (their ids survive,
  // tracker.max_unseen_s) but are not reported.
  double report_unseen_s = 0.0;
  template <class V>
  void visit(V& v) {
    v.group("localizer", localizer, "mask and depth → position");
    v.field("use_backend_threshold", use_backend_threshold,
            "the back-end's calibrated score threshold replaces localizer.score_threshold");
    v.group("tracker", tracker, "detections → tracks");
    v.field("heading_min_speed_mps", heading_min_speed_mps,
            "tracks this fast place detections with their heading");
    v.field("detect_every", detect_every, "segment every N-th frame");
    v.field("report_unseen_s", report_unseen_s,
            "confirmed tracks unseen at most this long before the last segmented frame are "
            "reported");
  }
  void validate() const;
};

struct PerceptionStep {
  bool segmented = false;                   // the segmenter ran on this frame
  std::vector<PersonMask> masks;            // its masks (all scores)
  std::vector<PersonDetection> detections;  // kept masks with a position (walking tracks' heading)
  LocalizationReport report;
  std::vector<PersonTrack> tracks;         // confirmed and reported (see params), at the frame time
  std::optional<DepthImage> static_depth;  // people removed (segmented frames only)
  Timings timings;  // "segment", "localize", "remove" (segmented frames), "track"
};

class PersonPerception {
 public:
  // Throws rhap::Error for a null segmenter or bad params.
  PersonPerception(std::unique_ptr<Segmenter> segmenter, PersonPerceptionParams params = {});
  // One frame (frames in time order). want_static_depth: also produce the people-free depth.
  // Throws rhap::Error for a frame that fails validate() or has no camera pose.
  PerceptionStep process(const RgbdFrame& frame, bool want_static_depth = false);
  const Segmenter& segmenter() const { return *segmenter_; }
  const PersonTracker& tracker() const { return tracker_; }
  const PersonPerceptionParams& params() const { return params_; }
  double score_threshold() const { return params_.localizer.score_threshold; }

 private:
  std::unique_ptr<Segmenter> segmenter_;
  PersonPerceptionParams params_;
  PersonTracker tracker_;
  int64_t frames_ = 0;
  double last_segmented_s_ = 0.0;
};

}  // namespace rhap::perception
