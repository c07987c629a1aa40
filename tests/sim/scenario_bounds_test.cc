#include "rhap/sim/scenario_bounds.h"

#include <gtest/gtest.h>

#include "rhap/core/memory_limit.h"
#include "rhap/io/scenario.h"
#include "support/error_text.h"

namespace rhap::sim {
namespace {

const std::string kScenarios = std::string(RHAP_SOURCE_DIR) + "/examples/scenarios/";

TEST(ScenarioBounds, ThePaperScenariosPass) {
  for (const char* name : {"change_of_places", "half_wall", "multi_goal", "narrow_passage"}) {
    const io::Scenario sc = io::read_scenario(kScenarios + name + ".yaml");
    EXPECT_NO_THROW(check_scenario_bounds(sc, true, 2)) << name;
  }
}

TEST(ScenarioBounds, TooManyPeopleGoalsOrRoutePointsAreRefused) {
  io::Scenario sc = io::read_scenario(kScenarios + "change_of_places.yaml");
  sc.file = "crowd.yaml";
  ScenarioBounds bounds;
  io::Scenario crowd = sc;
  crowd.people.assign(2000, sc.people[0]);
  EXPECT_ERROR_HAS(check_scenario_bounds(crowd, false, 1, bounds),
                   "crowd.yaml: people: 2000 people; allowed at most 64");
  io::Scenario goals = sc;
  goals.person_goals_m.assign(300000, Vec2(1.0, 0.0));
  EXPECT_ERROR_HAS(check_scenario_bounds(goals, false, 1, bounds),
                   "person_goals: 300000 goals; allowed at most 256");
  io::Scenario route = sc;
  route.people[0].route_m.assign(bounds.max_route_points + 1, Vec2(1.0, 0.0));
  EXPECT_ERROR_HAS(check_scenario_bounds(route, false, 1, bounds),
                   "people[0].route: 1025 route points; allowed at most 1024");
  crowd.people.resize(bounds.max_people);  // at the bound: allowed
  EXPECT_NO_THROW(check_scenario_bounds(crowd, false, 1, bounds));
}

// The memory limit holds for what the runs hold at once: the grids of a run, times the runs in
// parallel, with RGB-D sensing's voxel map on top.
TEST(ScenarioBounds, TheMemoryOfAllRunsAtOnceCounts) {
  const uint64_t old = memory_limit_bytes();
  io::Scenario sc = io::read_scenario(kScenarios + "change_of_places.yaml");
  const uint64_t voxels = static_cast<uint64_t>(sc.scene.geometry.count());  // 160 x 96 x 32
  // One oracle run: 5 B per voxel (+ the floor's columns); four runs at once do not fit.
  set_memory_limit_bytes(voxels * 5 + voxels);
  EXPECT_NO_THROW(check_scenario_bounds(sc, false, 1));
  EXPECT_ERROR_HAS(check_scenario_bounds(sc, false, 4), "(4 runs at once)");
  EXPECT_ERROR_HAS(check_scenario_bounds(sc, true, 1), "mapped voxels");
  set_memory_limit_bytes(old);
}

}  // namespace
}  // namespace rhap::sim
