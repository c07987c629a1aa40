// Tests for sim::write_sim_mcap: a recorded one-seed run of change_of_places written as MCAP and
// read back by the tests' reader (support/mcap_reader.h): the topics and their Foxglove schemas,
// one message per frame on the per-frame topics, complete JSON messages; several runs make one
// file each; the head-camera images have the size asked for; errors name the problem.
#include "rhap/sim/episode_mcap.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "rhap/io/scenario.h"
#include "support/error_text.h"
#include "support/mcap_reader.h"
#include "support/temp_dir.h"

namespace rhap::sim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class EpisodeMcapTest : public test::TempDirTest {
 public:
  // One recorded run (cached: the episode takes a few seconds).
  static const EpisodeResult& run() {
    static const EpisodeResult r = [] {
      EpisodeParams p;
      p.record = true;
      return run_episode(scenario(), pipeline::PredictionMode::kCvm, 0, p);
    }();
    return r;
  }
  static const io::Scenario& scenario() {
    static const io::Scenario s = io::read_scenario(std::string(RHAP_SOURCE_DIR) +
                                                    "/examples/scenarios/change_of_places.yaml");
    return s;
  }

 protected:
};

// topic → (schema name, messages).
std::map<std::string, std::pair<std::string, int>> topics(const test::McapContents& c) {
  std::map<std::string, std::pair<std::string, int>> out;
  for (const auto& [id, ch] : c.channels)
    out[ch.topic] = {c.schemas.at(ch.schema_id).name, static_cast<int>(c.stats_per_channel.at(id))};
  return out;
}

TEST_F(EpisodeMcapTest, OneRunReadsBackWithEveryTopic) {
  const EpisodeResult& r = run();
  ASSERT_GT(r.frames.size(), 10u);
  const std::vector<std::string> files =
      write_sim_mcap(path("run.mcap"), {scenario()}, {r}, json{{"note", "summary"}});
  ASSERT_EQ(files, std::vector<std::string>{path("run.mcap")});
  const test::McapContents c = test::read_mcap(files[0]);
  const auto t = topics(c);
  const int frames = static_cast<int>(r.frames.size());
  const std::map<std::string, std::string> want = {{"/scene", "foxglove.SceneUpdate"},
                                                   {"/map", "foxglove.Grid"},
                                                   {"/field", "foxglove.Grid"},
                                                   {"/tf", "foxglove.FrameTransforms"},
                                                   {"/robot", "foxglove.SceneUpdate"},
                                                   {"/people", "foxglove.SceneUpdate"},
                                                   {"/predictions", "foxglove.SceneUpdate"},
                                                   {"/plan", "foxglove.PosesInFrame"},
                                                   {"/events", "foxglove.Log"},
                                                   {"/metrics", "foxglove.Log"}};
  for (const auto& [topic, schema] : want) {
    ASSERT_TRUE(t.count(topic)) << topic;
    EXPECT_EQ(t.at(topic).first, schema) << topic;
  }
  EXPECT_EQ(t.size(), want.size()) << "no camera topics without camera_images";
  for (const char* per_frame : {"/field", "/tf", "/robot", "/people", "/predictions", "/plan"})
    EXPECT_EQ(t.at(per_frame).second, frames) << per_frame;
  EXPECT_EQ(t.at("/map").second, 1);
  EXPECT_EQ(t.at("/metrics").second, 2);  // the run's metrics and the summary
  EXPECT_GT(t.at("/events").second, 0);
  // Schemas: one record per Foxglove type used, JSON Schema text titled with the name.
  std::set<std::string> names;
  for (const auto& [id, s] : c.schemas) {
    EXPECT_TRUE(names.insert(s.name).second) << "schema " << s.name << " twice";
    EXPECT_EQ(s.encoding, "jsonschema");
    EXPECT_EQ(json::parse(s.data).at("title"), s.name);
  }
  for (const auto& [id, ch] : c.channels) EXPECT_EQ(ch.message_encoding, "json");
  // Messages: JSON, the robot's 22 spheres in 3-D (the arm above the floor).
  std::map<uint16_t, std::string> topic_of;
  for (const auto& [id, ch] : c.channels) topic_of[id] = ch.topic;
  bool checked_robot = false;
  for (const test::McapMessage& m : c.messages) {
    const json j = json::parse(m.data);
    EXPECT_EQ(m.log_time, m.publish_time);
    if (topic_of[m.channel] == "/robot" && !checked_robot) {
      const json& spheres = j.at("entities").at(0).at("spheres");
      EXPECT_EQ(spheres.size(), 22u);
      double top = 0;
      for (const json& s : spheres)
        top = std::max(top, s.at("pose").at("position").at("z").get<double>());
      EXPECT_GT(top, 0.5);
      checked_robot = true;
    }
    if (topic_of[m.channel] == "/metrics") {
      EXPECT_TRUE(j.at("message").is_string());
    }
  }
  EXPECT_TRUE(checked_robot);
}

