#include "rhap/perception/static_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "baselines/box_scene_depth.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "rhap/grid/connectivity.h"
#include "rhap/grid/occupancy.h"
#include "rhap/sim/rgbd_renderer.h"
#include "support/brute_force_edt.h"

namespace rhap::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

using test::BoxScene;
DepthImage render(const BoxScene& s, const PinholeIntrinsics& K, const Isometry3& T,
                  LabelImage* hit_id = nullptr) {
  return test::render_box_scene(s, K, T, hit_id);
}

PinholeIntrinsics camera_160x120() {
  PinholeIntrinsics K = xtion_640x480();
  K.width = 160;
  K.height = 120;
  K.fx /= 4.0;
  K.fy /= 4.0;
  K.cx = 80.0;
  K.cy = 60.0;
  return K;
}

// A 4 m × 4 m × 1.6 m map of 0.05 m voxels centred on the origin.
StaticMapParams small_params() {
  StaticMapParams p;
  const double s = 0.05;
  const Vec3i n(80, 80, 32);
  p.geometry = grid::GridGeometry3::make(
      n, Vec3(-0.5 * n.x() * s + 0.5 * s, -0.5 * n.y() * s + 0.5 * s, 0.5 * s), s);
  p.sdf_truncation_m = 0.3;
  p.floor_truncation_m = 0.4;
  return p;
}

RgbdFrame frame_of(const PinholeIntrinsics& K, const DepthImage& depth,
                   std::optional<Isometry3> pose) {
  RgbdFrame f;
  f.intrinsics = K;
  f.depth_m = depth;
  f.rgb = RgbImage(K.width, K.height, 0);
  f.map_T_camera = pose;
  return f;
}

int64_t occupied_in(const grid::OccupancyGrid3& occ, const Box3& box) {
  int64_t n = 0;
  for (int64_t i = 0; i < occ.count(); ++i) {
    if (occ[i] == 0) continue;
    const Vec3 c = occ.geometry().centre_m(occ.geometry().unravel(i));
    if ((c.array() >= box.min_m.array()).all() && (c.array() <= box.max_m.array()).all()) ++n;
  }
  return n;
}

// Every maintained output equals its full recompute from the log-odds.
void expect_consistent(const StaticMap& map) {
  const StaticMapParams& p = map.params();
  grid::OccupancyGrid3 raw(map.geometry(), 0);
  for (int64_t i = 0; i < raw.count(); ++i) {
    raw[i] =
        map.log_odds()[i] > std::log(p.occupancy_threshold / (1 - p.occupancy_threshold)) ? 1 : 0;
  }
  ASSERT_EQ(raw.values(), map.raw_occupancy().values());
  grid::ComponentFilterParams cp;
  cp.min_voxels = p.min_component_voxels;
  grid::remove_small_components(raw, cp);
  ASSERT_EQ(raw.values(), map.occupancy().values()) << "incremental filter differs";
  const grid::Grid<float, 3> sdf = truncated_signed_distance(raw, p.sdf_truncation_m);
  ASSERT_EQ(sdf.values(), map.sdf_m().values()) << "incremental SDF differs";
  const grid::OccupancyGrid2 floor = grid::collapse_height_band(raw, p.floor_band);
  ASSERT_EQ(floor.values(), map.floor_occupancy().values());
  const grid::Grid<float, 2> fsdf = truncated_signed_distance(floor, p.floor_truncation_m);
  ASSERT_EQ(fsdf.values(), map.floor_sdf_m().values()) << "incremental floor SDF differs";
}

TEST(StaticMap, TruncatedSdfMatchesBruteForce) {
  Rng rng(3);
  grid::OccupancyGrid3 occ(grid::GridGeometry3::make(Vec3i(13, 11, 7), Vec3::Zero(), 0.05), 0);
  for (int64_t i = 0; i < occ.count(); ++i) occ[i] = rng.bernoulli(0.08) ? 1 : 0;
  const double t = 0.12;
  const grid::Grid<float, 3> sdf = truncated_signed_distance(occ, t);
  const std::vector<double> oracle = test::brute_force_signed_distance(occ);
  for (int64_t i = 0; i < occ.count(); ++i) {
    EXPECT_NEAR(sdf[i], std::clamp(oracle[static_cast<size_t>(i)], -t, t), 1e-6) << i;
  }
  grid::OccupancyGrid3 aniso(
      grid::GridGeometry3::make(Vec3i(4, 4, 4), Vec3::Zero(), Vec3(0.05, 0.05, 0.1)), 0);
  EXPECT_THROW(truncated_signed_distance(aniso, 0.1), Error);
}

