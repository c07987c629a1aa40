#pragma once
// Static voxel map from depth images, with incrementally maintained distance fields.
//
// Occupancy: each voxel holds the log-odds l = log(p/(1 − p)); per frame every voxel a ray passes
// through (3-D DDA, Amanatides & Woo, from the camera centre) gets l += miss, the voxel of a ray's
// end point l += hit (a hit wins over misses in the same frame; each voxel is updated at most once
// per frame), l clamped to [clamp_min, clamp_max]; occupied ⇔ l > log(t/(1 − t)), t = 0.75.
// Filter: occupied components (26-connected) of fewer than min_component_voxels are dropped.
// Fields: sdf(x) = clamp(s·(√d²_occ(x) − √d²_free(x)), −d_max, d_max) on the filtered grid (d² in
// voxels², s the voxel size), and the same in 2-D on the grid collapsed over a height band. An
// empty map reads d_max everywhere (a full one −d_max), never ±inf.
//
// Incremental maintenance (what a frame costs is what changed):
// - filter: only components touching a voxel whose thresholded state flipped are re-examined
//   (components merge or split only through flipped voxels); a bounded flood fill decides whether a
//   component has min_component_voxels voxels, a fill over not-yet-kept voxels keeps merged ones;
// - SDF: with truncation d_max (R = ⌈d_max/s⌉ voxels) a voxel's value can change only within R of
//   a change, and its nearest opposite-state voxel then lies within 2R of the change; so the exact
//   EDT on a change box grown by 2R, written back on the box grown by R, equals the full
//   recompute. Changes are grouped into boxes by tiles (merged when one window costs less than
//   two); when the windows exceed full_recompute_fraction of the map, the whole map is recomputed.
// The EDT runs in voxel units (exact integers) and is scaled afterwards, so the windowed and the
// full computation give bit-identical fields.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rhap/core/timer.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/collapse.h"
#include "rhap/grid/grid.h"
#include "rhap/perception/depth_cloud.h"
#include "rhap/perception/rgbd_frame.h"
#include "rhap/perception/sdf_windows.h"

namespace rhap::perception {

// 256×256×32 voxels of 0.05 m with x and y centred on the map origin and z from 0 (the release's
// real-robot map: world = index·res − dims/2·res; z layer 0 covers [0, 0.05] m).
grid::GridGeometry3 default_static_map_geometry();

struct StaticMapParams {
  grid::GridGeometry3 geometry = default_static_map_geometry();  // cubic voxels (0.05 m default)
  DepthCloudParams cloud;  // range limits 0.8–4 m, stride 1, floor height 0.05 m (see there)
  // Log-odds increments and bounds (OctoMap's usual sensor model: hit p = 0.7, miss p = 0.4,
  // clamped to p in [0.12, 0.97]): from unknown a voxel needs two hits to become occupied; a
  // saturated one six misses to become free.
  float hit_log_odds = 0.85f;         // log(0.7/0.3)
  float miss_log_odds = -0.4f;        // log(0.4/0.6)
  float clamp_min_log_odds = -2.0f;   // p ≈ 0.12
  float clamp_max_log_odds = 3.5f;    // p ≈ 0.97
  double occupancy_threshold = 0.75;  // occupied iff p > this (the release thresholds at 0.75)
  int64_t min_component_voxels = 5;   // components with fewer voxels are dropped (paper's filter)
  // The 3-D SDF is clamped to ±this. It must cover the planner's ε + largest body sphere (0.7 m +
  // 0.27 m on the real HSR) for obstacle costs to be exact; larger costs more per update.
  double sdf_truncation_m = 1.0;
  grid::HeightBand floor_band;  // heights that block walking: 0.1–2.0 m (collapse.h)
  // The 2-D floor field is clamped to ±this (the person predictor needs ε + radius = 0.9 m).
  double floor_truncation_m = 1.5;
  // One ray per distinct end voxel, cast to its centre (OctoMap's "discretize"): the same hits,
  // misses along rays ≤ half a voxel from the exact ones, ~10× fewer rays at 640×480.
  bool discretize_rays = true;
  bool incremental = true;  // false: recompute filter, SDF and floor field in full every frame
  // Windows covering more than this fraction of the map: full recompute instead.
  double full_recompute_fraction = 0.5;
  int tile_voxels = 8;  // edge of the tiles that group changes into windows
  // Prior (seed) map: log-odds given to its occupied and its free voxels.
  float prior_occupied_log_odds = 3.5f;
  float prior_free_log_odds = 0.0f;  // unknown: a new obstacle there needs two hits

