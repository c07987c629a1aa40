// Google Benchmark: one static-map update per iteration (640×480 Xtion-like depth, stride 1, on
// the 256×256×32 map of 0.05 m seeded with a room), incremental vs full recompute of filter, SDF
// and floor field, on frames of a static camera watching an object cross the room (0.5 m/s at
// 10 Hz; the frames cycle). Compare the two rows of the same run; `run_map_bench`
// (suites/map_suite.h) prints per-stage medians and the ratio.
#include <benchmark/benchmark.h>

#include "baselines/box_scene_depth.h"
#include "rhap/core/rng.h"
#include "rhap/grid/occupancy.h"
#include "rhap/perception/static_map.h"

namespace {

using namespace rhap;

struct Frames {
  std::vector<perception::RgbdFrame> frames;
  grid::OccupancyGrid3 prior;
};

const Frames& frames() {
  static const Frames f = [] {
    Frames out;
    test::BoxScene room;
    const double h = 1.5, half = 5.0, t = 0.15;
    room.boxes = {Box3{Vec3(-half - t, -half - t, 0), Vec3(half + t, -half, h)},
                  Box3{Vec3(-half - t, half, 0), Vec3(half + t, half + t, h)},
                  Box3{Vec3(-half - t, -half, 0), Vec3(-half, half, h)},
                  Box3{Vec3(half, -half, 0), Vec3(half + t, half, h)},
                  Box3{Vec3(3.0, 1.0, 0), Vec3(3.8, 1.6, 0.9)}};
    out.prior = grid::OccupancyGrid3(perception::default_static_map_geometry(), 0);
    for (const Box3& b : room.boxes) grid::mark_box(out.prior, b);
    const perception::PinholeIntrinsics K = perception::xtion_640x480();
    for (int k = 0; k < 20; ++k) {
      test::BoxScene s = room;
      const Vec3 lo(2.2, -1.5 + 0.05 * k, 0.0);
      s.boxes.push_back(Box3{lo, lo + Vec3(0.5, 0.5, 1.2)});
      perception::RgbdFrame f;
      f.intrinsics = K;
      f.map_T_camera = perception::camera_pose_looking(Vec3(0, 0, 1.0), 0.0, 0.35);
      f.depth_m = test::render_box_scene(s, K, *f.map_T_camera);
      out.frames.push_back(std::move(f));
    }
    return out;
  }();
  return f;
}

void BM_StaticMapFrame(benchmark::State& state, bool incremental) {
  const Frames& fr = frames();
  perception::StaticMapParams p;
  p.incremental = incremental;
  perception::StaticMap map(p);
  map.seed(fr.prior);
  for (const auto& f : fr.frames) map.integrate(f);  // settle onto the observed surfaces
  size_t k = 0;
  double ray = 0, filter = 0, sdf = 0, floor = 0;
  for (auto _ : state) {
    const auto r = map.integrate(fr.frames[k]);
    k = (k + 1) % fr.frames.size();
    ray += r.timings.ms("cloud") + r.timings.ms("raycast");
    filter += r.timings.ms("filter");
    sdf += r.timings.ms("sdf");
    floor += r.timings.ms("floor");
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rays_ms"] = ray / n;
  state.counters["filter_ms"] = filter / n;
  state.counters["sdf_ms"] = sdf / n;
  state.counters["floor_ms"] = floor / n;
}
BENCHMARK_CAPTURE(BM_StaticMapFrame, incremental, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticMapFrame, full, false)->Unit(benchmark::kMillisecond);

}  // namespace