TEST(StaticMap, RefusesUnknownPoseAndWrongDepthSize) {
  StaticMap map(small_params());
  const PinholeIntrinsics K = camera_160x120();
  const DepthImage depth(K.width, K.height, 2.0f);
  try {
    map.integrate(frame_of(K, depth, std::nullopt));
    FAIL() << "unknown pose accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pose"), std::string::npos) << e.what();
  }
  const Isometry3 T = camera_pose_looking(Vec3(0, 0, 1), 0, 0);
  const DepthImage wrong(K.width / 2, K.height, 2.0f);
  try {
    map.integrate(frame_of(K, depth, T), wrong);
    FAIL() << "depth of the wrong size accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intrinsics"), std::string::npos) << e.what();
  }
  EXPECT_EQ(map.frames(), 0);
  grid::OccupancyGrid3 other(grid::GridGeometry3::make(Vec3i(8, 8, 8), Vec3::Zero(), 0.05), 0);
  EXPECT_THROW(map.seed(other), Error);
  StaticMapParams bad = small_params();
  bad.occupancy_threshold = 1.0;
  EXPECT_THROW(StaticMap{bad}, Error);
  const std::vector<int64_t> outside{map.geometry().count()};
  EXPECT_THROW(map.apply_observations(outside, {}), Error);
}

TEST(StaticMap, NoReturnDoesNothing) {
  StaticMap map(small_params());
  const PinholeIntrinsics K = camera_160x120();
  const Isometry3 T = camera_pose_looking(Vec3(-1.5, 0, 1), 0, 0.3);
  DepthImage depth(K.width, K.height, kNaN);
  for (int i = 0; i < K.width * K.height; i += 2) depth.data[static_cast<size_t>(i)] = 0.0f;
  const StaticMapUpdateReport r = map.integrate(frame_of(K, depth, T));
  EXPECT_EQ(r.rays, 0);
  EXPECT_EQ(r.cloud.no_return, K.width * K.height);
  EXPECT_EQ(r.voxels_hit + r.voxels_missed, 0);
  for (float l : map.log_odds().values()) ASSERT_EQ(l, 0.0f);
}

TEST(StaticMap, WallBecomesOccupiedAndFreeSpaceIsCleared) {
  StaticMap map(small_params());
  const PinholeIntrinsics K = camera_160x120();
  const Box3 wall{Vec3(1.2, -1.9, 0.0), Vec3(1.5, 1.9, 1.5)};
  const BoxScene scene{{wall}, true};
  const Isometry3 T = camera_pose_looking(Vec3(-1.0, 0.0, 1.0), 0.0, 0.2);
  const DepthImage depth = render(scene, K, T);
  StaticMapUpdateReport r;
  for (int i = 0; i < 2; ++i) r = map.integrate(frame_of(K, depth, T));
  EXPECT_EQ(r.cloud.pixels, K.width * K.height);
  EXPECT_GT(r.voxels_hit, 100);
  EXPECT_GT(r.voxels_missed, 1000);
  const int64_t on_wall =
      occupied_in(map.occupancy(), Box3{Vec3(1.15, -1.9, 0.1), Vec3(1.3, 1.9, 1.5)});
  EXPECT_GT(on_wall, 200);
  // Nothing between the camera and the wall (above the floor layer) is occupied.
  EXPECT_EQ(occupied_in(map.occupancy(), Box3{Vec3(-1.0, -1.9, 0.05), Vec3(1.1, 1.9, 1.6)}), 0);
  // Free space in front of the wall was cleared (log-odds below 0).
  const grid::GridGeometry3& g = map.geometry();
  EXPECT_LT(map.log_odds().at(g.index_of(Vec3(0.5, 0.0, 0.8))), 0.0f);
  // The SDF: ~0.3 m (truncation) at 0.5 m before the wall, ≤ 0 on its face.
  const auto field = map.sdf_field();
  EXPECT_NEAR(field.distance(Vec3(0.5, 0.0, 0.8)), 0.3, 1e-6);
  EXPECT_LE(map.sdf_m().at(g.index_of(Vec3(1.225, 0.0, 0.8))), 0.0f);
  EXPECT_GT(map.floor_occupancy().at(map.floor_occupancy().geometry().index_of(Vec2(1.225, 0.0))),
            0);
  expect_consistent(map);
}

