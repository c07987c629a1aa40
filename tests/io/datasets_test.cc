#include "rhap/io/datasets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rhap/core/error.h"
#include "support/data_dir.h"
#include "support/error_text.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;

const std::string kData = test::repo_data_dir();

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "rhap_datasets_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(AtlasNdjson, ReadsTracksInFirstAppearanceOrder) {
  const std::string path = write_temp("a.ndjson",
                                      "{\"track\": {\"f\": 10, \"p\": 7, \"x\": 1.0, \"y\": 2}}\n"
                                      "{\"track\": {\"f\": 10, \"p\": 3, \"x\": 5, \"y\": 6}}\n"
                                      "\n"
                                      "{\"scene\": {\"id\": 0, \"p\": 7, \"s\": 10, \"e\": 12, "
                                      "\"fps\": 2.5, \"tag\": 1}}\n"
                                      "{\"track\": {\"f\": 12, \"p\": 7, \"x\": 1.5, \"y\": 2}}\n"
                                      "{\"track\": {\"f\": 12, \"p\": 7, \"x\": 1.5, \"y\": 2}}");
  const Dataset d = read_atlas_ndjson(path, 0.2);
  EXPECT_EQ(d.name, "a");
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].id, 7);
  EXPECT_EQ(d.tracks[1].id, 3);
  ASSERT_EQ(d.tracks[0].times_s.size(), 2u);  // the identical duplicate is kept once
  EXPECT_DOUBLE_EQ(d.tracks[0].times_s[0], 2.0);
  EXPECT_DOUBLE_EQ(d.tracks[0].times_s[1], 2.4);
  EXPECT_EQ(d.tracks[0].positions_m[1], Vec2(1.5, 2.0));
}

TEST(AtlasNdjson, ErrorsNameFileAndLine) {
  const auto bad = [](const std::string& body) {
    return test::error_of([&] { read_atlas_ndjson(write_temp("bad.ndjson", body), 0.4); });
  };
  const std::string ok = "{\"track\": {\"f\": 1, \"p\": 1, \"x\": 0, \"y\": 0}}\n";
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": 0}}").find("bad.ndjson:2"),
            std::string::npos);
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": 0}}").find("\"y\""),
            std::string::npos);
  EXPECT_NE(
      bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": \"a\", \"y\": 0}}").find("not a number"),
      std::string::npos);
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": NaN, \"y\": 0}}").find("JSON"),
            std::string::npos);
  EXPECT_NE(bad(ok + "{\"robot\": {}}").find("unknown record type"), std::string::npos);
  // A number beyond double's range is bad input (it was an internal error, exit 1).
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": 1e999, \"y\": 0}}")
                .find("bad.ndjson:2: not valid JSON"),
            std::string::npos);
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 1, \"p\": 1, \"x\": 1, \"y\": 0}}").find("different"),
            std::string::npos);
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 0, \"p\": 1, \"x\": 1, \"y\": 0}}").find("back in time"),
            std::string::npos);
  EXPECT_NE(
      bad(ok + "{\"track\": {\"f\": 2, \"p\": 1.5, \"x\": 1, \"y\": 0}}").find("not an integer"),
      std::string::npos);
  EXPECT_NE(bad(ok + "{\"track\": {\"f\": 2, \"p\": 1, \"x\": 1, \"y\": 0, "
                     "\"prediction_number\": 0}}")
                .find("prediction file"),
            std::string::npos);
  EXPECT_ERROR_HAS(read_atlas_ndjson("/nonexistent/x.ndjson", 0.4), "not found");
  EXPECT_ERROR_HAS(read_atlas_ndjson(write_temp("ok.ndjson", ok), 0.0), "frame_period_s");
}

TEST(EthTxt, ReadsTabsAndSpaces) {
  const std::string path =
      write_temp("eth.txt", "780\t1.0\t8.46\t3.59\n790 1.0   9.57 3.79\r\n790\t2.0\t1\t2\n");
  const Dataset d = read_eth_txt(path, 0.04);
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].id, 1);
  EXPECT_NEAR(d.tracks[0].times_s[1], 31.6, 1e-12);
  EXPECT_EQ(d.tracks[0].positions_m[1], Vec2(9.57, 3.79));
}

