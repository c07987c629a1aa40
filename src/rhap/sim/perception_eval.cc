#include "rhap/sim/perception_eval.h"

#include <cmath>
#include <map>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"

namespace rhap::sim {

std::set<int> locatable_people(const perception::RgbdFrame& frame, int min_pixels) {
  std::map<int, int> visible, with_depth;
  for (size_t i = 0; i < frame.truth_instances.data.size(); ++i)
    if (const uint16_t label = frame.truth_instances.data[i]) {
      ++visible[label - 1];
      const float z = frame.depth_m.data[i];
      with_depth[label - 1] += std::isfinite(z) && z > 0.0f;
    }
  std::set<int> out;
  for (const auto& [id, n] : visible)
    if (n >= min_pixels && with_depth[id] >= min_pixels / 2) out.insert(id);
  return out;
}

PerceptionEvalResult evaluate_perception(const PerceptionSequence& seq,
                                         std::unique_ptr<perception::Segmenter> segmenter,
                                         const PerceptionEvalParams& params) {
  check(params.min_visible_pixels >= 1, "perception eval", "min_visible_pixels must be ≥ 1");
  check_non_negative(params.duration_s, "perception eval", "duration_s");
  PerceptionEvalResult r;
  r.sequence = seq.name;
  r.backend = segmenter ? segmenter->name() : "";
  r.camera = seq.camera == SequenceCamera::kRobot ? "robot" : "static";
  perception::PersonPerception perception(std::move(segmenter), params.perception);
  perception::ClearMot mot_tracks(params.mot), mot_detections(params.mot);
  const RenderWorld world = render_world_from_scene(seq.scene);
  const double duration = params.duration_s > 0 ? params.duration_s : seq.duration_s;
  const int frames = static_cast<int>(std::floor(duration * seq.frame_hz)) + 1;
  std::map<int, double> phase;  // gait phase per person
  double last_t = 0.0;
  std::vector<double> render_ms, segment_ms, localize_ms, remove_ms, track_ms;
  for (int k = 0; k < frames; ++k) {
    const double t = k / seq.frame_hz;
    const std::vector<PersonTruth> people = seq.people_at(t);
    std::vector<RenderPerson> bodies;
    for (const PersonTruth& p : people) {
      double& ph = phase[p.id];
      ph = advance_gait_phase(ph, p.speed_mps, t - last_t, params.render.body.stride_length_m);
      bodies.push_back(person_with_colours(p.id, p.position_m, p.heading_rad, p.speed_mps, ph));
    }
    last_t = t;
    Stopwatch sw;
    const perception::RgbdFrame frame =
        render(world, bodies, seq.intrinsics, seq.camera_pose(t), t, params.render,
               params.seed * 1000003ull + static_cast<uint64_t>(k));
    render_ms.push_back(sw.elapsed_ms());
    const perception::PerceptionStep step = perception.process(frame);
    const std::set<int> locatable = locatable_people(frame, params.min_visible_pixels);
    std::vector<perception::MotObject> gt, hyp;
    for (const PersonTruth& p : people)
      if (locatable.count(p.id)) gt.push_back({p.id, p.position_m});
    for (const perception::PersonTrack& tr : step.tracks) {
      hyp.push_back({tr.id, tr.position_m});
      r.perceived.push_back({t, tr.id, tr.position_m});
    }
    mot_tracks.add_frame(gt, hyp);
    if (step.segmented) {
      std::vector<perception::MotObject> det;
      for (const perception::PersonDetection& d : step.detections)
        det.push_back({-1, d.position_m.head<2>()});
      mot_detections.add_frame(gt, det);
      ++r.segmented_frames;
      segment_ms.push_back(step.timings.ms("segment"));
      localize_ms.push_back(step.timings.ms("localize"));
      remove_ms.push_back(step.timings.ms("remove"));
    }
    track_ms.push_back(step.timings.ms("track"));
    r.truth.push_back({t, people});
    if (params.progress) params.progress(k + 1, frames);
  }
  r.frames = frames;
  r.tracks = mot_tracks.result();
  r.detections = mot_detections.result();
  r.render_ms = median(render_ms);
  r.segment_ms = median(segment_ms);
  r.localize_ms = median(localize_ms);
  r.remove_ms = median(remove_ms);
  r.track_ms = median(track_ms);
  return r;
}

}  // namespace rhap::sim