TEST(StaticMap, FloorPointsAreNotObstacles) {
  StaticMap map(small_params());
  const PinholeIntrinsics K = camera_160x120();
  const Isometry3 T = camera_pose_looking(Vec3(-1.5, 0.0, 1.0), 0.0, 0.7);  // looking down
  const BoxScene scene{{}, true};
  const DepthImage depth = render(scene, K, T);
  StaticMapUpdateReport r;
  for (int i = 0; i < 3; ++i) r = map.integrate(frame_of(K, depth, T));
  EXPECT_GT(r.cloud.floor, K.width * K.height / 2);
  EXPECT_EQ(r.cloud.obstacles, 0);
  EXPECT_EQ(r.voxels_hit, 0);
  EXPECT_GT(r.voxels_missed, 100);
  EXPECT_EQ(grid::count_occupied(map.occupancy()), 0);
  EXPECT_EQ(grid::count_occupied(map.raw_occupancy()), 0);
}

TEST(StaticMap, PersonMaskedPixelsLeaveNoVoxel) {
  const PinholeIntrinsics K = camera_160x120();
  const Box3 wall{Vec3(1.6, -1.9, 0.0), Vec3(1.9, 1.9, 1.5)};
  const Box3 person{Vec3(0.2, -0.25, 0.0), Vec3(0.5, 0.25, 1.7)};
  const BoxScene scene{{wall, person}, true};
  const Isometry3 T = camera_pose_looking(Vec3(-1.2, 0.0, 1.0), 0.0, 0.15);
  LabelImage ids;
  const DepthImage depth = render(scene, K, T, &ids);
  DepthImage masked = depth;
  int64_t person_px = 0;
  for (size_t i = 0; i < masked.data.size(); ++i) {
    if (ids.data[i] == 3) {
      masked.data[i] = kNaN;
      ++person_px;
    }
  }
  ASSERT_GT(person_px, 100);
  StaticMap unmasked(small_params()), map(small_params());
  for (int i = 0; i < 2; ++i) {
    unmasked.integrate(frame_of(K, depth, T));
    map.integrate(frame_of(K, depth, T), masked);
  }
  const Box3 around{person.min_m - Vec3::Constant(0.06), person.max_m + Vec3::Constant(0.06)};
  EXPECT_GT(occupied_in(unmasked.occupancy(), around), 50);  // the test sees the person
  EXPECT_EQ(occupied_in(map.raw_occupancy(), around), 0);
  EXPECT_GT(occupied_in(map.occupancy(), Box3{Vec3(1.55, -1.9, 0.1), Vec3(1.7, 1.9, 1.5)}), 100);
}

TEST(StaticMap, RayClearingRemovesAVoxelSeenThrough) {
  StaticMapParams p = small_params();
  StaticMap map(p);
  // Prior: a wall at x ≈ 1.7 and a pillar at x ≈ 0.5 that has since been moved away.
  grid::OccupancyGrid3 prior(p.geometry, 0);
  const Box3 wall{Vec3(1.6, -1.9, 0.0), Vec3(1.9, 1.9, 1.5)};
  const Box3 pillar{Vec3(0.4, -0.2, 0.1), Vec3(0.6, 0.2, 1.2)};
  grid::mark_box(prior, wall);
  grid::mark_box(prior, pillar);
  map.seed(prior);
  ASSERT_GT(occupied_in(map.occupancy(), pillar), 50);
  EXPECT_LT(map.sdf_field().distance(Vec3(0.5, 0.0, 0.6)), 0.0);
  const PinholeIntrinsics K = camera_160x120();
  const Isometry3 T = camera_pose_looking(Vec3(-1.2, 0.0, 0.8), 0.0, 0.05);
  const DepthImage depth = render(BoxScene{{wall}, true}, K, T);  // the pillar is gone
  for (int i = 0; i < 8; ++i) map.integrate(frame_of(K, depth, T));
  EXPECT_EQ(occupied_in(map.occupancy(), pillar), 0);
  EXPECT_GT(map.sdf_field().distance(Vec3(0.5, 0.0, 0.6)), 0.25);
  EXPECT_GT(occupied_in(map.occupancy(), wall), 100);
  expect_consistent(map);
}

