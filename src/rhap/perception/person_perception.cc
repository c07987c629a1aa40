#include "rhap/perception/person_perception.h"

#include "rhap/core/error.h"
#include "rhap/core/timer.h"

namespace rhap::perception {

void PersonPerceptionParams::validate() const {
  localizer.validate();
  tracker.validate();
  check(detect_every >= 1, "perception params",
        "detect_every = " + std::to_string(detect_every) + " must be ≥ 1");
  check_non_negative(report_unseen_s, "perception params", "report_unseen_s");
  check(heading_min_speed_mps >= 0.0, "perception params",
        "heading_min_speed_mps = " + format_number(heading_min_speed_mps) + " must be ≥ 0");
}

PersonPerception::PersonPerception(std::unique_ptr<Segmenter> segmenter,
                                   PersonPerceptionParams params)
    : segmenter_(std::move(segmenter)), params_(params), tracker_(params.tracker) {
  check(segmenter_ != nullptr, "PersonPerception", "a segmentation back-end is required");
  if (params_.use_backend_threshold)
    params_.localizer.score_threshold = segmenter_->default_score_threshold();
  params_.validate();
}

PerceptionStep PersonPerception::process(const RgbdFrame& frame, bool want_static_depth) {
  validate(frame);
  check(frame.map_T_camera.has_value(), "perception",
        "the frame at t = " + format_number(frame.stamp_s()) + " s has no camera pose");
  PerceptionStep step;
  const double t = frame.stamp_s();
  step.segmented = frames_++ % params_.detect_every == 0;
  std::vector<Vec2> floor_positions;
  if (step.segmented) {
    Stopwatch timer;
    step.masks = segmenter_->segment(frame);
    step.timings.add("segment", timer.elapsed_ms());
    timer.restart();
    step.detections = localize_people(frame, step.masks, params_.localizer, &step.report);
    step.timings.add("localize", timer.elapsed_ms());
    for (const PersonDetection& d : step.detections)
      floor_positions.push_back(d.position_m.head<2>());
    if (want_static_depth) {
      timer.restart();
      step.static_depth = remove_people(frame, step.masks, params_.localizer);
      step.timings.add("remove", timer.elapsed_ms());
    }
  }
  Stopwatch timer;
  if (step.segmented) {
    // Walking people face where they go: the tracker's velocity gives the heading the offset
    // from the visible surface to the body axis depends on.
    auto with_heading = [&](int j, const Vec2& velocity_mps) -> Vec2 {
      const double speed = velocity_mps.norm();
      if (!(speed >= params_.heading_min_speed_mps) || speed == 0.0) return floor_positions[j];
      PersonDetection& d = step.detections[j];
      d.position_m = position_with_heading(d, params_.localizer, velocity_mps / speed);
      return d.position_m.head<2>();
    };
    tracker_.update(t, floor_positions, with_heading);
    last_segmented_s_ = t;
  }
  for (const PersonTrack& tr : tracker_.confirmed(t))
    if (last_segmented_s_ - tr.last_seen_s <= params_.report_unseen_s + 1e-9)
      step.tracks.push_back(tr);
  step.timings.add("track", timer.elapsed_ms());
  return step;
}

}  // namespace rhap::perception
