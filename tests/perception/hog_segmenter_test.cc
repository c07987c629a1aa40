// The hog back-end: OpenCV's default people detector on darknet's sample photo (when Debian's
// darknet package is installed), depth-gated masks, parameter checks.
#include "rhap/perception/hog_segmenter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "rhap/core/error.h"
#include "rhap/perception/depth_gate.h"
#include "support/image_file.h"

namespace rhap::perception {
namespace {

namespace fs = std::filesystem;

const char* const kPersonPhoto = "/usr/share/darknet/data/person.jpg";  // Debian package darknet
const PixelBox kPhotoPerson{188, 100, 86, 274};  // the standing person, boxed by hand

RgbdFrame frame_from(const RgbImage& rgb, float depth_m) {
  RgbdFrame f;
  f.rgb = rgb;
  f.depth_m = DepthImage(rgb.width, rgb.height, depth_m);
  f.intrinsics.width = rgb.width, f.intrinsics.height = rgb.height;
  f.intrinsics.cx = rgb.width / 2.0, f.intrinsics.cy = rgb.height / 2.0;
  return f;
}

// Fraction of `inner` covered by `outer`.
double covered(const PixelBox& inner, const PixelBox& outer) {
  const PixelBox c = clip_box(inner, outer.u0 + outer.width, outer.v0 + outer.height);
  const PixelBox d{std::max(c.u0, outer.u0), std::max(c.v0, outer.v0),
                   c.u0 + c.width - std::max(c.u0, outer.u0),
                   c.v0 + c.height - std::max(c.v0, outer.v0)};
  return static_cast<double>(d.area()) / inner.area();
}

TEST(HogSegmenter, FindsThePersonInTheDarknetPhotoAndGatesTheBoxByDepth) {
  if (!fs::exists(kPersonPhoto)) GTEST_SKIP() << kPersonPhoto << " missing (apt install darknet)";
  HogSegmenter seg;
  RgbdFrame f = frame_from(read_rgb_image(kPersonPhoto), 9.0f);
  // The person's column band at 3 m, the rest of the scene at 9 m.
  for (int v = 0; v < f.depth_m.height; ++v)
    for (int u = kPhotoPerson.u0; u < kPhotoPerson.u0 + kPhotoPerson.width; ++u)
      f.depth_m.at(u, v) = 3.0f;
  const auto people = seg.segment(f);
  ASSERT_GE(people.size(), 1u);
  // The best detection covers the person; its mask keeps only the 3 m band.
  const PersonMask& best = people[0];
  EXPECT_GT(covered(kPhotoPerson, best.box), 0.8);
  EXPECT_LT(best.box.area(), 4 * kPhotoPerson.area());
  EXPECT_GE(best.score, seg.default_score_threshold());
  const PixelBox m = mask_bounding_box(best.mask);
  EXPECT_GE(m.u0, kPhotoPerson.u0);
  EXPECT_LE(m.u0 + m.width, kPhotoPerson.u0 + kPhotoPerson.width);
}

TEST(HogSegmenter, NoPeopleInAFlatImageOrATinyOne) {
  HogSegmenter seg;
  EXPECT_TRUE(seg.segment(frame_from(RgbImage(640, 480, 128), 3.0f)).empty());
  EXPECT_TRUE(seg.segment(frame_from(RgbImage(40, 30, 128), 3.0f)).empty());  // < one window
  EXPECT_EQ(seg.name(), "hog");
  RgbdFrame bad = frame_from(RgbImage(64, 128, 128), 3.0f);
  bad.depth_m = DepthImage(10, 10, 3.0f);
  EXPECT_THROW(seg.segment(bad), Error);
}

TEST(HogSegmenter, ParamsAreChecked) {
  HogSegmenterParams p;
  p.window_stride_px = 12;
  EXPECT_THROW(HogSegmenter{p}, Error);
  p = {};
  p.pyramid_scale = 1.0;
  EXPECT_THROW(HogSegmenter{p}, Error);
  p = {};
  p.score_threshold = 1.0;
  EXPECT_THROW(HogSegmenter{p}, Error);
  EXPECT_NE(make_hog_segmenter(), nullptr);
}

}  // namespace
}  // namespace rhap::perception
