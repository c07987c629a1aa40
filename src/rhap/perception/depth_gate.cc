#include "rhap/perception/depth_gate.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include "rhap/core/error.h"

namespace rhap::perception {
namespace {

bool valid_depth(float z) { return std::isfinite(z) && z > 0.0f; }

}  // namespace

void DepthGateParams::validate(const std::string& where) const {
  check_positive(band_m, where, "band_m");
  check(core_fraction > 0.0 && core_fraction <= 1.0, where,
        "core_fraction = " + format_number(core_fraction) + " must be in (0, 1]");
  check(min_core_pixels >= 1, where,
        "min_core_pixels = " + std::to_string(min_core_pixels) + " must be >= 1");
}

PixelBox clip_box(const PixelBox& box, int width, int height) {
  const int u0 = std::max(box.u0, 0), v0 = std::max(box.v0, 0);
  const int u1 = std::min(box.u0 + box.width, width), v1 = std::min(box.v0 + box.height, height);
  if (u1 <= u0 || v1 <= v0) return {};
  return {u0, v0, u1 - u0, v1 - v0};
}

PixelBox core_box(const PixelBox& box, double core_fraction) {
  if (box.empty()) return {};
  const int w = std::max(1, static_cast<int>(std::lround(box.width * core_fraction)));
  const int h = std::max(1, static_cast<int>(std::lround(box.height * core_fraction)));
  return {box.u0 + (box.width - w) / 2, box.v0 + (box.height - h) / 2, w, h};
}

std::optional<double> median_depth_m(const DepthImage& depth_m, const PixelBox& box,
                                     const MaskImage* within, int min_pixels) {
  assert(!within || within->same_size(depth_m.width, depth_m.height));
  const PixelBox b = clip_box(box, depth_m.width, depth_m.height);
  std::vector<float> z;
  z.reserve(static_cast<size_t>(b.area()));
  for (int v = b.v0; v < b.v0 + b.height; ++v) {
    for (int u = b.u0; u < b.u0 + b.width; ++u) {
      if (within && within->at(u, v) == 0) continue;
      if (valid_depth(depth_m.at(u, v))) z.push_back(depth_m.at(u, v));
    }
  }
  if (z.empty() || static_cast<int>(z.size()) < min_pixels) return std::nullopt;
  const size_t mid = z.size() / 2;
  std::nth_element(z.begin(), z.begin() + mid, z.end());
  if (z.size() % 2 == 1) return z[mid];
  const float upper = z[mid];
  const float lower = *std::max_element(z.begin(), z.begin() + mid);
  return 0.5 * (static_cast<double>(lower) + upper);
}

MaskImage depth_gated_mask(const DepthImage& depth_m, const PixelBox& box, double reference_depth_m,
                           double band_m, const MaskImage* within) {
  assert(!within || within->same_size(depth_m.width, depth_m.height));
  MaskImage mask(depth_m.width, depth_m.height, 0);
  const PixelBox b = clip_box(box, depth_m.width, depth_m.height);
  for (int v = b.v0; v < b.v0 + b.height; ++v) {
    for (int u = b.u0; u < b.u0 + b.width; ++u) {
      if (within && within->at(u, v) == 0) continue;
      const float z = depth_m.at(u, v);
      if (valid_depth(z) && std::abs(z - reference_depth_m) <= band_m) mask.at(u, v) = 255;
    }
  }
  return mask;
}

std::optional<MaskImage> gate_box_by_depth(const DepthImage& depth_m, const PixelBox& box,
                                           const DepthGateParams& params, const MaskImage* within) {
  const PixelBox core =
      core_box(clip_box(box, depth_m.width, depth_m.height), params.core_fraction);
  std::optional<double> z =
      within ? median_depth_m(depth_m, core, within, params.min_core_pixels) : std::nullopt;
  if (!z) z = median_depth_m(depth_m, core, nullptr, params.min_core_pixels);
  if (!z) return std::nullopt;
  return depth_gated_mask(depth_m, box, *z, params.band_m, within);
}

PixelBox mask_bounding_box(const MaskImage& mask) {
  int u0 = mask.width, v0 = mask.height, u1 = -1, v1 = -1;
  for (int v = 0; v < mask.height; ++v) {
    for (int u = 0; u < mask.width; ++u) {
      if (mask.at(u, v) == 0) continue;
      u0 = std::min(u0, u), u1 = std::max(u1, u);
      v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  }
  if (u1 < 0) return {};
  return {u0, v0, u1 - u0 + 1, v1 - v0 + 1};
}

}  // namespace rhap::perception