TEST(StaticMap, ReturnsBeyondMaxRangeClearWithoutAHit) {
  StaticMapParams p = small_params();
  p.cloud.max_range_m = 1.5;
  StaticMap map(p);
  const PinholeIntrinsics K = camera_160x120();
  const Box3 wall{Vec3(1.2, -3.0, 0.0), Vec3(1.5, 3.0, 3.0)};  // fills the view
  const Isometry3 T = camera_pose_looking(Vec3(-1.0, 0.0, 1.0), 0.0, 0.0);
  const DepthImage depth = render(BoxScene{{wall}, false}, K, T);
  const StaticMapUpdateReport r = map.integrate(frame_of(K, depth, T));
  EXPECT_EQ(r.cloud.beyond_max, K.width * K.height);
  EXPECT_EQ(r.voxels_hit, 0);
  const grid::GridGeometry3& g = map.geometry();
  EXPECT_LT(map.log_odds().at(g.index_of(Vec3(0.3, 0.0, 1.0))), 0.0f);    // 1.3 m: cleared
  EXPECT_EQ(map.log_odds().at(g.index_of(Vec3(0.8, 0.0, 1.0))), 0.0f);    // 1.8 m: untouched
  EXPECT_EQ(map.log_odds().at(g.index_of(Vec3(1.225, 0.0, 1.0))), 0.0f);  // the wall: no hit
}

// Random blobs of hits and misses: after every update the incremental filter, SDF and floor field
// equal their full recompute (exactly), and windows (not only full recomputes) were exercised.
TEST(StaticMap, IncrementalEqualsFullRecomputeOnRandomUpdates) {
  StaticMapParams p;
  p.geometry = grid::GridGeometry3::make(Vec3i(48, 40, 14), Vec3(0.0, 0.0, 0.025), 0.05);
  p.sdf_truncation_m = 0.12;
  p.floor_truncation_m = 0.2;
  p.hit_log_odds = 1.2f;    // one hit occupies
  p.miss_log_odds = -1.5f;  // one or two misses free
  p.full_recompute_fraction = 0.9;
  p.tile_voxels = 4;
  p.floor_band = {0.1, 0.5};
  StaticMap map(p);
  Rng rng(11);
  const grid::GridGeometry3& g = map.geometry();
  int64_t windowed = 0, full = 0, flips = 0;
  for (int step = 0; step < 60; ++step) {
    std::vector<int64_t> hits, misses;
    const int blobs = static_cast<int>(rng.integer(1, 6));
    for (int b = 0; b < blobs; ++b) {
      const Vec3i c(rng.integer(0, g.size.x() - 1), rng.integer(0, g.size.y() - 1),
                    rng.integer(0, g.size.z() - 1));
      const int n = static_cast<int>(rng.integer(1, 12));
      const bool hit = rng.bernoulli(0.6);
      Vec3i q = c;
      for (int k = 0; k < n; ++k) {
        for (int a = 0; a < 3; ++a) {
          q[a] = std::clamp<int64_t>(q[a] + rng.integer(-1, 1), 0, g.size[a] - 1);
        }
        (hit ? hits : misses).push_back(g.linear(q));
      }
    }
    const StaticMapUpdateReport r = map.apply_observations(hits, misses);
    flips += r.filtered_flips;
    if (r.sdf_windows > 0) (r.sdf_full ? full : windowed) += 1;
    expect_consistent(map);
    if (HasFatalFailure()) {
      ADD_FAILURE() << "at step " << step;
      return;
    }
  }
  EXPECT_GT(windowed, 10);
  EXPECT_GT(flips, 100);
}

// Frames from random poses in a random box scene: an incremental map and a full-recompute map
// agree exactly, frame by frame.
TEST(StaticMap, IncrementalEqualsFullRecomputeOnFrames) {
  StaticMapParams p = small_params();
  p.full_recompute_fraction = 1.0;
  StaticMap inc(p);
  p.incremental = false;
  StaticMap full(p);
  Rng rng(5);
  BoxScene scene;
  for (int i = 0; i < 6; ++i) {
    const Vec3 lo(rng.uniform(-1.8, 1.5), rng.uniform(-1.8, 1.5), 0.0);
    const Vec3 size(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.1, 1.4));
    scene.boxes.push_back(Box3{lo, lo + size});
  }
  grid::OccupancyGrid3 prior(p.geometry, 0);
  grid::mark_box(prior, Box3{Vec3(-0.2, -0.2, 0.2), Vec3(0.1, 0.1, 0.5)});  // not in view
  inc.seed(prior);
  full.seed(prior);
  const PinholeIntrinsics K = camera_160x120();
  for (int f = 0; f < 12; ++f) {
    const Isometry3 T = camera_pose_looking(
        Vec3(rng.uniform(-1.9, 1.9), rng.uniform(-1.9, 1.9), rng.uniform(0.6, 1.3)),
        rng.uniform(-M_PI, M_PI), rng.uniform(0.0, 0.6));
    const DepthImage depth = render(scene, K, T);
    const StaticMapUpdateReport ri = inc.integrate(frame_of(K, depth, T));
    const StaticMapUpdateReport rf = full.integrate(frame_of(K, depth, T));
    EXPECT_EQ(ri.voxels_hit, rf.voxels_hit);
    EXPECT_TRUE(rf.sdf_full);
    ASSERT_EQ(inc.log_odds().values(), full.log_odds().values());
    ASSERT_EQ(inc.occupancy().values(), full.occupancy().values()) << "frame " << f;
    ASSERT_EQ(inc.sdf_m().values(), full.sdf_m().values()) << "frame " << f;
    ASSERT_EQ(inc.floor_sdf_m().values(), full.floor_sdf_m().values()) << "frame " << f;
  }
  expect_consistent(inc);
}