  // Every field but the geometry, which the map's user sets (the scene's, or the default room).
  template <class V>
  void visit(V& v) {
    v.group("cloud", cloud, "depth image → rays");
    v.field("hit_log_odds", hit_log_odds, "log-odds added by a hit");
    v.field("miss_log_odds", miss_log_odds, "log-odds added by a miss");
    v.field("clamp_min_log_odds", clamp_min_log_odds, "lower log-odds bound");
    v.field("clamp_max_log_odds", clamp_max_log_odds, "upper log-odds bound");
    v.field("occupancy_threshold", occupancy_threshold, "occupied iff p > this");
    v.field("min_component_voxels", min_component_voxels, "smaller components are dropped");
    v.field("sdf_truncation_m", sdf_truncation_m, "the 3-D SDF is clamped to ±this");
    v.group("floor_band", floor_band, "heights that block walking");
    v.field("floor_truncation_m", floor_truncation_m, "the 2-D floor field is clamped to ±this");
    v.field("discretize_rays", discretize_rays, "one ray per distinct end voxel");
    v.field("incremental", incremental, "false: recompute filter and fields in full each frame");
    v.field("full_recompute_fraction", full_recompute_fraction,
            "windows covering more of the map: full recompute");
    v.field("tile_voxels", tile_voxels, "edge of the tiles changes are grouped into");
    v.field("prior_occupied_log_odds", prior_occupied_log_odds,
            "seed map: log-odds of its occupied voxels");
    v.field("prior_free_log_odds", prior_free_log_odds, "... and of its free voxels");
  }

  // The release's settings: rays 0.8–15 m (map size and voxel are the default's).
  static StaticMapParams original_release();
  // Throws rhap::Error naming the field (non-cubic voxels, hit <= 0, miss >= 0, clamps not
  // around the threshold, threshold outside (0, 1), truncations <= 0, fraction outside [0, 1],
  // tile < 1, bad band, bad cloud params).
  void validate(const std::string& where = "static map params") const;
};

// What one update did, and the wall-clock milliseconds of each stage.
struct StaticMapUpdateReport {
  DepthCloudReport cloud;          // where the pixels went (integrate() only)
  int64_t rays = 0;                // rays traversed (after discretisation)
  int64_t rays_outside_map = 0;    // rays whose segment never enters the map
  int64_t ends_outside_map = 0;    // obstacle end points outside the map (no hit; rays clear)
  int64_t voxels_hit = 0;          // distinct voxels given a hit
  int64_t voxels_missed = 0;       // distinct voxels given a miss (and no hit)
  int64_t raw_flips = 0;           // voxels whose thresholded state flipped
  int64_t filtered_flips = 0;      // voxels whose filtered state changed (the SDF's input)
  int64_t floor_flips = 0;         // 2-D floor cells that changed
  bool sdf_full = false;           // the 3-D SDF was recomputed in full
  int64_t sdf_windows = 0;         // windows recomputed (0 when nothing changed or full)
  int64_t sdf_window_voxels = 0;   // voxels the EDT ran on (the whole map when full)
  int64_t sdf_written_voxels = 0;  // voxels written back
  bool floor_full = false;
  int64_t floor_windows = 0;
  int64_t floor_window_cells = 0;
  // "cloud" (depth image → rays; integrate() only), "raycast" (traversal and log-odds update),
  // "filter" (component filter), "sdf" (3-D SDF), "floor" (collapse and 2-D EDT).
  Timings timings;
};

// Closed-loop use: StaticMap map(params); map.seed(known_occupancy); then per RGB-D frame
// map.integrate(frame, depth_with_people_masked_to_nan) and hand the planner
// map.shared_sdf_field() and the predictor map.shared_floor_field() (new snapshots only when
// the fields changed). Not thread-safe: one thread updates and reads a map.
class StaticMap {
 public:
  explicit StaticMap(const StaticMapParams& params = {});

  // Replaces the map by a prior occupancy grid (a known scene) of the map's geometry: its occupied
  // voxels get prior_occupied_log_odds, the others prior_free_log_odds; everything is recomputed.
  // Throws rhap::Error when the geometry differs.
  StaticMapUpdateReport seed(const grid::OccupancyGrid3& prior);

