// The dnn back-end (CenterNet person boxes) on the renderer's people: on frames of the KTP-like
// perception sequences (robot camera), people fully in view at 1.5–6 m and mostly unoccluded are
// found at the default score threshold, and an empty room gives no person at all. Skips (with a
// message) when the model files of `make models` are missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rhap/perception/dnn_segmenter.h"
#include "rhap/sim/perception_sequences.h"
#include "rhap/sim/rgbd_renderer.h"
#include "support/dnn_models.h"

namespace rhap::perception {
namespace {

namespace fs = std::filesystem;

struct PixelBox {
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;  // inclusive
  int pixels = 0;
};

std::map<int, PixelBox> truth_boxes(const LabelImage& labels) {
  std::map<int, PixelBox> out;
  for (int v = 0; v < labels.height; ++v)
    for (int u = 0; u < labels.width; ++u) {
      const uint16_t l = labels.at(u, v);
      if (l == 0) continue;
      PixelBox& b = out[l - 1];
      b.u0 = std::min(b.u0, u), b.v0 = std::min(b.v0, v);
      b.u1 = std::max(b.u1, u), b.v1 = std::max(b.v1, v);
      ++b.pixels;
    }
  return out;
}

double iou(const ScoredBox& d, const PixelBox& b) {
  const double bx1 = b.u1 + 1.0, by1 = b.v1 + 1.0;
  const double ix = std::max(0.0, std::min(d.x1, bx1) - std::max(d.x0, double(b.u0)));
  const double iy = std::max(0.0, std::min(d.y1, by1) - std::max(d.y0, double(b.v0)));
  const double inter = ix * iy;
  return inter / (d.area() + (bx1 - b.u0) * (by1 - b.v0) - inter);
}

std::vector<sim::RenderPerson> bodies_at(const sim::PerceptionSequence& seq, double t) {
  std::vector<sim::RenderPerson> out;
  for (const sim::PersonTruth& p : seq.people_at(t))
    out.push_back(sim::person_with_colours(p.id, p.position_m, p.heading_rad, p.speed_mps,
                                           2 * M_PI * p.speed_mps * t / 1.4));
  return out;
}

// Fully in view (the person's 0.25 m circle at the floor and at head height projects inside the
// image), 1.5–6 m in front of the camera, and at least 70 % of the pixels it has when rendered
// alone are visible (not hidden by other people or furniture).
bool eligible(const sim::RenderPerson& person, const sim::PerceptionSequence& seq, double t,
              const sim::RenderWorld& world, int visible_pixels) {
  const Isometry3 T = seq.camera_pose(t);
  const Isometry3 cam_T_map = T.inverse();
  const PinholeIntrinsics& K = seq.intrinsics;
  const Vec3 centre = cam_T_map * Vec3(person.position_m.x(), person.position_m.y(), 1.0);
  if (centre.z() < 1.5 || centre.z() > 6.0) return false;
  for (int a = 0; a < 8; ++a)
    for (double z : {0.0, person.height_m}) {
      const Vec3 q = cam_T_map * Vec3(person.position_m.x() + 0.25 * std::cos(a * M_PI / 4),
                                      person.position_m.y() + 0.25 * std::sin(a * M_PI / 4), z);
      if (q.z() <= 0.0) return false;
      const double u = K.fx * q.x() / q.z() + K.cx, v = K.fy * q.y() / q.z() + K.cy;
      if (u < 0 || u >= K.width || v < 0 || v >= K.height) return false;
    }
  const RgbdFrame alone = sim::render(world, {person}, K, T, t, sim::RenderParams::exact());
  const int label = person.id + 1;
  const auto alone_pixels =
      std::count(alone.truth_instances.data.begin(), alone.truth_instances.data.end(), label);
  return alone_pixels > 0 && visible_pixels >= 0.7 * static_cast<double>(alone_pixels);
}

TEST(DnnRendered, FindsPeopleInViewOnThePerceptionSequences) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested on rendered people");
  DnnSegmenter dnn;
  const double threshold = dnn.default_score_threshold();
  constexpr int kFramesPerSequence = 6;
  int people = 0, found = 0, false_positives = 0, frames = 0;
  for (const std::string& name : sim::perception_sequence_names()) {
    const sim::PerceptionSequence seq =
        sim::make_perception_sequence(name, sim::SequenceCamera::kRobot);
    const sim::RenderWorld world = sim::render_world_from_scene(seq.scene);
    int seq_people = 0, seq_found = 0;
    for (int k = 0; k < kFramesPerSequence; ++k) {
      const double t = (k + 0.5) * seq.duration_s / kFramesPerSequence;
      const std::vector<sim::RenderPerson> bodies = bodies_at(seq, t);
      const RgbdFrame frame =
          sim::render(world, bodies, seq.intrinsics, seq.camera_pose(t), t, {}, 100 + k);
      ++frames;
      const std::map<int, PixelBox> truth = truth_boxes(frame.truth_instances);
      const std::vector<ScoredBox> boxes = dnn.detect_people(frame.rgb, threshold);
      std::vector<bool> used(boxes.size(), false);
      for (const sim::RenderPerson& b : bodies) {
        const auto it = truth.find(b.id);
        if (it == truth.end() || !eligible(b, seq, t, world, it->second.pixels)) continue;
        ++seq_people;
        int best = -1;
        double best_iou = 0.3;
        for (size_t j = 0; j < boxes.size(); ++j)
          if (!used[j] && iou(boxes[j], it->second) >= best_iou)
            best_iou = iou(boxes[j], it->second), best = static_cast<int>(j);
        if (best >= 0) used[best] = true, ++seq_found;
      }
      // A false positive overlaps no visible person (partly visible people count as people).
      for (size_t j = 0; j < boxes.size(); ++j) {
        if (used[j]) continue;
        bool person = false;
        for (const auto& [id, box] : truth) person |= box.pixels >= 30 && iou(boxes[j], box) >= 0.3;
        false_positives += !person;
      }
    }
    std::printf("[ dnn      ] %-15s %d of %d people in view found at %.2f\n", name.c_str(),
                seq_found, seq_people, threshold);
    people += seq_people;
    found += seq_found;
  }
  ASSERT_GE(people, 20) << "too few people in view to judge";
  // Measured over 60 frames per sequence: recall ≈ 0.93 at 0.4, no false positives.
  EXPECT_GE(found, 0.8 * people) << found << " of " << people << " people found";
  EXPECT_LE(false_positives, frames / 10)
      << false_positives << " false positives in " << frames << " frames";
}

TEST(DnnRendered, EmptyRoomHasNoPerson) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested on rendered people");
  DnnSegmenter dnn;
  for (const sim::SequenceCamera camera :
       {sim::SequenceCamera::kRobot, sim::SequenceCamera::kStatic})
    for (double t : {2.0, 9.0}) {
      const sim::PerceptionSequence seq = sim::make_perception_sequence("group", camera);
      const RgbdFrame frame = sim::render(sim::render_world_from_scene(seq.scene), {},
                                          seq.intrinsics, seq.camera_pose(t), t, {}, 7);
      const std::vector<ScoredBox> boxes =
          dnn.detect_people(frame.rgb, dnn.default_score_threshold());
      EXPECT_TRUE(boxes.empty()) << boxes.size() << " people in an empty room (t = " << t
                                 << ", best score " << (boxes.empty() ? 0.0 : boxes[0].score)
                                 << ")";
    }
}

}  // namespace
}  // namespace rhap::perception
