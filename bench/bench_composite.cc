// Google Benchmark: predicted composite fields on the paper's real-robot map size (256x256x32,
// a room scene) with 1–3 people: lazy update, materialised update (20 grids), and the paper's
// baseline (voxelise the people and recompute the signed field, 20 times). `rhap bench distance`
// prints the same comparison with ratios.
#include <benchmark/benchmark.h>

#include <cstring>

#include "baselines/scenes.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"

namespace {

using namespace rhap;

const grid::OccupancyGrid3& room() {
  static const grid::OccupancyGrid3 occ = bench::room_scene<3>(Vec3i(256, 256, 32), 1);
  return occ;
}

std::shared_ptr<const distance::GridDistanceField3> room_field() {
  static const auto f = std::make_shared<const distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(room()));
  return f;
}

distance::Predictions walkers(int people) {
  distance::Predictions p;
  for (int j = 0; j < people; ++j) {
    distance::PersonPrediction person;
    for (int k = 0; k < 20; ++k)
      person.positions_m.push_back(Vec2(-3.0 + 1.5 * j + 0.45 * k, -2.0 + 0.2 * k));
    p.people.push_back(person);
  }
  return p;
}

void BM_LazyUpdate(benchmark::State& state) {
  distance::LazyCompositeField lazy(room_field());
  const auto pred = walkers(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    lazy.update(pred);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LazyUpdate)->Arg(1)->Arg(3);

void BM_MaterialisedUpdate(benchmark::State& state) {
  distance::MaterialisedCompositeField mat(room_field());
  const auto pred = walkers(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    mat.update(pred);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(mat.bytes_written()));
}
BENCHMARK(BM_MaterialisedUpdate)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_Recompute20(benchmark::State& state) {
  const auto pred = walkers(static_cast<int>(state.range(0)));
  const distance::CompositeParams params;
  grid::OccupancyGrid3 scratch = room();
  grid::Grid<float, 3> out;
  for (auto _ : state) {
    for (int k = 0; k < params.num_steps; ++k) {
      std::memcpy(scratch.data(), room().data(), room().count());
      for (size_t j = 0; j < pred.people.size(); ++j) {
        grid::mark_cylinder(scratch,
                            distance::person_cylinder_at(pred, j, params, k * params.dt_s));
      }
      distance::signed_distance<3>(scratch, &out);
    }
  }
}
BENCHMARK(BM_Recompute20)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
