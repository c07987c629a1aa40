#pragma once
// Oxford-IHM-like recordings: walkers (walkers.h) going goal to goal in a world for a given time,
// sampled like a motion-capture system — every sample_period_s, position + N(0, noise²) per
// axis, occasionally missing (dropout_probability per sample). One track per walker.
#include <cstdint>
#include <vector>

#include "rhap/prediction/protocol.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {

struct WalkerDatasetParams {
  double duration_s = 600.0;          // recorded time
  int walkers = 2;                    // people in the arena at once
  double sample_period_s = 0.1;       // 10 Hz
  double position_noise_m = 0.02;     // σ of the recorded position per axis
  double dropout_probability = 0.02;  // a sample is missing with this probability
  double max_start_delay_s = 5.0;     // walker k enters at U[0, this]
  WalkerParams walker;

  template <class V>
  void visit(V& v) {
    v.field("duration_s", duration_s, "recorded time");
    v.field("walkers", walkers, "people in the arena at once");
    v.field("sample_period_s", sample_period_s, "time between recorded samples");
    v.field("position_noise_m", position_noise_m, "σ of the recorded position per axis");
    v.field("dropout_probability", dropout_probability,
            "a sample is missing with this probability");
    v.field("max_start_delay_s", max_start_delay_s, "walker k enters at U[0, this]");
    v.group("walker", walker, "the simulated people");
  }
  void validate() const;
};

struct WalkerDataset {
  prediction::Dataset dataset;  // times in seconds (frame_period_s 0), one track per walker
  std::vector<Vec2> goals_m;    // the true goals
  std::vector<int> visits;      // arrivals per goal
};

// Simulates and records. Walkers start at random walkable goals' surroundings (a random goal, not
// yet paused there) with random goals forever. Throws rhap::Error on bad params or goals.
WalkerDataset generate_walker_dataset(const grid::Grid<float, 2>& sdf_m,
                                      const std::vector<Vec2>& goals_m,
                                      const WalkerDatasetParams& params, uint64_t seed);

}  // namespace rhap::sim
