#include "rhap/pipeline/rgbd_front_end.h"

#include "rhap/core/error.h"

namespace rhap::pipeline {

FrontEndParams FrontEndParams::mapping(const grid::GridGeometry3& geometry) {
  FrontEndParams p;
  p.map_from_camera = true;
  p.map.geometry = geometry;
  p.map.cloud.floor_height_m = 0.12;
  return p;
}

void FrontEndParams::validate() const {
  perception.validate();
  if (map_from_camera) map.validate("FrontEndParams.map");
}

RgbdFrontEnd::RgbdFrontEnd(std::unique_ptr<perception::Segmenter> segmenter, FrontEndParams params,
                           const grid::OccupancyGrid3* prior)
    : params_(std::move(params)), perception_(std::move(segmenter), params_.perception) {
  params_.validate();
  if (params_.map_from_camera) {
    map_ = std::make_unique<perception::StaticMap>(params_.map);
    if (prior) map_->seed(*prior);
  }
}

FrontEndStep RgbdFrontEnd::process(const perception::RgbdFrame& frame) {
  FrontEndStep out;
  out.t_s = frame.stamp_s();
  out.perception = perception_.process(frame, map_ != nullptr);
  for (const perception::PersonTrack& tr : out.perception.tracks)
    out.observations.push_back({tr.id, out.t_s, tr.position_m});
  if (map_ && out.perception.static_depth) {
    out.map_update = map_->integrate(frame, *out.perception.static_depth);
    if (out.map_update->filtered_flips > 0) {
      out.map_changed = true;
      out.static_field = map_->shared_sdf_field();
      out.floor_field = map_->shared_floor_field();
    }
  }
  return out;
}

}  // namespace rhap::pipeline
