// rhap::sim::render: one 640×480 RGB-D frame (Xtion intrinsics) of an 9 × 6 m room (4 walls,
// 3 furniture boxes, a pillar) with 5 walking people, at the HSR head camera's height. Rows:
// the default sensor model (depth noise, dropouts, RGB noise, silhouette antialiasing) and the
// exact images (RenderParams::exact()); Arg = thread count. Compare rows of the same run.
#include <benchmark/benchmark.h>

#include <cmath>

#include "rhap/core/parallel.h"
#include "rhap/io/scene.h"
#include "rhap/perception/camera.h"
#include "rhap/sim/rgbd_renderer.h"

namespace {

using namespace rhap;

sim::RenderWorld room() {
  io::Scene s;
  auto wall = [&](Vec2 a, Vec2 b) {
    io::WallSegment w;
    w.from_m = a;
    w.to_m = b;
    w.height_m = 2.6;
    s.walls.push_back(w);
  };
  wall({-4, -3}, {5, -3});
  wall({5, -3}, {5, 3});
  wall({5, 3}, {-4, 3});
  wall({-4, 3}, {-4, -3});
  auto box = [&](Vec3 lo, Vec3 hi) {
    Box3 b;
    b.min_m = lo;
    b.max_m = hi;
    s.boxes.push_back(b);
  };
  box({1.5, -2.4, 0.0}, {2.7, -1.6, 0.75});
  box({4.4, 0.5, 0.0}, {4.9, 2.2, 1.8});
  box({-1.0, 2.4, 0.0}, {0.6, 2.95, 0.9});
  VerticalCylinder pillar;
  pillar.centre_xy_m = Vec2(0.8, 1.6);
  pillar.radius_m = 0.2;
  pillar.height_m = 2.6;
  s.cylinders = {pillar};
  return sim::render_world_from_scene(s);
}

std::vector<sim::RenderPerson> people() {
  return {sim::person_with_colours(0, Vec2(1.6, 0.5), M_PI - 0.2, 1.2, 0.7),
          sim::person_with_colours(1, Vec2(3.3, -1.1), 2.6, 1.0, 2.9),
          sim::person_with_colours(2, Vec2(0.9, -1.0), 0.3, 1.3, 4.2),
          sim::person_with_colours(5, Vec2(4.0, 1.3), -M_PI / 2, 1.2, 1.0),
          sim::person_with_colours(4, Vec2(2.6, 1.9), M_PI, 0.0, 0.0)};
}

void BM_Render(benchmark::State& state, bool exact) {
  const sim::RenderWorld world = room();
  const auto bodies = people();
  const auto K = perception::xtion_640x480();
  const auto T = perception::camera_pose_looking(Vec3(-2.2, 0.0, 1.1), 0.0, 0.12);
  const sim::RenderParams params = exact ? sim::RenderParams::exact() : sim::RenderParams{};
  ScopedThreads threads(static_cast<int>(state.range(0)));
  uint64_t seed = 0;
  for (auto _ : state) {
    const perception::RgbdFrame f = sim::render(world, bodies, K, T, 0.0, params, ++seed);
    benchmark::DoNotOptimize(f.depth_m.data.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_Render, default_sensor, false)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, exact, true)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
