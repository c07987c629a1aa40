// Recorded RGB-D sequences: a written log reads back as the frames it was made of (depth to the
// millimetre), and broken logs are refused naming the file and line.
#include "rhap/io/rgbd_sequence.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rhap/core/error.h"

namespace rhap::io {
namespace {

perception::RgbdFrame small_frame(double t_s) {
  perception::RgbdFrame f;
  f.intrinsics.width = 8;
  f.intrinsics.height = 6;
  f.intrinsics.fx = f.intrinsics.fy = 5.0;
  f.intrinsics.cx = 4.0;
  f.intrinsics.cy = 3.0;
  f.rgb_stamp_s = f.depth_stamp_s = t_s;
  f.rgb = perception::RgbImage(8, 6);
  f.depth_m = perception::DepthImage(8, 6);
  f.truth_instances = perception::LabelImage(8, 6);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u) {
      for (int c = 0; c < 3; ++c) f.rgb.at(u, v, c) = static_cast<uint8_t>(10 * u + 3 * v + c);
      f.depth_m.at(u, v) = u == 0 ? NAN : static_cast<float>(0.5 + 0.1234 * u + 0.01 * v);
      f.truth_instances.at(u, v) = static_cast<uint16_t>(u > 4 ? 3 : 0);
    }
  f.map_T_camera = perception::camera_pose_looking(Vec3(1.0, 2.0, 1.2), 0.3, 0.2);
  return f;
}

std::string fresh_folder(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/rhap_rgbd_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(RgbdSequence, ReadsBackWhatWasWritten) {
  const std::string dir = fresh_folder("roundtrip");
  RgbdSequenceWriter w(dir);
  const VecX q = (VecX(3) << 1.0, -2.0, 0.5).finished();
  w.add(small_frame(0.0), q);
  w.add(small_frame(0.1), q);
  EXPECT_EQ(w.frames(), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/frames.csv"));  // it appears on close()
  w.close();
  const RgbdSequenceReader r(dir);
  ASSERT_EQ(r.size(), 2);
  EXPECT_DOUBLE_EQ(r.time_s(1), 0.1);
  const RgbdRecord rec = r.read(1);
  const perception::RgbdFrame want = small_frame(0.1);
  EXPECT_EQ(rec.frame.rgb.data, want.rgb.data);
  EXPECT_EQ(rec.frame.truth_instances.data, want.truth_instances.data);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u) {
      if (u == 0) {
        EXPECT_TRUE(std::isnan(rec.frame.depth_m.at(u, v)));
      } else {
        EXPECT_NEAR(rec.frame.depth_m.at(u, v), want.depth_m.at(u, v), 0.5e-3 + 1e-6);
      }
    }
  EXPECT_TRUE(rec.frame.map_T_camera->isApprox(*want.map_T_camera, 1e-12));
  EXPECT_DOUBLE_EQ(rec.frame.intrinsics.fx, 5.0);
  EXPECT_EQ(rec.frame.intrinsics.width, 8);
  EXPECT_EQ(rec.robot_q, q);
}

void write_index(const std::string& dir, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/frames.csv") << text;
}

void expect_error(const std::string& dir, const std::string& fragment) {
  try {
    const RgbdSequenceReader r(dir);
    r.read(0);
    FAIL() << "no error for " << fragment;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RgbdSequence, RefusesBrokenLogsNamingWhere) {
  const std::string head = "t_s,rgb,depth,labels,fx,fy,cx,cy,x_m,y_m,z_m,qw,qx,qy,qz,robot_q\n";
  const std::string ok_row = "0,a.png,b.png,,5,5,4,3,0,0,1,1,0,0,0,\n";
  expect_error(fresh_folder("missing"), "cannot open");
  std::string d = fresh_folder("header");
  write_index(d, "t,rgb\n" + ok_row);
  expect_error(d, "the header must be");
  d = fresh_folder("columns");
  write_index(d, head + "0,a.png,b.png\n");
  expect_error(d, "line 2: has 3 columns");
  d = fresh_folder("quaternion");
  write_index(d, head + "0,a.png,b.png,,5,5,4,3,0,0,1,2,0,0,0,\n");
  expect_error(d, "unit norm");
  d = fresh_folder("times");
  write_index(d, head + ok_row + ok_row);
  expect_error(d, "line 3: t_s = 0 must be after");
  d = fresh_folder("number");
  write_index(d, head + "0,a.png,b.png,,5,five,4,3,0,0,1,1,0,0,0,\n");
  expect_error(d, "fy = 'five'");
  d = fresh_folder("image");
  write_index(d, head + ok_row);
  expect_error(d, "a.png: no such file");
  expect_error(fresh_folder("empty_rows"), "cannot open");
}

}  // namespace
}  // namespace rhap::io
