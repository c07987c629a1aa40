#pragma once
// Simulation scenarios (YAML): a static scene (io/scene.h, by path relative to the scenario,
// plus extra solids), the robot's task and the people. Keys (unknown keys are errors naming the
// file and the key path):
//   name, scene, boxes, walls, cylinders (added to the scene, same keys as there),
//   robot (hsr), start [8], goal [8], goal_kind (base | whole_body), timeout_s,
//   person_goals [[x, y], …] (what the predictor knows),
//   people: [{start [x, y], route [[x, y], …], start_delay_s [lo, hi], speed_mps [lo, hi],
//             start_jitter_m, choose_one (true: walk to one random route point, not all)}]
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/io/scene.h"

namespace rhap::io {

struct ScenarioPerson {
  Vec2 start_m = Vec2::Zero();
  std::vector<Vec2> route_m;            // walk targets in order (at least one)
  bool choose_one = false;              // walk to one route point drawn per seed (multi-goal)
  Vec2 start_delay_s = Vec2(0.0, 0.0);  // U[lo, hi]
  Vec2 speed_mps = Vec2(1.0, 1.3);      // U[lo, hi] per seed
  double start_jitter_m = 0.0;          // start drawn uniformly within this radius
};

struct Scenario {
  std::string name;
  std::string file;
  Scene scene;  // with the scenario's extra solids
  std::string robot = "hsr";
  VecX start_q, goal_q;
  bool whole_body = false;  // goal_kind: whole_body (5 Hz checks) or base (10 Hz)
  double timeout_s = 90.0;  // simulated seconds a run may take, in (0, 3600]
  std::vector<Vec2> person_goals_m;
  std::vector<ScenarioPerson> people;
};

// Throws rhap::Error naming the file and key on bad input (unknown keys, wrong sizes, non-finite
// numbers, empty routes, reversed ranges, a missing scene file).
Scenario read_scenario(const std::string& path);

}  // namespace rhap::io