  // One frame: depth (people already masked to NaN), the frame's intrinsics and camera pose.
  // Throws rhap::Error when the pose is unknown (map_T_camera empty) or not finite, the
  // intrinsics are invalid, masked_depth is not the intrinsics' size or holds negative/inf depth.
  StaticMapUpdateReport integrate(const RgbdFrame& frame, const DepthImage& masked_depth_m);
  // Same with the frame's own depth image.
  StaticMapUpdateReport integrate(const RgbdFrame& frame);
  // Rays already in the map frame (another sensor, or tests).
  StaticMapUpdateReport integrate_cloud(const DepthCloud& cloud);
  // Direct log-odds updates by linear voxel index (hit wins when a voxel is in both); for other
  // sources and tests. Throws rhap::Error on an index outside the map.
  StaticMapUpdateReport apply_observations(std::span<const int64_t> hit_voxels,
                                           std::span<const int64_t> miss_voxels);
  // Recomputes filter, SDF and floor field from the log-odds in full.
  StaticMapUpdateReport recompute_all();

  const StaticMapParams& params() const { return params_; }
  const grid::GridGeometry3& geometry() const { return params_.geometry; }
  int64_t frames() const { return frames_; }
  const grid::Grid<float, 3>& log_odds() const { return log_odds_; }
  // Thresholded occupancy before the component filter (1 = occupied).
  const grid::OccupancyGrid3& raw_occupancy() const { return raw_; }
  // Thresholded and filtered occupancy (1 = occupied): the static scene.
  const grid::OccupancyGrid3& occupancy() const { return filtered_; }
  // Truncated 3-D SDF in metres at voxel centres (see the file comment).
  const grid::Grid<float, 3>& sdf_m() const { return sdf_; }
  // A field over a copy of sdf_m() (8 MB for the default map).
  distance::GridDistanceField3 sdf_field(
      distance::Outside outside = distance::Outside::kRepel) const;
  // The same, shared: copied once per change of the SDF (or of `outside`), then handed out again
  // (for planners and composites, which hold fields by shared_ptr). Later updates never modify a
  // field already handed out.
  std::shared_ptr<const distance::GridDistanceField3> shared_sdf_field(
      distance::Outside outside = distance::Outside::kRepel);
  // Filtered occupancy collapsed over floor_band, and its truncated 2-D SDF.
  const grid::OccupancyGrid2& floor_occupancy() const { return floor_occ_; }
  const grid::Grid<float, 2>& floor_sdf_m() const { return floor_sdf_; }
  distance::GridDistanceField2 floor_field(
      distance::Outside outside = distance::Outside::kFree) const;
  std::shared_ptr<const distance::GridDistanceField2> shared_floor_field(
      distance::Outside outside = distance::Outside::kFree);

 private:
  // Applies the marked voxels' updates, then the filter and fields.
  StaticMapUpdateReport finish_update(StaticMapUpdateReport rep);
  void cast_rays(const DepthCloud& cloud, StaticMapUpdateReport* rep);
  void update_log_odds(StaticMapUpdateReport* rep);
  void filter_incremental();
  void filter_full();
  void fields_full(StaticMapUpdateReport* rep);
  void fields_incremental(StaticMapUpdateReport* rep);

  StaticMapParams params_;
  float threshold_log_odds_ = 0.0f;
  int64_t frames_ = 0;
  grid::Grid<float, 3> log_odds_;
  grid::OccupancyGrid3 raw_;
  grid::OccupancyGrid3 filtered_;
  grid::Grid<float, 3> sdf_;
  grid::OccupancyGrid2 floor_occ_;
  grid::Grid<float, 2> floor_sdf_;
  int64_t band_z0_ = 0, band_z1_ = -1;  // the band's z index range
  // Per-update scratch.
  grid::OccupancyGrid3 marks_;  // 1 = miss, 2 = hit in this update (0 outside the touched list)
  std::vector<std::vector<int64_t>> touched_;  // per thread: voxels first marked by it
  struct RayEnd {
    Vec3 q;           // end in shifted index coordinates (voxel i covers [i, i + 1))
    bool end_inside;  // the end voxel lies in the map (not marked as a miss)
  };
  std::vector<std::vector<RayEnd>> ends_;  // per thread: rays to cast
  std::vector<RayEnd> all_ends_;
  std::vector<int64_t> raw_flipped_;
  std::vector<int64_t> filtered_changed_;
  std::vector<int64_t> floor_changed_;
  grid::Grid<uint32_t, 3> fill_stamp_;  // bounded flood fill: visited when == fill_epoch_
  grid::Grid<uint32_t, 3> done_stamp_;  // filter: classified in this update when == epoch_
  uint32_t fill_epoch_ = 0, epoch_ = 0;
  std::vector<int64_t> comp_, stack_;
  DepthCloud cloud_;
  std::shared_ptr<const distance::GridDistanceField3> shared_sdf_;  // reset when sdf_ changes
  std::shared_ptr<const distance::GridDistanceField2> shared_floor_;
};

}  // namespace rhap::perception
