#pragma once
// The `hog` person segmentation back-end: OpenCV's built-in HOG + linear-SVM pedestrian detector
// (Dalal & Triggs 2005; cv::HOGDescriptor::getDefaultPeopleDetector, 64 × 128 window) scans an
// image pyramid; each detection window with SVM margin m gets the score σ(m) = 1 / (1 + e^(−m))
// and its mask is the box gated by depth around the median depth of the box's core
// (depth_gate.h). No model files: the detector's weights are compiled into OpenCV.
#include <memory>
#include <string>
#include <vector>

#include "rhap/perception/depth_gate.h"
#include "rhap/perception/segmenter.h"

namespace rhap::perception {

// The score threshold the hog back-end is calibrated for (docs/models.md): σ(margin 0) = 0.5 is
// the SVM's decision boundary.
inline constexpr double kHogPersonScoreThreshold = 0.5;

struct HogSegmenterParams {
  double score_threshold = kHogPersonScoreThreshold;  // keep windows scoring at least this
  double upscale = 1.0;         // the image is resized by this first (> 1 finds people < 128 px)
  int window_stride_px = 8;     // detection window step (a multiple of the 8 px HOG cell)
  double pyramid_scale = 1.05;  // image pyramid step
  int group_threshold = 2;      // OpenCV's window grouping: clusters with fewer windows are dropped
  double nms_iou = 0.5;         // greedy NMS after grouping, as for dnn
  int max_people = 20;          // at most this many people per frame (best scores first)
  DepthGateParams depth_gate;   // depth gating of each person's box

  template <class V>
  void visit(V& v) {
    v.field("score_threshold", score_threshold, "keep windows scoring at least this");
    v.field("upscale", upscale, "the image is resized by this first");
    v.field("window_stride_px", window_stride_px, "detection window step (a multiple of 8 px)");
    v.field("pyramid_scale", pyramid_scale, "image pyramid step");
    v.field("group_threshold", group_threshold, "clusters with fewer windows are dropped");
    v.field("nms_iou", nms_iou, "greedy NMS after grouping");
    v.field("max_people", max_people, "at most this many people per frame (best first)");
    v.group("depth_gate", depth_gate, "depth gating of each person's box");
  }
  // Throws rhap::Error naming the field for values outside their ranges.
  void validate(const std::string& where = "hog segmenter") const;
};

class HogSegmenter : public Segmenter {
 public:
  explicit HogSegmenter(const HogSegmenterParams& params = {});
  ~HogSegmenter() override;

  std::vector<PersonMask> segment(const RgbdFrame& frame) override;
  std::string name() const override { return "hog"; }
  double default_score_threshold() const override { return kHogPersonScoreThreshold; }

  // Person boxes in frame pixels: x0, y0, x1, y1 and score, after grouping and NMS.
  struct Box {
    PixelBox box;
    double score = 0;
  };
  std::vector<Box> detect_people(const RgbImage& rgb) const;
  double last_detector_ms() const { return last_detector_ms_; }

 private:
  struct Impl;
  HogSegmenterParams params_;
  std::unique_ptr<Impl> impl_;
  double last_detector_ms_ = 0;
};

std::unique_ptr<Segmenter> make_hog_segmenter();
std::unique_ptr<Segmenter> make_hog_segmenter(const HogSegmenterParams& params);

}  // namespace rhap::perception
