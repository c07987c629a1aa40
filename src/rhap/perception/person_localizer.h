#pragma once
// Person masks → 3-D positions, and people removed from the depth image (paper, "Image
// Segmentation" and "Object Masking and Pointcloud Conversion"). A mask scoring ≥ α_mask is kept;
// its position is the back-projection of (median u, median v) of its pixels with a depth return
// at their median depth z̃, moved surface_to_centre_m further along the horizontal viewing ray
// (the camera sees the person's front; rhap's addition, 0 in the paper). Head mode (KTP ground
// truth is the head): only the top head_fraction of the mask's pixels, moved head_offset_m along
// the viewing ray (paper: 10 %, 12.5 cm). Masks cut by the image's side border are placed from
// their inner edge (see LocalizerParams). Kept masks are dilated (OpenCV, 4 iterations of 5×5)
// and their pixels set to NaN in the depth image that updates the static map.
#include <vector>

#include "rhap/perception/segmenter.h"

namespace rhap::perception {

struct LocalizerParams {
  double score_threshold = 0.7;       // α_mask (paper); back-ends may be calibrated lower
  int dilation_iterations = 4;        // paper: four iterations ...
  int dilation_kernel_px = 5;         // ... of a 5×5 kernel (odd, ≥ 1)
  double surface_to_centre_m = 0.05;  // body mode: visible surface → body axis, along the ray
                                      // (calibrated on the rendered bodies; paper: 0)
  bool head_mode = false;             // position of the head instead of the body
  double head_fraction = 0.10;        // head mode: top fraction of the mask's pixels (paper 10 %)
  double head_offset_m = 0.125;       // head mode: offset along the viewing ray (paper 12.5 cm)
  int min_valid_pixels = 10;          // fewer mask pixels with depth → no detection
  // A mask cut by the left or right image border shows only part of the person, so its median
  // pixel lies off-centre: then the position is the mask's inner edge (its 5th percentile column
  // from the border side) moved body_half_width_m towards the border (rhap's addition).
  int border_margin_px = 2;         // a mask within this of the side border is cut by it
  double body_half_width_m = 0.22;  // half a person's shoulder width
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct PersonDetection {
  Vec3 position_m = Vec3::Zero();  // in `map` (body mode: z of the median pixel; head: the head)
  double score = 0.0;
  PixelBox box;
  int valid_pixels = 0;  // mask pixels with a depth return that the estimate used
  double median_depth_m = 0.0;
  int truth_id = -1;           // from the truth back-end, for evaluation
  bool cut_by_border = false;  // the mask touched the left or right image border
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

// The depth image with every kept (score ≥ threshold) mask, dilated, set to NaN: what the static
// map integrates. Same errors as localize_people (the pose is not needed).
DepthImage remove_people(const RgbdFrame& frame, const std::vector<PersonMask>& masks,
                         const LocalizerParams& params = {});

// Union of the masks dilated `iterations` times with a k×k square kernel (OpenCV cv::dilate).
MaskImage dilate_union(int width, int height, const std::vector<const MaskImage*>& masks,
                       int kernel_px, int iterations);

}  // namespace rhap::perception
