#pragma once
// The `truth` segmentation back-end: one mask per person label in the renderer's instance image
// (RgbdFrame::truth_instances, label k + 1 = person k), score 1. The upper bound of what a
// detector could give; frames without labels (real cameras) are an error.
#include <memory>

#include "rhap/perception/segmenter.h"

namespace rhap::perception {

class TruthSegmenter final : public Segmenter {
 public:
  // Throws rhap::Error when the frame carries no truth labels.
  std::vector<PersonMask> segment(const RgbdFrame& frame) override;
  std::string name() const override { return "truth"; }
  double default_score_threshold() const override { return 0.7; }
};

}  // namespace rhap::perception
