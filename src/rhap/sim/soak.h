#pragma once
// A soak run: the closed loop of one scenario (sim/episode.h: rendered RGB-D frames → perception
// → tracks → predictions → composite fields → receding-horizon re-planning) for many simulated
// minutes, to show that memory and cycle time stay flat. People walk goal to goal without end
// (each picks a new goal when it arrives); the robot shuttles between the scenario's start and
// goal, re-targeted each time it arrives. Reported per simulated minute: the resident memory, the
// pipeline's cycle wall time (median, p99, max), the camera frames' wall time, and the counts of
// NaN states, exceptions caught and planner stops.
#include <cstdint>
#include <functional>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/io/scenario.h"
#include "rhap/pipeline/predictive_planner.h"
#include "rhap/sim/episode.h"

namespace rhap::sim {

struct SoakParams {
  double minutes = 2.0;  // simulated minutes, > 0 and <= 24 h
  int people = 6;        // walkers, each starting at its own goal of person_goals_m
  uint64_t seed = 1;
  pipeline::PredictionMode mode = pipeline::PredictionMode::kRhap;
  // The goals people walk between (and the predictor knows); empty: the hall's soak goals
  // (soak_goals()). At least `people` of them.
  std::vector<Vec2> person_goals_m;
  // Exceptions a run survives (counted, the cycle dropped, the robot held still) before it stops
  // and rethrows the last one.
  int max_exceptions = 100;
  // Throws rhap::Error naming the field.
  void validate() const;
};

// Eight goals spread over the open 7.1 x 4.2 m hall (examples/scenes/ihm_hall.yaml): its corners
// and the middles of its long walls, and two in the middle of the floor.
std::vector<Vec2> soak_goals();

struct SoakMinute {
  int minute = 0;            // 1, 2, …: the simulated minute that ended (the last may be short)
  double simulated_s = 0.0;  // simulated time at its end
  int cycles = 0;            // pipeline cycles in it
  double cycle_median_ms = 0.0, cycle_p99_ms = 0.0, cycle_max_ms = 0.0;  // wall time per cycle
  double frame_median_ms = 0.0;  // wall time per camera frame (render, perception, map)
  uint64_t rss_bytes = 0;        // resident memory at its end
  int nan = 0, exceptions = 0, stops = 0;
  int robot_arrivals = 0, person_arrivals = 0;  // in this minute
};

struct SoakReport {
  std::vector<SoakMinute> minutes;
  uint64_t rss_start_bytes = 0;   // before the world is built
  uint64_t rss_middle_bytes = 0;  // at half the simulated time
  uint64_t rss_end_bytes = 0;
  int cycles = 0, camera_frames = 0, nan = 0, exceptions = 0, stops = 0;
  int robot_arrivals = 0, person_arrivals = 0, collisions = 0;
  double simulated_s = 0.0, wall_s = 0.0;
};

// Resident memory of this process now (/proc/self/statm; 0 where it cannot be read).
uint64_t resident_memory_bytes();

// Runs the soak; `progress` (optional) is called after each simulated minute. ep.sensing picks
// the sensing (the soak command uses rgbd). rhap::Error for bad params or a scenario the people do
// not fit.
SoakReport run_soak(const io::Scenario& scenario, const SoakParams& params, const EpisodeParams& ep,
                    const std::function<void(const SoakMinute&)>& progress = {});

}  // namespace rhap::sim
