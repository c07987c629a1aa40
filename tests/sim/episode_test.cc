#include "rhap/sim/episode.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rhap/core/error.h"
#include "rhap/io/scenario.h"

namespace rhap::sim {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios/";

TEST(Scenarios, TheFiveExperimentsParse) {
  for (const char* name : {"change_of_places", "change_of_places_obstacle", "multi_goal",
                           "narrow_passage", "half_wall"}) {
    const io::Scenario s = io::read_scenario(kScenarios + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.start_q.size(), 8);
    EXPECT_FALSE(s.people.empty());
    EXPECT_FALSE(s.person_goals_m.empty());
  }
  EXPECT_TRUE(io::read_scenario(kScenarios + "half_wall.yaml").whole_body);
  EXPECT_TRUE(io::read_scenario(kScenarios + "multi_goal.yaml").people[0].choose_one);
}

class BadScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rhap_scenario_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::copy_file(std::string(RHAP_SOURCE_DIR) + "/examples/scenes/ihm_hall.yaml",
                  dir_ / "hall.yaml", fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& body) {
    const std::string p = (dir_ / "s.yaml").string();
    std::ofstream(p) << "scene: hall.yaml\nstart: [-2.6, 0, 0, 0, 0, -1.57, -1.57, 0]\n"
                        "goal: [2.6, 0, 0, 0, 0, -1.57, -1.57, 0]\n"
                     << body;
    return p;
  }
  std::string error_of(const std::string& path, bool run) {
    try {
      const io::Scenario s = io::read_scenario(path);
      if (run) run_episode(s, pipeline::PredictionMode::kCvm, 0);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(BadScenario, ErrorsNameTheFileAndTheKey) {
  std::string e = error_of(write("colour: red\n"), false);
  EXPECT_NE(e.find("s.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  e = error_of(write("people:\n  - {start: [1, 0], route: [[2, 0]], hat: 1}\n"), false);
  EXPECT_NE(e.find("people[0]"), std::string::npos) << e;
  e = error_of(write("people:\n  - {start: [1, 0], route: []}\n"), false);
  EXPECT_NE(e.find("route"), std::string::npos) << e;
  e = error_of(write("goal_kind: flying\n"), false);
  EXPECT_NE(e.find("goal_kind"), std::string::npos) << e;
  // A person spawned inside an obstacle, a goal inside one, a robot starting in collision.
  e = error_of(write("boxes:\n  - {min: [0.5, -0.5, 0], max: [1.5, 0.5, 1]}\n"
                     "people:\n  - {start: [1.0, 0.0], route: [[-2.0, 1.0]]}\n"),
               true);
  EXPECT_NE(e.find("people"), std::string::npos) << e;
  e = error_of(write("boxes:\n  - {min: [0.5, -0.5, 0], max: [1.5, 0.5, 1]}\n"
                     "people:\n  - {start: [2.0, 1.5], route: [[1.0, 0.0]]}\n"),
               true);
  EXPECT_NE(e.find("people"), std::string::npos) << e;
  e = error_of(write("boxes:\n  - {min: [-2.9, -0.5, 0], max: [-2.3, 0.5, 1]}\n"), true);
  EXPECT_NE(e.find("start"), std::string::npos) << e;
}

TEST(Episode, RhapReachesTheGoalWithoutCollisionInChangeOfPlaces) {
  const io::Scenario s = io::read_scenario(kScenarios + "change_of_places.yaml");
  EpisodeParams p;
  p.record = true;
  const EpisodeResult r = run_episode(s, pipeline::PredictionMode::kRhap, 1, p);
  EXPECT_TRUE(r.metrics.goal_reached);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.metrics.path_length_m, 5.0);
  EXPECT_GT(r.metrics.cycles, 100);
  EXPECT_GT(r.metrics.replans, 0);
  ASSERT_FALSE(r.frames.empty());
  EXPECT_EQ(r.frames.front().spheres.size(), 22u);
  // The person was tracked and predicted at some point.
  bool predicted = false;
  for (const Frame& f : r.frames) predicted |= !f.predictions.empty();
  EXPECT_TRUE(predicted);
  // Deterministic for a seed.
  const EpisodeResult again = run_episode(s, pipeline::PredictionMode::kRhap, 1, p);
  EXPECT_EQ(again.metrics.replans, r.metrics.replans);
  EXPECT_DOUBLE_EQ(again.metrics.path_length_m, r.metrics.path_length_m);
}

// The people's true future is the bound of prediction: handed it, the robot gets out of the way
// of the yield-late walker in change of places (no contact, no forced yield) and reaches its goal;
// without prediction it stands in the walker's path and forces them to brake.
TEST(Episode, TheTrueFutureGetsOutOfTheWayWhereNoPredictionForcesAYield) {
  const io::Scenario s = io::read_scenario(kScenarios + "change_of_places.yaml");
  EpisodeParams p;
  ASSERT_EQ(p.people, RobotResponse::kYieldLate);
  const EpisodeResult truth = run_episode(s, pipeline::PredictionMode::kTrueFuture, 0, p);
  EXPECT_EQ(truth.method, "true-future");
  EXPECT_TRUE(truth.metrics.goal_reached);
  EXPECT_EQ(truth.metrics.collisions, 0);
  EXPECT_EQ(truth.metrics.forced_yields, 0);
  EXPECT_GT(truth.metrics.min_person_clearance_m, 0.05);
  const EpisodeResult none = run_episode(s, pipeline::PredictionMode::kNone, 0, p);
  EXPECT_GE(none.metrics.forced_yields, 1);
  // The proxemic shares are shares of the run; the mean distance is over steps with a person.
  for (const EpisodeResult* r : {&truth, &none}) {
    const EpisodeMetrics& m = r->metrics;
    EXPECT_LE(m.intimate_share + m.personal_share + m.social_share, 1.0 + 1e-12);
    EXPECT_GT(m.mean_person_distance_m, m.min_person_clearance_m);
    EXPECT_GT(m.path_irregularity_rad_per_m, 0.0);
  }
  EXPECT_GT(none.metrics.intimate_share, truth.metrics.intimate_share);
}

// People who ignore the robot walk into it when it stands in their way: the contact is counted
// as the person's (person_into_robot), not the robot's.
TEST(Episode, ContactsAreAttributedToWhoClosedIn) {
  const io::Scenario s = io::read_scenario(kScenarios + "change_of_places.yaml");
  EpisodeParams p;
  p.people = RobotResponse::kIgnore;
  const EpisodeResult r = run_episode(s, pipeline::PredictionMode::kNone, 0, p);
  EXPECT_GE(r.metrics.person_collisions, 1);
  EXPECT_EQ(r.metrics.person_collisions, r.metrics.robot_into_person + r.metrics.person_into_robot);
  EXPECT_GE(r.metrics.person_into_robot, 1);
  EXPECT_EQ(r.metrics.forced_yields, 0);  // they never brake
}

TEST(Episode, RgbdSensingFromRenderedFramesReachesTheGoalWithoutCollision) {
  // The closed loop from camera frames: HSR head camera → truth masks → positions → tracks.
  const io::Scenario s = io::read_scenario(kScenarios + "change_of_places.yaml");
  EpisodeParams p;
  p.sensing = Sensing::kRgbd;
  p.backend = "truth";
  p.camera_hz = 5.0;
  const EpisodeResult r = run_episode(s, pipeline::PredictionMode::kRhap, 1, p);
  EXPECT_TRUE(r.metrics.goal_reached);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.metrics.camera_frames, 50);
  // The person was in view for a while and was reported in most of those frames.
  EXPECT_GT(r.metrics.person_frames_visible, 10);
  EXPECT_GE(r.metrics.person_frames_reported, 0.8 * r.metrics.person_frames_visible);
  // The map was updated from people-free depth and gained no ghost obstacles.
  EXPECT_GT(r.metrics.map_frames, 50);
  EXPECT_EQ(r.metrics.map_spurious_voxels_max, 0);
  EXPECT_EQ(parse_sensing("rgbd"), Sensing::kRgbd);
  EXPECT_THROW(parse_sensing("lidar"), Error);
  p.backend = "sonar";
  EXPECT_THROW(run_episode(s, pipeline::PredictionMode::kRhap, 1, p), Error);
}

}  // namespace
}  // namespace rhap::sim