// The map does not depend on the thread count (ray casting marks voxels in any order).
TEST(StaticMap, SameMapForAnyThreadCount) {
  const PinholeIntrinsics K = camera_160x120();
  BoxScene scene;
  scene.boxes = {Box3{Vec3(1.0, -1.9, 0.0), Vec3(1.3, 1.9, 1.4)},
                 Box3{Vec3(0.2, 0.3, 0.0), Vec3(0.5, 0.6, 0.9)}};
  std::vector<grid::Grid<float, 3>> sdfs;
  std::vector<grid::Grid<float, 3>> log_odds;
  for (int threads : {1, 2, 3}) {
    ScopedThreads st(threads);
    StaticMap map(small_params());
    for (int f = 0; f < 3; ++f) {
      const Isometry3 T = camera_pose_looking(Vec3(-1.5, -0.3 + 0.3 * f, 1.0), 0.1 * f, 0.3);
      map.integrate(frame_of(K, render(scene, K, T), T));
    }
    sdfs.push_back(map.sdf_m());
    log_odds.push_back(map.log_odds());
  }
  for (size_t i = 1; i < sdfs.size(); ++i) {
    EXPECT_EQ(log_odds[i].values(), log_odds[0].values());
    EXPECT_EQ(sdfs[i].values(), sdfs[0].values());
  }
}

// Exact (not discretised) rays: the same guarantees.
TEST(StaticMap, ExactRaysIncrementalEqualsFull) {
  StaticMapParams p = small_params();
  p.discretize_rays = false;
  StaticMap map(p);
  const PinholeIntrinsics K = camera_160x120();
  const BoxScene scene{{Box3{Vec3(1.0, -1.9, 0.0), Vec3(1.3, 1.9, 1.4)}}, true};
  for (int f = 0; f < 3; ++f) {
    const Isometry3 T = camera_pose_looking(Vec3(-1.5, 0.2 * f, 1.0), -0.1 * f, 0.3);
    const StaticMapUpdateReport r = map.integrate(frame_of(K, render(scene, K, T), T));
    EXPECT_EQ(r.rays, r.cloud.obstacles + r.cloud.floor + r.cloud.beyond_max);
    expect_consistent(map);
  }
  EXPECT_GT(occupied_in(map.occupancy(), Box3{Vec3(0.95, -1.9, 0.1), Vec3(1.1, 1.9, 1.4)}), 100);
}

// Frames of sim's renderer (Kinect-like noise, dropouts, a walking person masked by the truth
// labels): the person leaves no voxel, the walls are mapped, the incremental fields stay exact.
TEST(StaticMap, NoisyRenderedFramesWithAMaskedPerson) {
  sim::RenderWorld world;
  const sim::Material grey{sim::rgb255(150, 150, 150)};
  world.add_box(Box3{Vec3(1.5, -1.9, 0.0), Vec3(1.8, 1.9, 1.5)}, grey);
  world.add_box(Box3{Vec3(-1.9, 1.5, 0.0), Vec3(1.8, 1.8, 1.5)}, grey);
  const PinholeIntrinsics K = camera_160x120();
  StaticMap map(small_params()), unmasked(small_params());
  for (int f = 0; f < 10; ++f) {
    sim::RenderPerson person;
    person.id = 0;
    person.position_m = Vec2(0.6, -0.8 + 0.02 * f);  // slow: 0.2 m/s at 10 Hz
    person.heading_rad = M_PI / 2;
    person.speed_mps = 0.2;
    person.gait_phase_rad = 0.15 * f;
    const Isometry3 T = camera_pose_looking(Vec3(-1.2, 0.0, 1.0), 0.1, 0.25);
    const RgbdFrame frame = sim::render(world, {person}, K, T, 0.1 * f, {}, 100 + f);
    DepthImage masked = frame.depth_m;
    for (size_t i = 0; i < masked.data.size(); ++i) {
      if (frame.truth_instances.data[i] != 0) masked.data[i] = kNaN;
    }
    map.integrate(frame, masked);
    unmasked.integrate(frame);
  }
  expect_consistent(map);
  // Nothing occupied where the person walked (x ∈ [0.2, 1.0], y ∈ [-1.2, 0.5]); without the
  // mask the person leaves voxels there.
  const Box3 walked{Vec3(0.2, -1.2, 0.05), Vec3(1.0, 0.5, 2.0)};
  EXPECT_EQ(occupied_in(map.occupancy(), walked), 0);
  EXPECT_GT(occupied_in(unmasked.occupancy(), walked), 20);
  EXPECT_GT(occupied_in(map.occupancy(), Box3{Vec3(1.4, -1.9, 0.1), Vec3(1.7, 1.4, 1.5)}), 200);
}

