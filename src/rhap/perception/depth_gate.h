#pragma once
// Depth gating of a person box: a detector's box also covers the background and any person in
// front of or behind the one it found. The person's depth is taken as the median z̃ of the valid
// depths in the box's core (optionally only where a soft mask says "person"), and the mask keeps
// the box pixels with a return and |z − z̃| ≤ band_m:
//   mask(u, v) = [ (u, v) ∈ box ∧ within(u, v) ∧ z(u, v) valid ∧ |z(u, v) − z̃| ≤ band_m ].
// Pixels without a return (NaN or 0) are left out: a mask pixel must be a point on the person.
#include <optional>
#include <string>

#include "rhap/perception/image.h"

namespace rhap::perception {

struct DepthGateParams {
  double band_m = 0.45;        // keep depths within ± this of the person's median depth
  double core_fraction = 0.5;  // the median is taken over the central fraction of the box (w and h)
  int min_core_pixels = 12;    // fewer valid core pixels than this: no depth, the box is dropped

  template <class V>
  void visit(V& v) {
    v.field("band_m", band_m, "keep depths within ± this of the person's median depth");
    v.field("core_fraction", core_fraction, "the median is over this central fraction of the box");
    v.field("min_core_pixels", min_core_pixels, "fewer valid core pixels: the box is dropped");
  }
  // Throws rhap::Error naming the field: band ≤ 0, core fraction outside (0, 1], count < 1.
  void validate(const std::string& where = "depth gate") const;
};

// The box clipped to a width × height image (empty when it lies outside).
PixelBox clip_box(const PixelBox& box, int width, int height);

// The central core_fraction of the box (same centre), at least 1 × 1 for a non-empty box.
PixelBox core_box(const PixelBox& box, double core_fraction);

// Median of the valid depths (finite, > 0) in `box` where `within` is non-zero (all pixels when
// within is null), or nullopt with fewer than min_pixels of them. `within` must be image-sized.
std::optional<double> median_depth_m(const DepthImage& depth_m, const PixelBox& box,
                                     const MaskImage* within = nullptr, int min_pixels = 1);

// The gated mask (image-sized, 255 inside) for a person at reference_depth_m.
MaskImage depth_gated_mask(const DepthImage& depth_m, const PixelBox& box, double reference_depth_m,
                           double band_m, const MaskImage* within = nullptr);

// Median over the box core (restricted to `within` when that leaves enough pixels, else the
// whole core), then depth_gated_mask. nullopt when the core has too few valid depths.
std::optional<MaskImage> gate_box_by_depth(const DepthImage& depth_m, const PixelBox& box,
                                           const DepthGateParams& params,
                                           const MaskImage* within = nullptr);

// The bounding box of the non-zero pixels (empty when there are none).
PixelBox mask_bounding_box(const MaskImage& mask);

}  // namespace rhap::perception
