#include "rhap/sim/walker_dataset.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "rhap/core/error.h"

namespace rhap::sim {

void WalkerDatasetParams::validate() const {
  const std::string where = "WalkerDatasetParams";
  check(std::isfinite(duration_s) && duration_s > 0 && duration_s <= 86400.0, where,
        "duration_s = " + format_number(duration_s) +
            " must lie in (0, 86400] (a day; longer: several seeds)");
  check(walkers >= 1, where, "walkers must be >= 1");
  check(std::isfinite(sample_period_s) && sample_period_s > 0, where,
        "sample_period_s must be > 0");
  check(std::isfinite(position_noise_m) && position_noise_m >= 0, where,
        "position_noise_m must be >= 0");
  check(dropout_probability >= 0 && dropout_probability < 1, where,
        "dropout_probability must be in [0, 1)");
  check(std::isfinite(max_start_delay_s) && max_start_delay_s >= 0, where,
        "max_start_delay_s must be >= 0");
  walker.validate();
}

WalkerDataset generate_walker_dataset(const grid::Grid<float, 2>& sdf_m,
                                      const std::vector<Vec2>& goals_m,
                                      const WalkerDatasetParams& params, uint64_t seed) {
  params.validate();
  check(goals_m.size() >= 2, "generate_walker_dataset", "needs at least two goals");
  // People need room to walk: at most one per square metre of free floor.
  int64_t free_cells = 0;
  for (int64_t i = 0; i < sdf_m.count(); ++i) free_cells += sdf_m[i] > 0.0f;
  const Vec2 cell = sdf_m.geometry().voxel_size_m;
  const double free_m2 = static_cast<double>(free_cells) * cell.x() * cell.y();
  check(params.walkers <= std::max(1.0, free_m2), "generate_walker_dataset",
        std::to_string(params.walkers) + " walkers on " + format_number(std::round(free_m2)) +
            " m² of free floor: at most one per m² can walk");
  WalkerWorld world(sdf_m, goals_m, params.walker, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_int_distribution<int> goal(0, static_cast<int>(goals_m.size()) - 1);
  std::uniform_real_distribution<double> delay(0.0, params.max_start_delay_s);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  WalkerDataset out;
  out.goals_m = goals_m;
  out.dataset.name = "walkers";
  for (int k = 0; k < params.walkers; ++k) {
    WalkerSpec spec;
    spec.id = k + 1;
    spec.start_m = goals_m[goal(rng)];
    spec.start_delay_s = delay(rng);
    world.add(spec);
    prediction::TrackRecord t;
    t.id = spec.id;
    out.dataset.tracks.push_back(t);
  }
  const int64_t samples =
      static_cast<int64_t>(std::floor(params.duration_s / params.sample_period_s));
  for (int64_t i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) * params.sample_period_s;
    if (i > 0) world.step(t - world.time_s());
    for (size_t k = 0; k < world.walkers().size(); ++k) {
      const WalkerState& s = world.walkers()[k];
      if (!s.present() || unit(rng) < params.dropout_probability) continue;
      prediction::TrackRecord& track = out.dataset.tracks[k];
      track.times_s.push_back(t);
      track.positions_m.push_back(s.position_m +
                                  params.position_noise_m * Vec2(noise(rng), noise(rng)));
    }
  }
  out.visits = world.arrivals();
  return out;
}

}  // namespace rhap::sim
