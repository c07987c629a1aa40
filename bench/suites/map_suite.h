#pragma once
// The static-map benchmark (for `rhap bench perceive` or bench/bench_static_map.cc): per-frame
// map updates from 640×480 depth images (Xtion-like intrinsics) on the real-robot map size
// 256×256×32 of 0.05 m, seeded with the room as a known prior. Each scenario's frames go through
// two maps in the same run, one incremental and one recomputing filter, SDF and floor field in
// full, and the medians per stage (ray casting, filter, SDF, floor EDT) and their ratio are
// reported. "unknown room" runs the moving camera from an empty map (no prior): the worst case. The
// first `warmup_frames` frames (the map settling from the rasterised prior onto the observed
// surfaces) are left out of the medians.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rhap/perception/static_map.h"

namespace rhap::bench {

struct MapBenchOptions {
  int frames = 30;                                   // measured frames per scenario
  int warmup_frames = 5;                             // frames integrated before measuring
  int threads = 0;                                   // threads (0 = all available)
  int stride_px = 1;                                 // depth pixel stride (1 = all 307200 pixels)
  bool quick = false;                                // 8 measured frames, 2 warm-up frames
  std::function<void(const std::string&)> progress;  // called before each scenario (stderr)
};

// Median per-frame milliseconds of each stage (cloud = depth image → rays).
struct MapStageMedians {
  double cloud_ms = 0, raycast_ms = 0, filter_ms = 0, sdf_ms = 0, floor_ms = 0, total_ms = 0;
};

struct MapBenchRow {
  std::string scenario;  // "static camera", "moving camera", "moving object", "unknown room"
  std::string method;    // "incremental" or "full"
  MapStageMedians median;
  int frames = 0;
  double rays = 0;                  // median rays traversed per frame (after discretisation)
  double raw_flips = 0;             // median voxels whose thresholded state flipped per frame
  double sdf_window_fraction = 0;   // median EDT voxels / map voxels (1 = full)
  double speedup = 1.0;             // full total median / this total median (1 for "full")
  double maintained_speedup = 1.0;  // same on filter + SDF + floor only (what incrementality buys)
};

struct MapBenchReport {
  std::vector<MapBenchRow> rows;
  int threads = 1;
  int stride_px = 1;
};

// The incremental and the full row of one scenario from the per-frame update reports of the two
// maps on the same frames: medians of every stage, rays, flips and the SDF window fraction
// (window voxels / map_voxels), and the incremental row's speed-ups over the full one (total, and
// the maintained part filter + SDF + floor).
std::pair<MapBenchRow, MapBenchRow> map_bench_rows(
    const std::string& scenario, const std::vector<perception::StaticMapUpdateReport>& incremental,
    const std::vector<perception::StaticMapUpdateReport>& full, double map_voxels);

MapBenchReport run_map_bench(const MapBenchOptions& options);
std::string format_table(const MapBenchReport& report);
nlohmann::json to_json(const MapBenchReport& report);

}  // namespace rhap::bench
