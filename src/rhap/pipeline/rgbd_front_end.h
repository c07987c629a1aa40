#pragma once
// The left half of the paper's flowchart, frame by frame: an RGB-D frame → person segmentation
// (a back-end, perception/segmenter.h) → person positions → tracks → observations for the
// predictor; and the depth with the people removed → the static voxel map → its 3-D SDF and 2-D
// floor field, handed on whenever the map changed. A robot driver feeds camera frames here; a
// simulator feeds rendered ones (sim/). Knows nothing of simulation.
#include <memory>
#include <optional>
#include <vector>

#include "rhap/perception/person_perception.h"
#include "rhap/perception/static_map.h"
#include "rhap/pipeline/observation.h"

namespace rhap::pipeline {

struct FrontEndParams {
  perception::PersonPerceptionParams perception;  // α_mask from the back-end, detect every frame
  // The static map (its geometry must be set when map_from_camera): people-free depth integrated
  // frame by frame; off = the map given at construction stays as it is.
  bool map_from_camera = false;
  perception::StaticMapParams map;
  // Mapping from the camera over a known scene of this geometry; floor returns reach ±5 cm at 4 m
  // (2σ of the depth noise), so points below 0.12 m count as floor.
  static FrontEndParams mapping(const grid::GridGeometry3& geometry);

  // The map's geometry is left out (as in StaticMapParams::visit): the scene's, set by the user.
  template <class V>
  void visit(V& v) {
    v.group("perception", perception, "person segmentation → positions → tracks");
    v.field("map_from_camera", map_from_camera,
            "integrate people-free depth into the static map (false: the given map stays)");
    v.group("map", map, "the static map (its geometry aside)");
  }
  void validate() const;
};

struct FrontEndStep {
  double t_s = 0.0;                             // the frame's time
  std::vector<PersonObservation> observations;  // one per reported track, at t_s
  perception::PerceptionStep perception;        // masks, detections, tracks and timings
  std::optional<perception::StaticMapUpdateReport> map_update;  // when depth was integrated
  bool map_changed = false;  // the filtered occupancy changed: new fields below
  std::shared_ptr<const distance::DistanceField3> static_field;  // set when map_changed
  std::shared_ptr<const distance::DistanceField2> floor_field;   // set when map_changed
};

class RgbdFrontEnd {
 public:
  // prior: the known scene the map starts from (may be null: an empty map). Throws rhap::Error for
  // a null segmenter, bad params or a prior of another geometry than params.map.geometry.
  RgbdFrontEnd(std::unique_ptr<perception::Segmenter> segmenter, FrontEndParams params,
               const grid::OccupancyGrid3* prior = nullptr);
  // One frame (frames in time order). Throws rhap::Error for a frame that fails validate() or
  // has no camera pose.
  FrontEndStep process(const perception::RgbdFrame& frame);

  const perception::PersonPerception& perception() const { return perception_; }
  const perception::StaticMap* static_map() const { return map_.get(); }
  const FrontEndParams& params() const { return params_; }

 private:
  FrontEndParams params_;
  perception::PersonPerception perception_;
  std::unique_ptr<perception::StaticMap> map_;
};

}  // namespace rhap::pipeline