TEST(StaticMap, SharedFieldsAreSnapshots) {
  StaticMap map(small_params());
  const auto a = map.shared_sdf_field();
  const auto fa = map.shared_floor_field();
  EXPECT_EQ(a, map.shared_sdf_field());  // nothing changed: the same snapshot
  const Vec3 p(0.5, 0.0, 0.6);
  const double d_max = map.params().sdf_truncation_m;
  EXPECT_NEAR(a->distance(p), d_max, 1e-6);  // an empty map reads d_max everywhere
  const grid::GridGeometry3& g = map.geometry();
  const std::vector<int64_t> hit{g.linear(g.index_of(p))};
  for (int i = 0; i < 2; ++i) map.apply_observations(hit, {});  // one voxel: filtered away
  EXPECT_EQ(a, map.shared_sdf_field());
  std::vector<int64_t> block;
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      for (int dz = 0; dz < 2; ++dz) block.push_back(g.linear(g.index_of(p) + Vec3i(dx, dy, dz)));
  for (int i = 0; i < 2; ++i) map.apply_observations(block, {});
  const auto b = map.shared_sdf_field();
  EXPECT_NE(a, b);
  EXPECT_LT(b->distance(g.centre_m(g.index_of(p))), 0.0);  // at an occupied voxel centre
  EXPECT_NEAR(a->distance(p), d_max, 1e-6);                // the old snapshot is unchanged
  EXPECT_NE(fa, map.shared_floor_field());
  EXPECT_NE(map.shared_sdf_field(distance::Outside::kFree)->outside(), b->outside());
}

// A camera outside the map looking in: rays are clipped to the map box, ends outside are
// counted; a filter that keeps everything (min_component_voxels 1) keeps every raw voxel.
TEST(StaticMap, CameraOutsideTheMapAndNoFilter) {
  StaticMapParams p = small_params();
  p.min_component_voxels = 1;
  p.cloud.max_range_m = 8.0;
  StaticMap map(p);
  const PinholeIntrinsics K = camera_160x120();
  const Box3 wall{Vec3(1.0, -3.0, 0.0), Vec3(1.3, 3.0, 3.0)};
  const Box3 far_wall{Vec3(4.0, -8.0, 0.0), Vec3(4.3, 8.0, 3.0)};  // beyond the map's x edge
  const Isometry3 T = camera_pose_looking(Vec3(-3.0, 0.0, 1.0), 0.0, 0.0);  // map: x ∈ [-2, 2]
  StaticMapUpdateReport r;
  for (int i = 0; i < 2; ++i) {
    r = map.integrate(frame_of(K, render(BoxScene{{wall, far_wall}, true}, K, T), T));
    expect_consistent(map);
  }
  EXPECT_GT(r.voxels_hit, 100);
  EXPECT_GT(r.ends_outside_map, 1000);  // the far wall: its rays clear up to the map's edge
  EXPECT_GT(occupied_in(map.occupancy(), Box3{Vec3(0.95, -1.9, 0.1), Vec3(1.1, 1.9, 1.5)}), 100);
  EXPECT_EQ(map.occupancy().values(), map.raw_occupancy().values());
  // Free space between the map's edge and the wall was cleared.
  EXPECT_LT(map.log_odds().at(map.geometry().index_of(Vec3(-1.5, 0.0, 1.0))), 0.0f);
}

}  // namespace
}  // namespace rhap::perception
