// Person localisation from masks and depth, and removal of people from the depth image.
// Oracles: a flat "person" at a known depth seen by a known camera; brute-force dilation.
#include <gtest/gtest.h>

#include <cmath>

#include "rhap/core/error.h"
#include "rhap/perception/person_localizer.h"
#include "rhap/perception/truth_segmenter.h"
#include "support/error_text.h"

namespace rhap::perception {
namespace {

// A camera 1 m above the origin looking along +x; everything at depth 6 m except a rectangle of
// columns [u0, u1) × rows [v0, v1) at depth z (the "person", label 1).
RgbdFrame person_frame(int u0, int u1, int v0, int v1, float z) {
  RgbdFrame f;
  f.intrinsics = xtion_640x480();
  const int W = f.intrinsics.width, H = f.intrinsics.height;
  f.rgb = RgbImage(W, H, 100);
  f.depth_m = DepthImage(W, H, 6.0f);
  f.truth_instances = LabelImage(W, H, 0);
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) f.depth_m.at(u, v) = z, f.truth_instances.at(u, v) = 1;
  f.map_T_camera = camera_pose_looking(Vec3(0, 0, 1), 0.0, 0.0);
  return f;
}

TEST(PersonLocalizer, BodyPositionIsTheMedianPixelAtTheMedianDepthPlusTheSurfaceOffset) {
  const RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  const auto masks = TruthSegmenter().segment(f);
  ASSERT_EQ(masks.size(), 1u);
  EXPECT_EQ(masks[0].truth_id, 0);
  EXPECT_EQ(masks[0].box.u0, 300);
  EXPECT_EQ(masks[0].box.height, 300);
  LocalizationReport report;
  const auto d = localize_people(f, masks, {}, &report);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(report.kept, 1);
  // Median pixel centre (320, 250) → optical (0, 3·10/fy, 3) → map (3, 0, 1 − 30/fy); then
  // (o_front + o_side)/2 = 0.10 m further along +x (the heading is unknown).
  const PinholeIntrinsics K = xtion_640x480();
  EXPECT_NEAR(d[0].position_m.x(), 3.10, 1e-9);
  EXPECT_NEAR(d[0].centre_offset_m, 0.10, 1e-12);
  EXPECT_NEAR((d[0].view_direction - Vec2(1, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(d[0].position_m.y(), 3.0 * (K.cx - 320.0) / K.fx, 1e-9);
  EXPECT_NEAR(d[0].position_m.z(), 1.0 - 3.0 * (250.0 - K.cy) / K.fy, 1e-9);
  EXPECT_EQ(d[0].valid_pixels, 40 * 300);
  EXPECT_DOUBLE_EQ(d[0].median_depth_m, 3.0);
}

TEST(PersonLocalizer, AKnownHeadingSetsTheSurfaceOffsetByTheViewingAngle) {
  const RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  const LocalizerParams p;
  const PersonDetection d = localize_people(f, TruthSegmenter().segment(f), p).at(0);
  // o(α) = o_front·cos²α + o_side·sin²α, α between heading and the ray (+x).
  const auto x_with = [&](double heading_rad) {
    return position_with_heading(d, p, Vec2(std::cos(heading_rad), std::sin(heading_rad))).x();
  };
  EXPECT_NEAR(x_with(0.0), 3.0 + p.surface_to_centre_front_m, 1e-9);      // walking away
  EXPECT_NEAR(x_with(M_PI), 3.0 + p.surface_to_centre_front_m, 1e-9);     // walking towards
  EXPECT_NEAR(x_with(M_PI / 2), 3.0 + p.surface_to_centre_side_m, 1e-9);  // crossing
  EXPECT_NEAR(x_with(M_PI / 4), 3.10, 1e-9);
  EXPECT_NEAR(x_with(M_PI / 6), 3.0 + 0.75 * 0.07 + 0.25 * 0.13, 1e-9);
  // Only the offset along the ray changes.
  const Vec3 side = position_with_heading(d, p, Vec2(0, 1));
  EXPECT_DOUBLE_EQ(side.y(), d.position_m.y());
  EXPECT_DOUBLE_EQ(side.z(), d.position_m.z());
  // A zero heading is unknown: the position as localised.
  EXPECT_NEAR((position_with_heading(d, p, Vec2::Zero()) - d.position_m).norm(), 0.0, 1e-12);
  // Head mode: no body offset to change.
  LocalizerParams head = p;
  head.head_mode = true;
  const PersonDetection h = localize_people(f, TruthSegmenter().segment(f), head).at(0);
  EXPECT_EQ(position_with_heading(h, head, Vec2(0, 1)), h.position_m);
  LocalizerParams bad = p;
  bad.surface_to_centre_side_m = -0.1;
  EXPECT_ERROR_HAS(bad.validate(), "surface_to_centre_side_m");
}

TEST(PersonLocalizer, HeadModeUsesTheTopTenPercentAndTheOffsetAlongTheRay) {
  const RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  LocalizerParams p;
  p.head_mode = true;
  const auto d = localize_people(f, TruthSegmenter().segment(f), p);
  ASSERT_EQ(d.size(), 1u);
  // Top 10 % of 300 rows = rows 100..129, median row centre 115 → v = 115.
  const PinholeIntrinsics K = xtion_640x480();
  const Vec3 surface(3.0, 0.0, 1.0 - 3.0 * (115.0 - K.cy) / K.fy);
  const Vec3 ray = (surface - Vec3(0, 0, 1)).normalized();
  const Vec3 expected = surface + 0.125 * ray;
  EXPECT_NEAR((d[0].position_m - expected).norm(), 0.0, 1e-9);
}

TEST(PersonLocalizer, IgnoresNanAndZeroDepthAndDropsMasksWithoutDepthOrScore) {
  RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  // Half the person without a return (NaN and 0): the estimate uses the rest.
  for (int v = 100; v < 400; ++v)
    for (int u = 300; u < 320; ++u) f.depth_m.at(u, v) = (u % 2) ? NAN : 0.0f;
  auto masks = TruthSegmenter().segment(f);
  auto d = localize_people(f, masks);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].valid_pixels, 20 * 300);
  EXPECT_DOUBLE_EQ(d[0].median_depth_m, 3.0);
  // No valid depth at all: no detection, counted.
  for (float& z : f.depth_m.data) z = NAN;
  LocalizationReport report;
  d = localize_people(f, masks, {}, &report);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(report.without_depth, 1);
  // Below the score threshold: not kept, counted.
  f = person_frame(300, 340, 100, 400, 3.0f);
  masks = TruthSegmenter().segment(f);
  masks[0].score = 0.5;
  d = localize_people(f, masks, {}, &report);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(report.below_threshold, 1);
}

TEST(PersonLocalizer, RejectsFramesWithoutPoseAndMasksOfTheWrongSize) {
  RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  auto masks = TruthSegmenter().segment(f);
  RgbdFrame no_pose = f;
  no_pose.map_T_camera.reset();
  EXPECT_THROW(localize_people(no_pose, masks), Error);
  masks[0].mask = MaskImage(320, 240, 255);
  EXPECT_THROW(localize_people(f, masks), Error);
  EXPECT_THROW(remove_people(f, masks), Error);
  RgbdFrame real = f;
  real.truth_instances = {};
  EXPECT_THROW(TruthSegmenter().segment(real), Error);
  LocalizerParams p;
  p.dilation_kernel_px = 4;
  EXPECT_THROW(p.validate(), Error);
}

TEST(PersonLocalizer, RemovePeopleBlanksTheDilatedMaskOnly) {
  const RgbdFrame f = person_frame(300, 340, 100, 400, 3.0f);
  const auto masks = TruthSegmenter().segment(f);
  const DepthImage d = remove_people(f, masks);
  // 4 iterations of a 5×5 square = a 17×17 square: 8 pixels beyond the mask on every side.
  for (int v = 0; v < f.depth_m.height; ++v)
    for (int u = 0; u < f.depth_m.width; ++u) {
      const bool inside = u >= 300 - 8 && u < 340 + 8 && v >= 100 - 8 && v < 400 + 8;
      ASSERT_EQ(std::isnan(d.at(u, v)), inside) << u << ", " << v;
    }
  // A mask below the threshold is not removed.
  auto low = masks;
  low[0].score = 0.1;
  EXPECT_EQ(valid_depth_pixels(remove_people(f, low)), f.depth_m.pixels());
}

TEST(PersonLocalizer, DilationEqualsABruteForceSquareMaxFilter) {
  MaskImage a(40, 30, 0), b(40, 30, 0);
  a.at(3, 4) = 1, a.at(20, 15) = 9, b.at(39, 29) = 255, b.at(10, 0) = 1;
  const MaskImage out = dilate_union(40, 30, {&a, &b}, 3, 2);  // a 5×5 square
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      bool expect = false;
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du) {
          const int x = u + du, y = v + dv;
          if (x >= 0 && x < 40 && y >= 0 && y < 30) expect |= a.at(x, y) || b.at(x, y);
        }
      ASSERT_EQ(out.at(u, v) != 0, expect) << u << ", " << v;
    }
}