TEST(EthTxt, Errors) {
  EXPECT_ERROR_HAS(read_eth_txt(write_temp("e1.txt", "1 1 2 3\n2 1 2\n"), 0.4),
                   "e1.txt:2: expected 4 columns");
  EXPECT_ERROR_HAS(read_eth_txt(write_temp("e2.txt", "1 1 2 3\n2 1 nan 3\n"), 0.4),
                   "e2.txt:2: field 'x' is not finite");
  EXPECT_ERROR_HAS(read_eth_txt(write_temp("e3.txt", "1 1 2 3\n2 1 2x 3\n"), 0.4),
                   "e3.txt:2: field 'x' is not a number");
}

TEST(CsvTracks, ReadsArbitraryTimestamps) {
  const std::string path =
      write_temp("t.csv", "t_s,id,x_m,y_m\n0.0,1,0,0\n0.13,1,0.1,0\n0.05,2,3,3\n0.31,1,0.3,0\n");
  const Dataset d = read_csv_tracks(path);
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.frame_period_s, 0.0);
  ASSERT_EQ(d.tracks[0].times_s.size(), 3u);
  EXPECT_DOUBLE_EQ(d.tracks[0].times_s[2], 0.31);
}

TEST(CsvTracks, Errors) {
  EXPECT_ERROR_HAS(read_csv_tracks(write_temp("h.csv", "t,id,x,y\n0,1,0,0\n")),
                   "h.csv:1: expected the header");
  EXPECT_ERROR_HAS(read_csv_tracks(write_temp("c.csv", "t_s,id,x_m,y_m\n0,1,0\n")),
                   "c.csv:2: expected 4 comma-separated columns");
  EXPECT_ERROR_HAS(read_csv_tracks(write_temp("c2.csv", "t_s,id,x_m,y_m\n0,1,0,0\n0,1,1,0\n")),
                   "c2.csv:3: person 1 at t=0");
  EXPECT_ERROR_HAS(read_csv_tracks(write_temp("c3.csv", "t_s,id,x_m,y_m\n1,1,0,0\n0.5,1,1,0\n")),
                   "c3.csv:3: person 1 goes back in time");
  EXPECT_ERROR_HAS(read_csv_tracks(write_temp("c4.csv", "")), "empty CSV");
}

TEST(SideFiles, PointsObstaclesHomography) {
  const auto pts = read_points(write_temp("p.txt", "# goals\n14 14\n  -2.0e1   5.5\n"));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1], Vec2(-20.0, 5.5));
  const auto obs = read_point_obstacles(write_temp("o.txt", "10 11.5 1\n8 8 0.5"));
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[1].centre_m, Vec2(8, 8));
  EXPECT_EQ(obs[1].radius_m, 0.5);
  EXPECT_ERROR_HAS(read_point_obstacles(write_temp("o2.txt", "1 2 0\n")), "o2.txt:1: radius");
  EXPECT_ERROR_HAS(read_points(write_temp("p2.txt", "1 2 3\n")), "p2.txt:1: expected 2 numbers");
  const Eigen::Matrix3d H = read_homography(write_temp("h.txt", "2 0 1\n0 2 0\n0 0 1\n"));
  EXPECT_EQ(apply_homography(H, Vec2(1, 1)), Vec2(3, 2));
  EXPECT_ERROR_HAS(read_homography(write_temp("h2.txt", "1 0 0\n0 1 0\n")), "3 rows");
  EXPECT_ERROR_HAS(read_homography(write_temp("h3.txt", "1 0 0\n1 0 0\n0 0 1\n")), "singular");
}

