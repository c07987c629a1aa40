#include "suites/map_suite.h"

#include <iomanip>
#include <sstream>

#include "baselines/box_scene_depth.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "rhap/core/timer.h"
#include "rhap/grid/occupancy.h"
#include "rhap/perception/static_map.h"

namespace rhap::bench {
namespace {

using perception::Isometry3;

// A 10 m × 10 m room with 1.5 m walls and seeded furniture, inside the 12.8 m map.
test::BoxScene room() {
  test::BoxScene s;
  const double h = 1.5, half = 5.0, t = 0.15;
  s.boxes.push_back(Box3{Vec3(-half - t, -half - t, 0), Vec3(half + t, -half, h)});
  s.boxes.push_back(Box3{Vec3(-half - t, half, 0), Vec3(half + t, half + t, h)});
  s.boxes.push_back(Box3{Vec3(-half - t, -half, 0), Vec3(-half, half, h)});
  s.boxes.push_back(Box3{Vec3(half, -half, 0), Vec3(half + t, half, h)});
  Rng rng(7);
  for (int i = 0; i < 12; ++i) {
    const Vec3 lo(rng.uniform(-4.5, 3.5), rng.uniform(-4.5, 3.5), 0.0);
    const Vec3 size(rng.uniform(0.3, 1.0), rng.uniform(0.3, 1.0), rng.uniform(0.4, 1.2));
    if (lo.head<2>().norm() < 1.5) continue;  // keep the camera's spot free
    s.boxes.push_back(Box3{lo, lo + size});
  }
  return s;
}

struct Scenario {
  std::string name;
  bool seeded = true;  // start from the room as a known prior (else from an empty map)
  // Scene and camera pose of frame k.
  std::function<void(int k, test::BoxScene* scene, Isometry3* pose)> frame;
};

std::vector<Scenario> scenarios() {
  const test::BoxScene base = room();
  const double cam_h = 1.0, tilt = 0.35;  // HSR head height and tilt
  std::vector<Scenario> out;
  out.push_back({"static camera", true, [=](int, test::BoxScene* s, Isometry3* T) {
                   *s = base;
                   *T = perception::camera_pose_looking(Vec3(0, 0, cam_h), 0.3, tilt);
                 }});
  // 0.2 m/s and 15°/s at 10 Hz.
  out.push_back({"moving camera", true, [=](int k, test::BoxScene* s, Isometry3* T) {
                   *s = base;
                   const double yaw = 0.3 + 0.026 * k;
                   *T = perception::camera_pose_looking(
                       Vec3(0.02 * k * std::cos(yaw), 0.02 * k * std::sin(yaw), cam_h), yaw, tilt);
                 }});
  // A 0.5 m × 0.5 m × 1.2 m object crossing the view at 0.5 m/s (10 Hz) before a static camera.
  out.push_back({"moving object", true, [=](int k, test::BoxScene* s, Isometry3* T) {
                   *s = base;
                   const Vec3 lo(2.2, -1.5 + 0.05 * k, 0.0);
                   s->boxes.push_back(Box3{lo, lo + Vec3(0.5, 0.5, 1.2)});
                   *T = perception::camera_pose_looking(Vec3(0, 0, cam_h), 0.0, tilt);
                 }});
  // The moving camera without a prior: every frame maps new space (the worst case).
  out.push_back({"unknown room", false, out[1].frame});
  return out;
}

}  // namespace

std::pair<MapBenchRow, MapBenchRow> map_bench_rows(
    const std::string& scenario, const std::vector<perception::StaticMapUpdateReport>& incremental,
    const std::vector<perception::StaticMapUpdateReport>& full, double map_voxels) {
  using R = perception::StaticMapUpdateReport;
  const auto row_of = [&](const std::vector<R>& rs, const std::string& method) {
    const auto med = [&](auto get) {
      std::vector<double> v;
      for (const R& r : rs) v.push_back(static_cast<double>(get(r)));
      return v.empty() ? 0.0 : median(v);
    };
    MapBenchRow row;
    row.scenario = scenario;
    row.method = method;
    row.frames = static_cast<int>(rs.size());
    row.median.cloud_ms = med([](const R& r) { return r.timings.ms("cloud"); });
    row.median.raycast_ms = med([](const R& r) { return r.timings.ms("raycast"); });
    row.median.filter_ms = med([](const R& r) { return r.timings.ms("filter"); });
    row.median.sdf_ms = med([](const R& r) { return r.timings.ms("sdf"); });
    row.median.floor_ms = med([](const R& r) { return r.timings.ms("floor"); });
    row.median.total_ms = med([](const R& r) { return r.timings.total_ms(); });
    row.rays = med([](const R& r) { return r.rays; });
    row.raw_flips = med([](const R& r) { return r.raw_flips; });
    row.sdf_window_fraction = med([&](const R& r) { return r.sdf_window_voxels / map_voxels; });
    return row;
  };
  // Maintained part: per-frame sums of the three stages, then the median.
  const auto maintained = [](const std::vector<R>& rs) {
    std::vector<double> v;
    for (const R& r : rs)
      v.push_back(r.timings.ms("filter") + r.timings.ms("sdf") + r.timings.ms("floor"));
    return v.empty() ? 0.0 : median(v);
  };
  MapBenchRow inc = row_of(incremental, "incremental"), all = row_of(full, "full");
  inc.speedup = all.median.total_ms / inc.median.total_ms;
  inc.maintained_speedup = maintained(full) / maintained(incremental);
  return {inc, all};
}

MapBenchReport run_map_bench(const MapBenchOptions& o) {
  MapBenchReport report;
  const int threads = o.threads > 0 ? o.threads : num_threads();
  ScopedThreads scoped(threads);
  report.threads = threads;
  report.stride_px = o.stride_px;
  const int frames = o.quick ? 8 : o.frames;
  const int warmup = o.quick ? 2 : o.warmup_frames;
  const perception::PinholeIntrinsics K = perception::xtion_640x480();
  perception::StaticMapParams params;  // 256×256×32 of 0.05 m, 0.8–4 m rays
  params.cloud.stride_px = o.stride_px;
  grid::OccupancyGrid3 prior(params.geometry, 0);
  for (const Box3& b : room().boxes) grid::mark_box(prior, b);
  for (const Scenario& sc : scenarios()) {
    if (o.progress) o.progress("map " + sc.name);
    perception::StaticMap inc(params);
    perception::StaticMapParams full_params = params;
    full_params.incremental = false;
    perception::StaticMap full(full_params);
    if (sc.seeded) {
      inc.seed(prior);
      full.seed(prior);
    }
    std::vector<perception::StaticMapUpdateReport> ri, rf;
    for (int k = 0; k < warmup + frames; ++k) {
      test::BoxScene scene;
      perception::RgbdFrame f;
      f.intrinsics = K;
      Isometry3 T;
      sc.frame(k, &scene, &T);
      f.map_T_camera = T;
      f.depth_m = test::render_box_scene(scene, K, T);
      const auto a = inc.integrate(f);
      const auto b = full.integrate(f);
      if (k >= warmup) {
        ri.push_back(a);
        rf.push_back(b);
      }
    }
    const auto [a, b] =
        map_bench_rows(sc.name, ri, rf, static_cast<double>(params.geometry.count()));
    report.rows.push_back(a);
    report.rows.push_back(b);
  }
  return report;
}

std::string format_table(const MapBenchReport& r) {
  std::ostringstream os;
  os << "static map update per frame: 640x480 depth (stride " << r.stride_px
     << "), 256x256x32 map of 0.05 m, " << r.threads << " thread(s); medians in ms\n";
  os << std::left << std::setw(15) << "scenario" << std::setw(12) << "method" << std::right
     << std::setw(7) << "frames" << std::setw(8) << "cloud" << std::setw(9) << "raycast"
     << std::setw(8) << "filter" << std::setw(8) << "sdf" << std::setw(8) << "floor" << std::setw(9)
     << "total" << std::setw(8) << "rays" << std::setw(7) << "flips" << std::setw(9) << "window"
     << std::setw(9) << "speedup" << std::setw(11) << "maint.spd"
     << "\n";
  os << std::fixed;
  for (const MapBenchRow& w : r.rows) {
    os << std::left << std::setw(15) << w.scenario << std::setw(12) << w.method << std::right
       << std::setw(7) << w.frames << std::setprecision(2) << std::setw(8) << w.median.cloud_ms
       << std::setw(9) << w.median.raycast_ms << std::setw(8) << w.median.filter_ms << std::setw(8)
       << w.median.sdf_ms << std::setw(8) << w.median.floor_ms << std::setw(9) << w.median.total_ms
       << std::setprecision(0) << std::setw(8) << w.rays << std::setw(7) << w.raw_flips
       << std::setprecision(3) << std::setw(9) << w.sdf_window_fraction << std::setprecision(2)
       << std::setw(9) << w.speedup << std::setw(11);
    if (w.maintained_speedup > 1000.0) {
      os << ">1000";  // nothing (or next to nothing) changed: the incremental stages are ~0 ms
    } else {
      os << w.maintained_speedup;
    }
    os << "\n";
  }
  os << "speedup = full total / incremental total (same frames, same run); maint.spd on "
        "filter + sdf + floor only; window = EDT voxels / map voxels\n";
  return os.str();
}

nlohmann::json to_json(const MapBenchReport& r) {
  nlohmann::json j;
  j["threads"] = r.threads;
  j["stride_px"] = r.stride_px;
  j["rows"] = nlohmann::json::array();
  for (const MapBenchRow& w : r.rows) {
    j["rows"].push_back({{"scenario", w.scenario},
                         {"method", w.method},
                         {"frames", w.frames},
                         {"cloud_ms", w.median.cloud_ms},
                         {"raycast_ms", w.median.raycast_ms},
                         {"filter_ms", w.median.filter_ms},
                         {"sdf_ms", w.median.sdf_ms},
                         {"floor_ms", w.median.floor_ms},
                         {"total_ms", w.median.total_ms},
                         {"rays", w.rays},
                         {"raw_flips", w.raw_flips},
                         {"sdf_window_fraction", w.sdf_window_fraction},
                         {"speedup", w.speedup},
                         {"maintained_speedup", w.maintained_speedup}});
  }
  return j;
}

}  // namespace rhap::bench