TEST(PersonLocalizer, AMaskCutByTheImageBorderIsPlacedFromItsInnerEdge) {
  // A flat person 0.44 m wide at 3 m whose right half lies beyond the image's right border.
  const PinholeIntrinsics K = xtion_640x480();
  const int half_px = static_cast<int>(std::lround(0.22 * K.fx / 3.0));
  const int centre_u = 640;  // the person's axis is at the border column
  const RgbdFrame f = person_frame(centre_u - half_px, 640, 100, 400, 3.0f);
  const auto d = localize_people(f, TruthSegmenter().segment(f));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].cut_by_border);
  // The true axis is at u = 640 → map y = −3·(640 − cx)/fx (image right is map −y).
  const double y_true = -3.0 * (centre_u - K.cx) / K.fx;
  // Without the surface offset (it runs along the slanted ray): on the true axis within 2 cm
  // (the inner edge is the 5th percentile column), at the mask's depth.
  const Vec2 surface = d[0].position_m.head<2>() - d[0].centre_offset_m * d[0].view_direction;
  EXPECT_NEAR(surface.y(), y_true, 0.02);
  EXPECT_NEAR(surface.x(), 3.0, 1e-9);
  // Never treated as cut, the median column lies a quarter body (0.11 m) inside; cut but
  // without the half-width shift, the inner edge lies half a body inside.
  LocalizerParams p;
  p.border_margin_px = -100;  // never cut
  EXPECT_THROW(localize_people(f, TruthSegmenter().segment(f), p), Error);
  p.border_margin_px = 0;
  p.body_half_width_m = 0.0;
  const auto uncorrected = localize_people(f, TruthSegmenter().segment(f), p);
  EXPECT_GT(uncorrected[0].position_m.y() - y_true, 0.09);
}

}  // namespace
}  // namespace rhap::perception
