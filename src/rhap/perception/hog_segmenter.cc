#include "rhap/perception/hog_segmenter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/perception/dnn_segmenter.h"  // ScoredBox, non_max_suppression

namespace rhap::perception {

void HogSegmenterParams::validate(const std::string& where) const {
  check(score_threshold >= 0.0 && score_threshold < 1.0, where,
        "score_threshold = " + format_number(score_threshold) + " must be in [0, 1)");
  check_positive(upscale, where, "upscale");
  check(window_stride_px >= 8 && window_stride_px % 8 == 0, where,
        "window_stride_px = " + std::to_string(window_stride_px) +
            " must be a positive multiple of 8 (the HOG cell)");
  check(pyramid_scale > 1.0 && std::isfinite(pyramid_scale), where,
        "pyramid_scale = " + format_number(pyramid_scale) + " must be > 1");
  check(group_threshold >= 0, where,
        "group_threshold = " + std::to_string(group_threshold) + " must be >= 0");
  check(nms_iou >= 0.0 && nms_iou <= 1.0, where,
        "nms_iou = " + format_number(nms_iou) + " must be in [0, 1]");
  check(max_people >= 1, where, "max_people = " + std::to_string(max_people) + " must be >= 1");
  depth_gate.validate(where + ": depth_gate");
}

struct HogSegmenter::Impl {
  cv::HOGDescriptor hog;  // default: 64 × 128 window, 8 px cells, 9 bins
};

HogSegmenter::HogSegmenter(const HogSegmenterParams& params)
    : params_(params), impl_(std::make_unique<Impl>()) {
  params_.validate();
  impl_->hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

HogSegmenter::~HogSegmenter() = default;

std::vector<HogSegmenter::Box> HogSegmenter::detect_people(const RgbImage& rgb) const {
  check(!rgb.empty() && rgb.data.size() == static_cast<size_t>(rgb.pixels()) * 3,
        "hog segmenter: detect_people", "the RGB image is empty or its buffer has the wrong size");
  const cv::Mat image(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat scaled = image;
  if (params_.upscale != 1.0) {
    cv::resize(image, scaled, cv::Size(), params_.upscale, params_.upscale, cv::INTER_LINEAR);
  }
  std::vector<cv::Rect> found;
  std::vector<double> margins;
  if (scaled.cols >= 64 && scaled.rows >= 128) {
    // σ(m) ≥ t  ⇔  m ≥ logit(t); the SVM margin is the hit threshold.
    const double t = std::max(params_.score_threshold, 1e-6);
    const double hit = std::log(t / (1.0 - t));
    const cv::Size stride(params_.window_stride_px, params_.window_stride_px);
    impl_->hog.detectMultiScale(scaled, found, margins, hit, stride, cv::Size(8, 8),
                                params_.pyramid_scale, params_.group_threshold);
  }
  std::vector<ScoredBox> boxes;
  for (size_t i = 0; i < found.size(); ++i) {
    const cv::Rect& r = found[i];
    const double m = i < margins.size() ? margins[i] : 0.0;
    const double s = 1.0 / (1.0 + std::exp(-m));
    if (s < params_.score_threshold) continue;
    boxes.push_back({r.x / params_.upscale, r.y / params_.upscale,
                     (r.x + r.width) / params_.upscale, (r.y + r.height) / params_.upscale, s, 0});
  }
  boxes = non_max_suppression(std::move(boxes), params_.nms_iou);
  std::vector<Box> out;
  for (const ScoredBox& b : boxes) {
    const int u0 = static_cast<int>(std::floor(b.x0)), v0 = static_cast<int>(std::floor(b.y0));
    const int u1 = static_cast<int>(std::ceil(b.x1)), v1 = static_cast<int>(std::ceil(b.y1));
    const PixelBox box = clip_box({u0, v0, u1 - u0, v1 - v0}, rgb.width, rgb.height);
    if (!box.empty()) out.push_back({box, b.score});
    if (static_cast<int>(out.size()) == params_.max_people) break;
  }
  return out;
}

std::vector<PersonMask> HogSegmenter::segment(const RgbdFrame& frame) {
  validate(frame);
  const Stopwatch watch;
  const std::vector<Box> boxes = detect_people(frame.rgb);
  last_detector_ms_ = watch.elapsed_ms();
  std::vector<PersonMask> people;
  for (const Box& b : boxes) {
    std::optional<MaskImage> mask = gate_box_by_depth(frame.depth_m, b.box, params_.depth_gate);
    if (!mask) continue;  // no depth on this person
    PersonMask p;
    p.mask = std::move(*mask);
    p.score = b.score;
    p.box = b.box;
    people.push_back(std::move(p));
  }
  return people;
}

std::unique_ptr<Segmenter> make_hog_segmenter() { return std::make_unique<HogSegmenter>(); }
std::unique_ptr<Segmenter> make_hog_segmenter(const HogSegmenterParams& params) {
  return std::make_unique<HogSegmenter>(params);
}

}  // namespace rhap::perception
