#include "rhap/perception/depth_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

PinholeIntrinsics small_camera() {
  PinholeIntrinsics K;
  K.width = 16;
  K.height = 12;
  K.fx = K.fy = 14.0;
  K.cx = 8.0;
  K.cy = 6.0;
  return K;
}

TEST(DepthCloud, BackProjectsPixelCentresIntoTheMap) {
  const PinholeIntrinsics K = small_camera();
  const Isometry3 T = camera_pose_looking(Vec3(1.0, 2.0, 1.0), 0.3, 0.2);
  DepthImage depth(K.width, K.height, 2.0f);
  DepthCloudParams p;
  p.floor_height_m = -10.0;  // nothing is floor
  const DepthCloud c = depth_to_cloud(depth, K, T, p);
  ASSERT_EQ(c.obstacle_m.size(), static_cast<size_t>(K.width * K.height));
  EXPECT_TRUE(c.origin_m.isApprox(Vec3(1.0, 2.0, 1.0)));
  size_t i = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u, ++i) {
      const Vec3 expect = T * back_project(K, u + 0.5, v + 0.5, 2.0);
      EXPECT_LT((c.obstacle_m[i] - expect).norm(), 1e-12) << u << "," << v;
    }
  }
}

TEST(DepthCloud, EveryPixelIsCounted) {
  const PinholeIntrinsics K = small_camera();
  // Level camera at 1 m height looking along +x: rows below the centre look down.
  const Isometry3 T = camera_pose_looking(Vec3(0.0, 0.0, 1.0), 0.0, 0.0);
  DepthImage depth(K.width, K.height, 2.0f);
  depth.at(0, 0) = kNaN;             // masked person / no return
  depth.at(1, 0) = 0.0f;             // no return
  depth.at(2, 0) = 0.3f;             // too near
  depth.at(3, 0) = 9.0f;             // beyond max range
  depth.at(4, K.height - 1) = 2.0f;  // bottom row: at 2 m ahead the ray is ~0.8 m down → obstacle
  // A point below the floor height: bottom row looks down by atan(5.5/14) ≈ 21°; at depth 2.6 m
  // the point drops 2.6·5.5/14 ≈ 1.02 m → z ≈ −0.02 m.
  depth.at(5, K.height - 1) = 2.6f;
  DepthCloudParams p;  // 0.8–4 m, floor 0.05 m
  const DepthCloud c = depth_to_cloud(depth, K, T, p);
  const DepthCloudReport& r = c.report;
  EXPECT_EQ(r.pixels, K.width * K.height);
  EXPECT_EQ(r.no_return, 2);
  EXPECT_EQ(r.too_near, 1);
  EXPECT_EQ(r.beyond_max, 1);
  EXPECT_EQ(r.floor, 1);
  EXPECT_EQ(r.pixels, r.obstacles + r.floor + r.beyond_max + r.no_return + r.too_near);
  EXPECT_EQ(static_cast<int64_t>(c.obstacle_m.size()), r.obstacles);
  EXPECT_EQ(static_cast<int64_t>(c.clear_m.size()), r.floor + r.beyond_max);
  // The beyond-max ray is cut at max range.
  bool found_cut = false;
  for (const Vec3& q : c.clear_m) {
    if (std::abs((q - c.origin_m).norm() - p.max_range_m) < 1e-9) found_cut = true;
  }
  EXPECT_TRUE(found_cut);
  for (const Vec3& q : c.obstacle_m) EXPECT_GE(q.z(), p.floor_height_m);
}

TEST(DepthCloud, StrideVisitsEveryKthPixel) {
  const PinholeIntrinsics K = small_camera();
  DepthImage depth(K.width, K.height, 2.0f);
  DepthCloudParams p;
  p.stride_px = 3;
  const DepthCloud c = depth_to_cloud(depth, K, Isometry3::Identity(), p);
  EXPECT_EQ(c.report.pixels, ((K.width + 2) / 3) * ((K.height + 2) / 3));
}

TEST(DepthCloud, RejectsBadInput) {
  const PinholeIntrinsics K = small_camera();
  DepthImage wrong(K.width + 1, K.height, 1.0f);
  EXPECT_THROW(depth_to_cloud(wrong, K, Isometry3::Identity()), Error);
  DepthImage neg(K.width, K.height, 1.0f);
  neg.at(3, 4) = -1.0f;
  try {
    depth_to_cloud(neg, K, Isometry3::Identity());
    FAIL() << "negative depth accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(3, 4)"), std::string::npos) << e.what();
  }
  DepthImage inf(K.width, K.height, std::numeric_limits<float>::infinity());
  EXPECT_THROW(depth_to_cloud(inf, K, Isometry3::Identity()), Error);
  DepthCloudParams p;
  p.max_range_m = 0.5;  // below min range
  EXPECT_THROW(depth_to_cloud(DepthImage(K.width, K.height, 1.0f), K, Isometry3::Identity(), p),
               Error);
  p = {};
  p.stride_px = 0;
  EXPECT_THROW(p.validate(), Error);
}

}  // namespace
}  // namespace rhap::perception
