#pragma once
// What one simulated run may ask for, checked before any run starts. A scenario's people and goals
// set the cost of every planning cycle (each person is predicted towards each goal), and its
// scene's voxels the memory of every run, so a scenario beyond these bounds is refused with a
// message naming the file, the key and the allowed maximum instead of running without bound.
#include <cstdint>

#include "rhap/io/scenario.h"

namespace rhap::sim {

struct ScenarioBounds {
  // People walking in one scenario (`people`); the paper's scenarios have one to three, the soak
  // run six.
  int max_people = 64;
  // Goals the predictor knows (`person_goals`): each person's intention is scored against each.
  int max_person_goals = 256;
  // Route points of one person (`people[i].route`).
  int max_route_points = 1024;
};

// rhap::Error "<file>: <key>: …; allowed at most …" for a scenario beyond the bounds, or when the
// grids that `jobs_at_once` runs of it hold at the same time (scene occupancy, its distance
// fields, and with RGB-D sensing the mapped voxel map and its fields) exceed the memory limit
// (core/memory_limit.h) in total.
void check_scenario_bounds(const io::Scenario& scenario, bool rgbd_sensing, int jobs_at_once = 1,
                           const ScenarioBounds& bounds = {});

}  // namespace rhap::sim
