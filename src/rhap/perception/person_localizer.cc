#include "rhap/perception/person_localizer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rhap/core/error.h"

namespace rhap::perception {

void LocalizerParams::validate() const {
  const std::string where = "localizer params";
  check(std::isfinite(score_threshold) && score_threshold >= 0.0 && score_threshold <= 1.0, where,
        "score_threshold = " + format_number(score_threshold) + " must lie in [0, 1]");
  check(dilation_iterations >= 0, where, "dilation_iterations must be ≥ 0");
  check(dilation_kernel_px >= 1 && dilation_kernel_px % 2 == 1, where,
        "dilation_kernel_px = " + std::to_string(dilation_kernel_px) + " must be odd and ≥ 1");
  check_non_negative(surface_to_centre_front_m, where, "surface_to_centre_front_m");
  check_non_negative(surface_to_centre_side_m, where, "surface_to_centre_side_m");
  check(head_fraction > 0.0 && head_fraction <= 1.0, where,
        "head_fraction = " + format_number(head_fraction) + " must lie in (0, 1]");
  check_non_negative(head_offset_m, where, "head_offset_m");
  check(border_margin_px >= 0, where, "border_margin_px must be ≥ 0");
  check_non_negative(body_half_width_m, where, "body_half_width_m");
  check(min_valid_pixels >= 1, where, "min_valid_pixels must be ≥ 1");
}

namespace {

void check_masks(const RgbdFrame& frame, const std::vector<PersonMask>& masks) {
  for (size_t i = 0; i < masks.size(); ++i) {
    const std::string where = "person mask " + std::to_string(i);
    check(masks[i].mask.same_size(frame.intrinsics.width, frame.intrinsics.height), where,
          "is " + std::to_string(masks[i].mask.width) + "×" + std::to_string(masks[i].mask.height) +
              " but the frame is " + std::to_string(frame.intrinsics.width) + "×" +
              std::to_string(frame.intrinsics.height));
    check(std::isfinite(masks[i].score), where, "score must be finite");
  }
}

bool has_return(float d) { return std::isfinite(d) && d > 0.0f; }

double median(std::vector<double>& v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

}  // namespace

std::vector<PersonDetection> localize_people(const RgbdFrame& frame,
                                             const std::vector<PersonMask>& masks,
                                             const LocalizerParams& params,
                                             LocalizationReport* report) {
  params.validate();
  validate(frame);
  check(frame.map_T_camera.has_value(), "localize_people",
        "the frame at t = " + format_number(frame.stamp_s()) +
            " s has no camera pose; positions in `map` need one");
  check_masks(frame, masks);
  LocalizationReport r;
  r.masks = static_cast<int>(masks.size());
  std::vector<PersonDetection> out;
  const int W = frame.intrinsics.width, H = frame.intrinsics.height;
  std::vector<double> us, vs, zs;
  for (const PersonMask& m : masks) {
    if (m.score < params.score_threshold) {
      ++r.below_threshold;
      continue;
    }
    struct Px {
      int u, v;
      float z;
    };
    std::vector<Px> px;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        if (!m.mask.at(u, v)) continue;
        const float z = frame.depth_m.at(u, v);
        if (has_return(z)) px.push_back({u, v, z});
      }
    if (params.head_mode && !px.empty()) {
      // px is in row order: the first head_fraction of it is the top of the mask.
      const size_t n = std::max<size_t>(1, std::llround(params.head_fraction * px.size()));
      px.resize(std::min(n, px.size()));
    }
    if (static_cast<int>(px.size()) < params.min_valid_pixels) {
      ++r.without_depth;
      continue;
    }
    us.clear(), vs.clear(), zs.clear();
    int u_min = W, u_max = -1;
    for (const Px& p : px) {
      us.push_back(p.u + 0.5), vs.push_back(p.v + 0.5), zs.push_back(p.z);
      u_min = std::min(u_min, p.u), u_max = std::max(u_max, p.u);
    }
    const double z = median(zs);
    const bool cut_left = u_min <= params.border_margin_px;
    const bool cut_right = u_max >= W - 1 - params.border_margin_px;
    const int cut = cut_left == cut_right ? 0 : (cut_right ? +1 : -1);  // wider than the image: 0
    double u = 0.0;
    if (cut != 0) {
      // The inner edge: the 5th percentile column seen from the far side of the cut.
      std::vector<double> sorted = us;
      const size_t k = static_cast<size_t>(0.05 * (sorted.size() - 1));
      const size_t at = cut > 0 ? k : sorted.size() - 1 - k;
      std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
      u = sorted[at];
    } else {
      u = median(us);
    }
    const Vec3 p_cam = back_project(frame.intrinsics, u, median(vs), z);
    Vec3 p_map = *frame.map_T_camera * p_cam;
    const Vec3 ray = p_map - frame.map_T_camera->translation();
    Vec2 view = Vec2::Zero();
    double offset = 0.0;
    if (params.head_mode) {
      p_map += params.head_offset_m * ray.normalized();
    } else if (ray.head<2>().norm() > 1e-9) {
      view = ray.head<2>().normalized();
      offset = surface_to_centre_m(params, view, Vec2::Zero());
      p_map.head<2>() += offset * view;
    }
    if (cut != 0) {
      // Towards the border: the camera's x axis (image right) on the floor.
      Vec2 right = frame.map_T_camera->linear().col(0).head<2>();
      if (right.norm() > 1e-9)
        p_map.head<2>() += cut * params.body_half_width_m * right.normalized();
    }
    PersonDetection d;
    d.position_m = p_map;
    d.score = m.score;
    d.box = m.box;
    d.valid_pixels = static_cast<int>(px.size());
    d.median_depth_m = z;
    d.truth_id = m.truth_id;
    d.cut_by_border = cut != 0;
    d.view_direction = view;
    d.centre_offset_m = offset;
    out.push_back(d);
    ++r.kept;
  }
  if (report) *report = r;
  return out;
}

double surface_to_centre_m(const LocalizerParams& params, const Vec2& view_direction,
                           const Vec2& heading_unit) {
  const double c = heading_unit.dot(view_direction);
  const double cos2 = heading_unit.squaredNorm() > 0.0 ? std::min(1.0, c * c) : 0.5;
  return params.surface_to_centre_front_m * cos2 + params.surface_to_centre_side_m * (1.0 - cos2);
}

Vec3 position_with_heading(const PersonDetection& d, const LocalizerParams& params,
                           const Vec2& heading_unit) {
  if (params.head_mode || d.view_direction.squaredNorm() == 0.0) return d.position_m;
  Vec3 p = d.position_m;
  p.head<2>() += (surface_to_centre_m(params, d.view_direction, heading_unit) - d.centre_offset_m) *
                 d.view_direction;
  return p;
}

MaskImage dilate_union(int width, int height, const std::vector<const MaskImage*>& masks,
                       int kernel_px, int iterations) {
  MaskImage out(width, height, 0);
  for (const MaskImage* m : masks)
    for (size_t i = 0; i < out.data.size(); ++i) out.data[i] |= (m->data[i] != 0) ? 255 : 0;
  if (iterations > 0 && kernel_px > 1) {
    cv::Mat view(height, width, CV_8UC1, out.data.data());
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {kernel_px, kernel_px});
    cv::dilate(view, view, kernel, {-1, -1}, iterations, cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  return out;
}

DepthImage remove_people(const RgbdFrame& frame, const std::vector<PersonMask>& masks,
                         const LocalizerParams& params) {
  params.validate();
  validate(frame);
  check_masks(frame, masks);
  std::vector<const MaskImage*> kept;
  for (const PersonMask& m : masks)
    if (m.score >= params.score_threshold) kept.push_back(&m.mask);
  DepthImage depth = frame.depth_m;
  if (kept.empty()) return depth;
  const MaskImage people = dilate_union(frame.intrinsics.width, frame.intrinsics.height, kept,
                                        params.dilation_kernel_px, params.dilation_iterations);
  for (size_t i = 0; i < depth.data.size(); ++i)
    if (people.data[i]) depth.data[i] = NAN;
  return depth;
}

}  // namespace rhap::perception
