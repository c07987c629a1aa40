#pragma once
// Person masks → 3-D positions, and people removed from the depth image (paper, "Image
// Segmentation" and "Object Masking and Pointcloud Conversion"). A mask scoring ≥ α_mask is kept;
// its position is the back-projection of (median u, median v) of its pixels with a depth return
// at their median depth z̃, moved o(α) further along the horizontal viewing ray (the camera sees
// the body's near surface; rhap's addition, 0 in the paper; see LocalizerParams). Head mode (KTP
// ground truth is the head): only the top head_fraction of the mask's pixels, moved head_offset_m
// along the viewing ray (paper: 10 %, 12.5 cm). Masks cut by the image's side border are placed
// from their inner edge (see LocalizerParams). Kept masks are dilated (OpenCV, 4 iterations of 5×5)
// and their pixels set to NaN in the depth image that updates the static map.
#include <vector>

#include "rhap/perception/segmenter.h"

namespace rhap::perception {

struct LocalizerParams {
  double score_threshold = 0.7;  // α_mask (paper); back-ends may be calibrated lower
  int dilation_iterations = 4;   // paper: four iterations ...
  int dilation_kernel_px = 5;    // ... of a 5×5 kernel (odd, ≥ 1)
  // Body mode: the visible surface → the body axis, along the horizontal viewing ray. A torso is
  // wider than it is deep, so the offset depends on the angle α between the person's heading and
  // the ray: o(α) = o_front·cos²α + o_side·sin²α. A single frame does not know the heading: then
  // o = (o_front + o_side)/2, the mean over α; the tracker knows it for walking people
  // (position_with_heading). Least-squares fit on the rendered bodies (docs/perception.md).
  double surface_to_centre_front_m = 0.07;  // seen from the front or the back
  double surface_to_centre_side_m = 0.13;   // seen from the side
  bool head_mode = false;                   // position of the head instead of the body
  double head_fraction = 0.10;   // head mode: top fraction of the mask's pixels (paper 10 %)
  double head_offset_m = 0.125;  // head mode: offset along the viewing ray (paper 12.5 cm)
  int min_valid_pixels = 10;     // fewer mask pixels with depth → no detection
  // A mask cut by the left or right image border shows only part of the person, so its median
  // pixel lies off-centre: then the position is the mask's inner edge (its 5th percentile column
  // from the border side) moved body_half_width_m towards the border (rhap's addition).
  int border_margin_px = 2;         // a mask within this of the side border is cut by it
  double body_half_width_m = 0.22;  // half a person's shoulder width
  template <class V>
  void visit(V& v) {
    v.field("score_threshold", score_threshold, "α_mask: masks scoring less are dropped");
    v.field("dilation_iterations", dilation_iterations, "mask dilation iterations ...");
    v.field("dilation_kernel_px", dilation_kernel_px, "... of this odd kernel");
    v.field("surface_to_centre_front_m", surface_to_centre_front_m,
            "visible surface → body axis, seen from the front or back");
    v.field("surface_to_centre_side_m", surface_to_centre_side_m, "... seen from the side");
    v.field("head_mode", head_mode, "position of the head instead of the body");
    v.field("head_fraction", head_fraction, "head mode: top fraction of the mask's pixels");
    v.field("head_offset_m", head_offset_m, "head mode: offset along the viewing ray");
    v.field("min_valid_pixels", min_valid_pixels, "fewer mask pixels with depth: no detection");
    v.field("border_margin_px", border_margin_px, "a mask within this of a side border is cut");
    v.field("body_half_width_m", body_half_width_m, "half a person's shoulder width");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct PersonDetection {
  Vec3 position_m = Vec3::Zero();  // in `map` (body mode: z of the median pixel; head: the head)
  double score = 0.0;
  PixelBox box;
  int valid_pixels = 0;  // mask pixels with a depth return that the estimate used
  double median_depth_m = 0.0;
  int truth_id = -1;                   // from the truth back-end, for evaluation
  bool cut_by_border = false;          // the mask touched the left or right image border
  Vec2 view_direction = Vec2::Zero();  // horizontal unit viewing ray (body mode), in `map`
  double centre_offset_m = 0.0;        // the offset o applied along view_direction
};

// What happened to every mask: nothing is dropped without being counted.
struct LocalizationReport {
  int masks = 0;
  int kept = 0;
  int below_threshold = 0;
  int without_depth = 0;  // kept by score, but fewer than min_valid_pixels with depth
};

// Throws rhap::Error for a frame that fails validate(), a frame without a camera pose, a mask of
// a size other than the frame's, or a non-finite score.
std::vector<PersonDetection> localize_people(const RgbdFrame& frame,
                                             const std::vector<PersonMask>& masks,
                                             const LocalizerParams& params = {},
                                             LocalizationReport* report = nullptr);

// o(α) of LocalizerParams for a person heading along heading_unit seen along view_direction
// (unit vectors on the floor); a zero heading means unknown: (o_front + o_side)/2.
double surface_to_centre_m(const LocalizerParams& params, const Vec2& view_direction,
                           const Vec2& heading_unit);

// The detection's position for a person known to head along heading_unit: the offset along the
// viewing ray replaced by o(α). Unchanged in head mode and for a detection without a horizontal
// view direction (seen from straight above).
Vec3 position_with_heading(const PersonDetection& detection, const LocalizerParams& params,
                           const Vec2& heading_unit);

// The depth image with every kept (score ≥ threshold) mask, dilated, set to NaN: what the static
// map integrates. Same errors as localize_people (the pose is not needed).
DepthImage remove_people(const RgbdFrame& frame, const std::vector<PersonMask>& masks,
                         const LocalizerParams& params = {});

// Union of the masks dilated `iterations` times with a k×k square kernel (OpenCV cv::dilate).
MaskImage dilate_union(int width, int height, const std::vector<const MaskImage*>& masks,
                       int kernel_px, int iterations);

}  // namespace rhap::perception
