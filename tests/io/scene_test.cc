#include "rhap/io/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rhap/core/error.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/scenario.h"
#include "rhap/io/yaml_util.h"
#include "support/error_text.h"

namespace rhap::io {
namespace {

const std::string kExamples = std::string(RHAP_SOURCE_DIR) + "/examples/scenes/";

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "rhap_scene_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(Scene, Point2dBoxesAsDefined) {
  const Scene s = read_scene(kExamples + "point2d_boxes.yaml");
  EXPECT_EQ(s.dimensions, 2);
  EXPECT_EQ(s.boxes.size(), 3u);
  ASSERT_TRUE(s.start && s.goal && s.total_time_s);
  EXPECT_EQ(*s.total_time_s, 10.0);
  const grid::OccupancyGrid2 occ = rasterise2(s);
  EXPECT_EQ(occ.size(), Vec2i(100, 100));
  // Cell (c, r) is at (0.05 c, 0.05 r): box 1 covers c 24..40, r 16..32 -> 17 x 17 cells.
  EXPECT_EQ(occ.at(Vec2i(24, 16)), 1);
  EXPECT_EQ(occ.at(Vec2i(40, 32)), 1);
  EXPECT_EQ(occ.at(Vec2i(23, 16)), 0);
  EXPECT_EQ(occ.at(Vec2i(41, 32)), 0);
  EXPECT_EQ(grid::count_occupied(occ), 3 * 17 * 17);  // the boxes do not overlap
}

TEST(Scene, HsrTableReachAsDefined) {
  const Scene s = read_scene(kExamples + "hsr_table_reach.yaml");
  EXPECT_EQ(s.geometry.size, Vec3i(256, 256, 32));
  EXPECT_EQ(s.robot, "hsr");
  const grid::OccupancyGrid3 occ = rasterise3(s);
  const auto& g = occ.geometry();
  EXPECT_EQ(occ.at(g.index_of(Vec3(2.0, 0.0, 0.5))), 1);  // table
  EXPECT_EQ(occ.at(g.index_of(Vec3(2.0, 0.0, 0.8))), 0);  // above it
  EXPECT_EQ(occ.at(g.index_of(Vec3(3.6, 0.0, 1.5))), 1);  // wall, full height
  EXPECT_EQ(occ.at(g.index_of(Vec3(0.0, 0.0, 0.0))), 0);  // no floor
  EXPECT_EQ(occ.at(g.index_of(Vec3(5.0, 5.0, 0.5))), 0);  // outside the arena
}

TEST(Scene, RejectsUnknownKeysAndBadValues) {
  const auto expect_error = [](const std::string& text, const std::string& needle) {
    const std::string p = write_temp("bad.yaml", text);
    try {
      read_scene(p);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  const std::string ok = "dimensions: 2\nsize: [10, 10]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n";
  expect_error(ok + "colour: red\n", "colour");
  expect_error(ok + "? [a, b]\n: 1\n", "plain names");  // a complex key (was an internal error)
  expect_error(ok + "&again dimensions: 3\n", "dimensions: appears twice");  // silently one of two
  expect_error(ok + "boxes:\n  - {min: [0, 0], max: [1]}\n", "boxes[0].max");
  expect_error(ok + "boxes:\n  - {min: [2, 0], max: [1, 1]}\n", "boxes[0]");
  expect_error(ok + "boxes:\n  - {min: [0, 0], max: [1, 1], height: 2}\n", "height");
  expect_error(ok + "walls:\n  - {from: [0, 0], to: [1, x]}\n", "walls[0].to");
  expect_error("dimensions: 4\nsize: [1]\n", "dimensions");
  expect_error("dimensions: 2\nsize: [10, 0]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n", "size");
  expect_error("dimensions: 2\nsize: [10, 10]\nvoxel_size_m: -1\norigin_m: [0, 0]\n", "voxel");
  expect_error("dimensions: 2\nsize: [10, 10]\norigin_m: [0, 0]\n", "voxel_size_m");
  expect_error(ok + "states: 1\n", "states");
  // A voxel count that wraps in 64 bits is refused, not allocated as an empty grid.
  expect_error(
      "dimensions: 2\nsize: [4294967296, 4294967296]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n"
      "boxes:\n  - {min: [0, 0], max: [1, 1]}\n",
      "voxels");
  expect_error(
      "dimensions: 3\nsize: [2097152, 2097152, 4194304]\nvoxel_size_m: 0.1\norigin_m: [0, 0, 0]\n",
      "voxels");
  expect_error("dimensions: [2\n", "malformed");
  EXPECT_THROW(read_scene("/no/such/scene.yaml"), Error);
}

TEST(Scene, WallsAndExtrudedRosMap) {
  const std::string p = write_temp(
      "walls.yaml",
      "dimensions: 3\nsize: [40, 40, 10]\nvoxel_size_m: 0.1\norigin_m: [0, 0, 0.05]\n"
      "walls:\n  - {from: [0.5, 0.5], to: [3.5, 3.5], thickness_m: 0.2, height_m: 0.5}\n");
  const grid::OccupancyGrid3 occ = rasterise3(read_scene(p));
  const auto& g = occ.geometry();
  EXPECT_EQ(occ.at(g.index_of(Vec3(2.0, 2.0, 0.25))), 1);
  EXPECT_EQ(occ.at(g.index_of(Vec3(2.0, 2.0, 0.75))), 0);
  EXPECT_EQ(occ.at(g.index_of(Vec3(2.0, 2.3, 0.25))), 0);
}

// Found by fuzzing: a scene file name longer than the system allows was an internal error
// (std::filesystem's exception, exit 1), not a message naming the key.
TEST(Scenario, ASceneNameTooLongIsNamed) {
  const std::string name(300, 'x');
  const std::string p = write_temp("long_scene.yaml", "scene: " + name + ".yaml\n");
  EXPECT_ERROR_HAS(read_scenario(p), "long_scene.yaml: scene: file ");
  EXPECT_ERROR_HAS(YamlReader::load_file(name + ".yaml"), "cannot be looked up");
}

// Found by fuzzing: `scene: !tag` (an empty name, so the scenario's folder) made yaml-cpp read a
// folder, an internal error (std::ios_base::failure, exit 1).
TEST(Scenario, ASceneThatIsAFolderIsNamed) {
  const std::string p = write_temp("folder_scene.yaml", "scene: !scene.yaml\n");
  EXPECT_ERROR_HAS(read_scenario(p), "is a folder, not a YAML file");
}

}  // namespace
}  // namespace rhap::io
