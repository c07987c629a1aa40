#include "rhap/io/prediction_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rhap/core/error.h"
#include "rhap/io/ros_map.h"
#include "support/temp_dir.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;

class PredictionMapTest : public test::TempDirTest {
 protected:
  // A 40×30 image with an obstacle block at rows 10–12, columns 20–22 (value `v`).
  std::string image(uint16_t v = 255) const {
    GrayImage img;
    img.width = 40;
    img.height = 30;
    img.samples.assign(40 * 30, 0);
    for (int r = 10; r <= 12; ++r)
      for (int c = 20; c <= 22; ++c) img.samples[r * 40 + c] = v;
    const std::string p = path("map.pgm");
    write_pgm(p, img);
    return p;
  }
  // H maps [row, column, 1] to (0.1·column, 0.1·row).
  std::string homography() const {
    const std::string p = path("H.txt");
    std::ofstream(p) << "0 0.1 0\n0.1 0 0\n0 0 1\n";
    return p;
  }
};

TEST_F(PredictionMapTest, ImageAndHomographyGiveAWorldFrameField) {
  const PredictionMap m = load_prediction_map(image(), homography());
  EXPECT_EQ(m.obstacle_points_m.size(), 9u);
  EXPECT_LT(m.field->distance(Vec2(2.1, 1.1)), 0.0);
  EXPECT_NEAR(m.field->distance(Vec2(2.1, 3.0)), 3.0 - 1.2, 0.08);
  // Outside the map nothing is assumed: the distance keeps growing.
  EXPECT_GT(m.field->distance(Vec2(2.1, 30.0)), m.field->distance(Vec2(2.1, 6.0)));
  EXPECT_EQ(m.field->outside(), distance::Outside::kFree);
}

TEST_F(PredictionMapTest, ColumnFirstAndCoverBox) {
  ImageMapOptions o;
  o.column_first = true;  // now (0.1·row, 0.1·column)
  o.cover_min_m = Vec2(-5, -5);
  o.cover_max_m = Vec2(8, 8);
  const PredictionMap m = load_prediction_map(image(), homography(), o);
  EXPECT_LT(m.field->distance(Vec2(1.1, 2.1)), 0.0);
  const auto& g = m.occupancy.geometry();
  EXPECT_LE(g.min_corner_m().x(), -5 - o.margin_m + 1e-9);
  EXPECT_GE(g.max_corner_m().y(), 8 + o.margin_m - 1e-9);
}

TEST_F(PredictionMapTest, BadInputNamesTheProblem) {
  EXPECT_THROW(load_prediction_map(image(0), homography()), Error);  // no obstacle pixels
  ImageMapOptions huge;
  huge.cover_min_m = Vec2(-1e6, -1e6);
  huge.cover_max_m = Vec2(1e6, 1e6);
  try {
    load_prediction_map(image(), homography(), huge);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("homography"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_prediction_map(path("missing.png"), homography()), Error);
  EXPECT_THROW(load_prediction_map(image(), path("missing.txt")), Error);
}

TEST_F(PredictionMapTest, RosMapYaml) {
  GrayImage img;
  img.width = 10;
  img.height = 10;
  img.samples.assign(100, 254);
  img.samples[5 * 10 + 5] = 0;  // occupied
  write_pgm(path("room.pgm"), img);
  std::ofstream(path("room.yaml")) << "image: room.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  const PredictionMap m = load_prediction_map(path("room.yaml"));
  // Row 5 from the top is y index 4: the cell centred at (0.55, 0.45).
  EXPECT_LT(m.field->distance(Vec2(0.55, 0.45)), 0.0);
  EXPECT_GT(m.field->distance(Vec2(0.15, 0.85)), 0.3);
}

}  // namespace
}  // namespace rhap::io