// The ATLAS synthetic scenes' obstacles and destinations and the benchmark's configs (data/).
TEST(AtlasData, SyntheticObstaclesAndConfigs) {
  const auto obstacles =
      read_point_obstacles(kData + "/atlas_synthetic/test_point_obstacles_obstacles.txt");
  EXPECT_EQ(obstacles.size(), 4u);
  EXPECT_EQ(read_points(kData + "/atlas_synthetic/test_point_obstacles_destinations.txt").size(),
            3u);
  for (const char* name : {"atc", "eth", "hotel", "simulated_chasing", "test_traj", "thor1"}) {
    const AtlasDatasetConfig c =
        read_atlas_dataset_config(kData + "/atlas_cfg/dataset_config_" + name + ".yaml");
    EXPECT_GT(c.frequency_hz, 0.0) << name;
  }
  const AtlasDatasetConfig eth =
      read_atlas_dataset_config(kData + "/atlas_cfg/dataset_config_eth.yaml");
  EXPECT_EQ(eth.name, "eth");
  EXPECT_NEAR(eth.step_s(), 0.4, 1e-12);
  const AtlasDatasetConfig thor =
      read_atlas_dataset_config(kData + "/atlas_cfg/dataset_config_thor1.yaml");
  EXPECT_NEAR(thor.step_s(), 0.4, 1e-12);  // 100 Hz downsampled by 40
  EXPECT_TRUE(atlas_protocol(thor).downsample);
}

// ETH and Hotel (ATLAS ndjson copies) and the Social-GAN ETH file: not in the repository.
TEST(RealData, EthHotel) {
  const std::string dir = test::external_data_dir() + "/eth_ucy/atlas_ndjson";
  SKIP_WITHOUT_EXTERNAL_DATA("ETH/UCY (ETH and Hotel in ATLAS ndjson)", dir + "/biwi_eth.ndjson");
  const AtlasDatasetConfig cfg =
      read_atlas_dataset_config(kData + "/atlas_cfg/dataset_config_eth.yaml");
  const Dataset eth = read_atlas_ndjson(dir + "/biwi_eth.ndjson", cfg.frame_period_s());
  EXPECT_EQ(eth.tracks.size(), 360u);
  size_t rows = 0;
  for (const auto& t : eth.tracks) rows += t.times_s.size();
  EXPECT_EQ(rows, 8816u);
  const Dataset hotel = read_atlas_ndjson(dir + "/biwi_hotel.ndjson", 0.04);
  EXPECT_EQ(hotel.tracks.size(), 302u);
  EXPECT_EQ(read_points(dir + "/destinations-eth.txt").size(), 4u);
  const Eigen::Matrix3d H = read_homography(dir + "/H-eth.txt");
  EXPECT_NEAR(H(0, 0), 2.81287e-02, 1e-9);
  const std::string sgan = test::external_data_dir() + "/eth_ucy/sgan_txt/biwi_eth.txt";
  SKIP_WITHOUT_EXTERNAL_DATA("ETH/UCY (Social-GAN text files)", sgan);
  EXPECT_EQ(read_eth_txt(sgan, 0.04).tracks.size(), 360u);
}

TEST(AtlasConfig, RejectsUnknownKeys) {
  const std::string path = write_temp("cfg.yaml",
                                      "dataset:\n  name: x\n  frequency: 2.5\n  annotation "
                                      "interval: 6\n  colour: red\nbenchmark:\n  setup: {}\n");
  EXPECT_ERROR_HAS(read_atlas_dataset_config(path), "colour");
}

// Found by fuzzing: a missing section was an internal error (yaml-cpp's InvalidNode), not a
// message naming it.
TEST(AtlasConfig, AMissingSectionIsNamed) {
  const std::string dataset = "dataset:\n  name: x\n  frequency: 2.5\n  annotation interval: 6\n";
  EXPECT_ERROR_HAS(read_atlas_dataset_config(write_temp("nobench.yaml", dataset)),
                   "nobench.yaml: benchmark: missing; expected a map of keys");
  EXPECT_ERROR_HAS(
      read_atlas_dataset_config(write_temp("nosetup.yaml", dataset + "benchmark: {}\n")),
      "nosetup.yaml: benchmark.setup: missing; expected a map of keys");
}

}  // namespace
}  // namespace rhap::io