TEST_F(EpisodeMcapTest, SeveralRunsOneFileEachAndCameraImages) {
  EpisodeResult a = run(), b = run();
  b.method = "rhap";
  b.seed = 7;
  a.frames.resize(6);  // short runs: the images are rendered
  b.frames.resize(3);
  SimMcapParams p;
  p.camera_images = true;
  p.camera_period_s = 0.5;
  p.camera_scale = 0.25;  // 160 × 120
  p.mcap.compression = "";
  const std::vector<std::string> files =
      write_sim_mcap(path("sim.mcap"), {scenario()}, {a, b}, nullptr, p);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], path("sim-change_of_places-cvm-0.mcap"));
  EXPECT_EQ(files[1], path("sim-change_of_places-rhap-7.mcap"));
  const test::McapContents c = test::read_mcap(files[0]);
  const auto t = topics(c);
  ASSERT_TRUE(t.count("/camera/rgb") && t.count("/camera/depth"));
  EXPECT_EQ(t.at("/camera/rgb").first, "foxglove.RawImage");
  EXPECT_EQ(t.at("/metrics").second, 1);  // no summary given
  // Frames every 0.2 s over 1 s, an image at least 0.5 s after the last: at 0 and 0.6 s.
  EXPECT_EQ(t.at("/camera/rgb").second, 2);
  std::map<uint16_t, std::string> topic_of;
  for (const auto& [id, ch] : c.channels) topic_of[id] = ch.topic;
  for (const test::McapMessage& m : c.messages) {
    if (topic_of[m.channel] != "/camera/depth") continue;
    const json j = json::parse(m.data);
    EXPECT_EQ(j.at("width"), 160);
    EXPECT_EQ(j.at("height"), 120);
    EXPECT_EQ(j.at("encoding"), "32FC1");
    EXPECT_EQ(j.at("step"), 640);
    EXPECT_EQ(j.at("data").get<std::string>().size(), (160u * 120u * 4u + 2) / 3 * 4);
  }
  const auto t1 = topics(test::read_mcap(files[1]));
  EXPECT_EQ(t1.at("/robot").second, 3);
  EXPECT_EQ(t1.at("/camera/rgb").second, 1);  // frames at 0, 0.2, 0.4 s: one image
}

TEST_F(EpisodeMcapTest, Errors) {
  EXPECT_ERROR_HAS(write_sim_mcap(path("x.mcap"), {}, {run()}, nullptr),
                   "run of scenario 'change_of_places' but that scenario was not given");
  SimMcapParams p;
  p.camera_scale = 2;
  EXPECT_ERROR_HAS(write_sim_mcap(path("x.mcap"), {scenario()}, {run()}, nullptr, p),
                   "camera_scale = 2");
  EXPECT_ERROR_HAS(write_sim_mcap("/no/such/folder/x.mcap", {scenario()}, {run()}, nullptr),
                   "/no/such/folder/x.mcap: cannot open for writing");
}

}  // namespace
}  // namespace rhap::sim
