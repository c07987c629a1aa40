#include "rhap/perception/static_map.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/grid/connectivity.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace rhap::perception {

namespace {

// Amanatides & Woo: the voxels the segment qo → qe (shifted index coordinates: voxel i covers
// [i, i + 1) on each axis) passes through inside the map, in order, each handed to miss(l) (l the
// linear index) — up to but not including qe's voxel when end_inside. False when the segment
// misses the map. Scalar state (no array indexed by the axis, so it stays in registers); ties
// between axes go to the later axis, as in the textbook loop.
template <class Miss>
bool traverse_ray(const Vec3& qo, const Vec3& qe, bool end_inside, const Vec3i& size, Miss&& miss) {
  const int64_t nx = size.x(), ny = size.y(), nz = size.z();
  const Vec3 n = size.cast<double>();
  const Vec3 d = qe - qo;
  // Clip the segment qo + t·d, t in [0, 1], to the box [0, n).
  double t0 = 0.0, t1 = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (qo[a] < 0.0 || qo[a] >= n[a]) return false;
      continue;
    }
    double ta = -qo[a] / d[a], tb = (n[a] - qo[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return false;
  int64_t idx[3], step[3];
  double t_max[3], t_delta[3];
  int64_t guard = 3;
  for (int a = 0; a < 3; ++a) {
    const double qs = qo[a] + t0 * d[a];
    idx[a] = std::clamp<int64_t>(static_cast<int64_t>(std::floor(qs)), 0, size[a] - 1);
    const double qf = qo[a] + t1 * d[a];
    const int64_t last = std::clamp<int64_t>(static_cast<int64_t>(std::floor(qf)), 0, size[a] - 1);
    guard += std::abs(last - idx[a]);
    if (d[a] > 0.0) {
      step[a] = 1;
      t_max[a] = (static_cast<double>(idx[a] + 1) - qo[a]) / d[a];
      t_delta[a] = 1.0 / d[a];
    } else if (d[a] < 0.0) {
      step[a] = -1;
      t_max[a] = (static_cast<double>(idx[a]) - qo[a]) / d[a];
      t_delta[a] = -1.0 / d[a];
    } else {
      step[a] = 0;
      t_max[a] = std::numeric_limits<double>::infinity();
      t_delta[a] = std::numeric_limits<double>::infinity();
    }
  }
  const int64_t end[3] = {static_cast<int64_t>(std::floor(qe.x())),
                          static_cast<int64_t>(std::floor(qe.y())),
                          static_cast<int64_t>(std::floor(qe.z()))};
  const int64_t end_l = end_inside ? end[0] + nx * (end[1] + ny * end[2]) : -1;
  int64_t l = idx[0] + nx * (idx[1] + ny * idx[2]);
  int64_t ix = idx[0], iy = idx[1], iz = idx[2];
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const int64_t sx = step[0], sy = step[1], sz = step[2];
  const int64_t lx = sx, ly = sy * nx, lz = sz * nx * ny;
  for (int64_t k = 0; k <= guard; ++k) {
    if (l == end_l) break;
    miss(l);
    if (tx < ty && tx < tz) {
      if (tx > t1) break;
      ix += sx;
      if (static_cast<uint64_t>(ix) >= static_cast<uint64_t>(nx)) break;
      l += lx;
      tx += t_delta[0];
    } else if (!(tx < ty) && ty < tz) {
      if (ty > t1) break;
      iy += sy;
      if (static_cast<uint64_t>(iy) >= static_cast<uint64_t>(ny)) break;
      l += ly;
      ty += t_delta[1];
    } else {
      if (tz > t1) break;
      iz += sz;
      if (static_cast<uint64_t>(iz) >= static_cast<uint64_t>(nz)) break;
      l += lz;
      tz += t_delta[2];
    }
  }
  return true;
}

}  // namespace

grid::GridGeometry3 default_static_map_geometry() {
  const double s = 0.05;
  const Vec3i n(256, 256, 32);
  const Vec3 origin(-0.5 * n.x() * s + 0.5 * s, -0.5 * n.y() * s + 0.5 * s, 0.5 * s);
  return grid::GridGeometry3::make(n, origin, s, "default static map geometry");
}

StaticMapParams StaticMapParams::original_release() {
  StaticMapParams p;
  p.cloud = DepthCloudParams::original_release();
  return p;
}

void StaticMapParams::validate(const std::string& where) const {
  geometry.validate(where + ": geometry");
  check(geometry.voxel_size_m.x() == geometry.voxel_size_m.y() &&
            geometry.voxel_size_m.x() == geometry.voxel_size_m.z(),
        where, "voxels must be cubic (one voxel_size_m on every axis)");
  cloud.validate(where + ": cloud");
  check(std::isfinite(hit_log_odds) && hit_log_odds > 0.0f, where,
        "hit_log_odds = " + format_number(hit_log_odds) + " must be finite and > 0");
  check(std::isfinite(miss_log_odds) && miss_log_odds < 0.0f, where,
        "miss_log_odds = " + format_number(miss_log_odds) + " must be finite and < 0");
  check(occupancy_threshold > 0.0 && occupancy_threshold < 1.0, where,
        "occupancy_threshold = " + format_number(occupancy_threshold) + " must lie in (0, 1)");
  const double thr = std::log(occupancy_threshold / (1.0 - occupancy_threshold));
  check(std::isfinite(clamp_min_log_odds) && std::isfinite(clamp_max_log_odds) &&
            clamp_min_log_odds < thr && clamp_max_log_odds > thr,
        where,
        "clamp_min_log_odds = " + format_number(clamp_min_log_odds) +
            " and clamp_max_log_odds = " + format_number(clamp_max_log_odds) +
            " must be finite and lie below and above the threshold's log-odds " +
            format_number(thr));
  check(min_component_voxels >= 0, where, "min_component_voxels must be >= 0");
  check_positive(sdf_truncation_m, where, "sdf_truncation_m");
  check_positive(floor_truncation_m, where, "floor_truncation_m");
  check(full_recompute_fraction >= 0.0 && full_recompute_fraction <= 1.0, where,
        "full_recompute_fraction = " + format_number(full_recompute_fraction) +
            " must lie in [0, 1]");
  check(tile_voxels >= 1, where, "tile_voxels must be >= 1");
  check(std::isfinite(floor_band.z_min_m) && std::isfinite(floor_band.z_max_m) &&
            floor_band.z_min_m <= floor_band.z_max_m,
        where, "floor_band needs finite z_min_m <= z_max_m");
  check(std::isfinite(prior_occupied_log_odds) && std::isfinite(prior_free_log_odds), where,
        "prior log-odds must be finite");
}

namespace {

// Index range [z0, z1] of the voxel centres inside the band (as collapse_height_band counts them).
void band_range(const grid::GridGeometry3& g, const grid::HeightBand& band, int64_t* z0,
                int64_t* z1) {
  *z0 = std::max<int64_t>(
      0,
      static_cast<int64_t>(std::ceil((band.z_min_m - g.origin_m.z()) / g.voxel_size_m.z() - 1e-9)));
  *z1 = std::min<int64_t>(
      g.size.z() - 1, static_cast<int64_t>(
                          std::floor((band.z_max_m - g.origin_m.z()) / g.voxel_size_m.z() + 1e-9)));
}

// Linear-index offsets of the 26 neighbours, with their per-axis offsets.
struct Neighbours {
  int dx[26], dy[26], dz[26];
  int64_t dl[26];
  explicit Neighbours(const grid::GridGeometry3& g) {
    int k = 0;
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          if (x == 0 && y == 0 && z == 0) continue;
          dx[k] = x;
          dy[k] = y;
          dz[k] = z;
          dl[k] = x + g.size.x() * (y + g.size.y() * z);
          ++k;
        }
  }
};

}  // namespace

StaticMap::StaticMap(const StaticMapParams& params) : params_(params) {
  params_.validate("StaticMap");
  threshold_log_odds_ = static_cast<float>(
      std::log(params_.occupancy_threshold / (1.0 - params_.occupancy_threshold)));
  const grid::GridGeometry3& g = params_.geometry;
  log_odds_ = grid::Grid<float, 3>(g, 0.0f);
  raw_ = grid::OccupancyGrid3(g, 0);
  filtered_ = grid::OccupancyGrid3(g, 0);
  marks_ = grid::OccupancyGrid3(g, 0);
  fill_stamp_ = grid::Grid<uint32_t, 3>(g, 0);
  done_stamp_ = grid::Grid<uint32_t, 3>(g, 0);
  floor_occ_ = grid::OccupancyGrid2(grid::floor_geometry(g), 0);
  band_range(g, params_.floor_band, &band_z0_, &band_z1_);
  check(band_z0_ <= band_z1_, "StaticMap",
        "floor_band [" + format_number(params_.floor_band.z_min_m) + ", " +
            format_number(params_.floor_band.z_max_m) +
            "] m contains no voxel centre of the map (" + describe(g) + ")");
  recompute_all();
}

StaticMapUpdateReport StaticMap::seed(const grid::OccupancyGrid3& prior) {
  check(prior.geometry() == params_.geometry, "StaticMap::seed",
        "prior grid is " + describe(prior.geometry()) + " but the map is " +
            describe(params_.geometry) + "; they must match");
  for (int64_t i = 0; i < prior.count(); ++i) {
    log_odds_[i] = prior[i] != 0 ? params_.prior_occupied_log_odds : params_.prior_free_log_odds;
    raw_[i] = log_odds_[i] > threshold_log_odds_ ? 1 : 0;
  }
  return recompute_all();
}

StaticMapUpdateReport StaticMap::recompute_all() {
  Stopwatch total;
  StaticMapUpdateReport rep;
  for (int64_t i = 0; i < raw_.count(); ++i) raw_[i] = log_odds_[i] > threshold_log_odds_ ? 1 : 0;
  Stopwatch sw;
  filter_full();
  rep.timings.add("filter", sw.elapsed_ms());
  fields_full(&rep);
  rep.timings.set_total_ms(total.elapsed_ms());
  return rep;
}

StaticMapUpdateReport StaticMap::integrate(const RgbdFrame& frame) {
  return integrate(frame, frame.depth_m);
}

StaticMapUpdateReport StaticMap::integrate(const RgbdFrame& frame,
                                           const DepthImage& masked_depth_m) {
  const std::string where =
      "StaticMap::integrate (frame at t = " + format_number(frame.depth_stamp_s) + " s)";
  check(frame.map_T_camera.has_value(), where,
        "the camera pose (map_T_camera) is unknown; a map update needs it");
  Stopwatch sw;
  try {
    depth_to_cloud(masked_depth_m, frame.intrinsics, *frame.map_T_camera, params_.cloud, &cloud_);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  const double cloud_ms = sw.elapsed_ms();
  StaticMapUpdateReport rep = integrate_cloud(cloud_);
  rep.cloud = cloud_.report;
  Timings t;  // the cloud stage first, in the order the stages ran
  t.add("cloud", cloud_ms);
  t.add_all(rep.timings);
  t.set_total_ms(rep.timings.total_ms() + cloud_ms);
  rep.timings = std::move(t);
  return rep;
}

StaticMapUpdateReport StaticMap::integrate_cloud(const DepthCloud& cloud) {
  check(cloud.origin_m.allFinite(), "StaticMap::integrate_cloud", "ray origin must be finite");
  Stopwatch total;
  StaticMapUpdateReport rep;
  Stopwatch sw;
  cast_rays(cloud, &rep);
  update_log_odds(&rep);
  rep.timings.add("raycast", sw.elapsed_ms());
  rep = finish_update(rep);
  rep.timings.set_total_ms(total.elapsed_ms());
  return rep;
}

StaticMapUpdateReport StaticMap::apply_observations(std::span<const int64_t> hit_voxels,
                                                    std::span<const int64_t> miss_voxels) {
  Stopwatch total;
  StaticMapUpdateReport rep;
  Stopwatch sw;
  const int64_t n = marks_.count();
  touched_.resize(1);
  touched_[0].clear();
  for (int pass = 0; pass < 2; ++pass) {
    for (int64_t l : pass == 0 ? miss_voxels : hit_voxels) {
      if (l < 0 || l >= n) {
        for (int64_t t : touched_[0]) marks_[t] = 0;
        touched_[0].clear();
        throw Error("StaticMap::apply_observations: voxel index " + std::to_string(l) +
                    " is outside the map (allowed 0 … " + std::to_string(n - 1) + ")");
      }
      if (marks_[l] == 0) touched_[0].push_back(l);
      marks_[l] |= pass == 0 ? 1 : 2;
    }
  }
  update_log_odds(&rep);
  rep.timings.add("raycast", sw.elapsed_ms());
  rep = finish_update(rep);
  rep.timings.set_total_ms(total.elapsed_ms());
  return rep;
}

void StaticMap::cast_rays(const DepthCloud& cloud, StaticMapUpdateReport* rep) {
  const grid::GridGeometry3& g = params_.geometry;
  const double s = g.voxel_size_m.x();
  const Vec3 corner = g.min_corner_m();
  const int64_t nx = g.size.x(), ny = g.size.y(), nz = g.size.z();
  const Vec3 qo = (cloud.origin_m - corner) / s;  // shifted index: voxel i covers [i, i + 1)
  const int64_t n_obs = static_cast<int64_t>(cloud.obstacle_m.size());
  const int64_t n_all = n_obs + static_cast<int64_t>(cloud.clear_m.size());
  const bool discretize = params_.discretize_rays;
  const int threads = num_threads();
  touched_.resize(static_cast<size_t>(threads));
  for (auto& t : touched_) t.clear();
  ends_.resize(static_cast<size_t>(threads));
  uint8_t* marks = marks_.data();
  constexpr uint8_t kMiss = 1, kHit = 2, kClearEnd = 4;
  int64_t outside = 0, ends_outside = 0, cast = 0;
#pragma omp parallel num_threads(threads) reduction(+ : outside, ends_outside, cast)
  {
#ifdef _OPENMP
    const size_t tid = static_cast<size_t>(omp_get_thread_num());
#else
    const size_t tid = 0;
#endif
    std::vector<int64_t>& mine = touched_[tid];
    std::vector<RayEnd>& ends = ends_[tid];
    ends.clear();
    std::unordered_set<uint64_t> seen;  // outside end voxels already given a ray
    // Sets `bit`; true when this call set it (first in this update).
    const auto mark = [&](int64_t l, uint8_t bit) {
      std::atomic_ref<uint8_t> m(marks[l]);
      if ((m.load(std::memory_order_relaxed) & bit) != 0) return false;
      const uint8_t old = m.fetch_or(bit, std::memory_order_relaxed);
      if (old == 0) mine.push_back(l);
      return (old & bit) == 0;
    };
    // Phase 1: end points. With discretisation one ray per distinct end voxel (to its centre);
    // ends outside the map always keep their own ray.
#pragma omp for schedule(static)
    for (int64_t i = 0; i < n_all; ++i) {
      const bool is_hit = i < n_obs;
      const Vec3& e_m = is_hit ? cloud.obstacle_m[static_cast<size_t>(i)]
                               : cloud.clear_m[static_cast<size_t>(i - n_obs)];
      const Vec3 qe = (e_m - corner) / s;
      const int64_t ex = static_cast<int64_t>(std::floor(qe.x()));
      const int64_t ey = static_cast<int64_t>(std::floor(qe.y()));
      int64_t ez = static_cast<int64_t>(std::floor(qe.z()));
      // A floor point just below the map's bottom (rounding, noise) ends in the bottom layer's
      // voxel, which a clearing ray leaves untouched either way.
      if (!is_hit && ez == -1) ez = 0;
      const bool inside = ex >= 0 && ey >= 0 && ez >= 0 && ex < nx && ey < ny && ez < nz;
      if (!inside) {
        if (is_hit) ++ends_outside;
        if (discretize) {
          // One ray per distinct outside voxel too (per thread; a duplicate across threads only
          // repeats idempotent misses). 21 bits per axis, offset so that negatives fit.
          constexpr int64_t kOff = int64_t{1} << 20, kMask = (int64_t{1} << 21) - 1;
          const uint64_t key =
              static_cast<uint64_t>(((ex + kOff) & kMask) | (((ey + kOff) & kMask) << 21) |
                                    (((ez + kOff) & kMask) << 42));
          if (!seen.insert(key).second) continue;
          ends.push_back({Vec3(ex + 0.5, ey + 0.5, ez + 0.5), false});
        } else {
          ends.push_back({qe, false});
        }
        continue;
      }
      const int64_t l = ex + nx * (ey + ny * ez);
      if (is_hit) {
        if (!mark(l, kHit) && discretize) continue;
      } else if (discretize && !mark(l, kClearEnd)) {
        continue;
      }
      ends.push_back({discretize ? Vec3(ex + 0.5, ey + 0.5, ez + 0.5) : qe, true});
    }
    // Phase 2: traverse the rays (Amanatides & Woo), marking misses before the end voxel.
#pragma omp single
    {
      all_ends_.clear();
      for (const auto& e : ends_) all_ends_.insert(all_ends_.end(), e.begin(), e.end());
    }
    const int64_t n_rays = static_cast<int64_t>(all_ends_.size());
#pragma omp for schedule(dynamic, 256)
    for (int64_t r = 0; r < n_rays; ++r) {
      const RayEnd& re = all_ends_[static_cast<size_t>(r)];
      ++cast;
      if (!traverse_ray(qo, re.q, re.end_inside, g.size, [&](int64_t l) { mark(l, kMiss); }))
        ++outside;
    }
  }
  rep->rays += cast;
  rep->rays_outside_map += outside;
  rep->ends_outside_map += ends_outside;
}

void StaticMap::update_log_odds(StaticMapUpdateReport* rep) {
  raw_flipped_.clear();
  const float lo = params_.clamp_min_log_odds, hi = params_.clamp_max_log_odds;
  for (auto& list : touched_) {
    for (int64_t l : list) {
      const uint8_t m = marks_[l];
      marks_[l] = 0;
      float v = log_odds_[l];
      if (m & 2) {
        ++rep->voxels_hit;
        v += params_.hit_log_odds;
      } else if (m & 1) {
        ++rep->voxels_missed;
        v += params_.miss_log_odds;
      } else {
        continue;  // only a de-duplication mark (the end of a clearing ray)
      }
      v = std::clamp(v, lo, hi);
      log_odds_[l] = v;
      const uint8_t occ = v > threshold_log_odds_ ? 1 : 0;
      if (occ != raw_[l]) {
        raw_[l] = occ;
        raw_flipped_.push_back(l);
      }
    }
    list.clear();
  }
  rep->raw_flips = static_cast<int64_t>(raw_flipped_.size());
}

StaticMapUpdateReport StaticMap::finish_update(StaticMapUpdateReport rep) {
  ++frames_;
  Stopwatch sw;
  if (params_.incremental) {
    filter_incremental();
    rep.timings.add("filter", sw.elapsed_ms());
    rep.filtered_flips = static_cast<int64_t>(filtered_changed_.size());
    fields_incremental(&rep);
  } else {
    filter_full();
    rep.timings.add("filter", sw.elapsed_ms());
    fields_full(&rep);
  }
  return rep;
}

void StaticMap::filter_full() {
  filtered_.values() = raw_.values();
  grid::ComponentFilterParams cp;
  cp.min_voxels = params_.min_component_voxels;
  grid::remove_small_components(filtered_, cp);
  filtered_changed_.clear();
}

void StaticMap::filter_incremental() {
  filtered_changed_.clear();
  const int64_t min_n = params_.min_component_voxels;
  const auto set = [&](int64_t l, uint8_t v) {
    if (filtered_[l] != v) {
      filtered_[l] = v;
      filtered_changed_.push_back(l);
    }
  };
  if (min_n <= 1) {
    for (int64_t l : raw_flipped_) set(l, raw_[l]);
    return;
  }
  const grid::GridGeometry3& g = params_.geometry;
  const int64_t nx = g.size.x(), ny = g.size.y(), nz = g.size.z();
  const Neighbours nb(g);
  // Calls f(neighbour linear index) for the in-grid 26-neighbours of l.
  const auto for_neighbours = [&](int64_t l, auto&& f) {
    const int64_t x = l % nx, y = (l / nx) % ny, z = l / (nx * ny);
    for (int k = 0; k < 26; ++k) {
      const int64_t xx = x + nb.dx[k], yy = y + nb.dy[k], zz = z + nb.dz[k];
      if (xx < 0 || yy < 0 || zz < 0 || xx >= nx || yy >= ny || zz >= nz) continue;
      f(l + nb.dl[k]);
    }
  };
  if (++epoch_ == 0) {  // wrapped: restart the stamps
    done_stamp_.fill(0);
    epoch_ = 1;
  }
  std::vector<int64_t>& comp = comp_;
  std::vector<int64_t>& stack = stack_;
  const auto classify = [&](int64_t seed) {
    if (raw_[seed] == 0 || done_stamp_[seed] == epoch_) return;
    if (++fill_epoch_ == 0) {
      fill_stamp_.fill(0);
      fill_epoch_ = 1;
    }
    // Bounded fill: the first min_n voxels of the seed's component (all of it when smaller).
    comp.assign(1, seed);
    fill_stamp_[seed] = fill_epoch_;
    for (size_t head = 0; head < comp.size() && static_cast<int64_t>(comp.size()) < min_n; ++head) {
      for_neighbours(comp[head], [&](int64_t m) {
        if (static_cast<int64_t>(comp.size()) >= min_n) return;
        if (raw_[m] == 0 || fill_stamp_[m] == fill_epoch_) return;
        fill_stamp_[m] = fill_epoch_;
        comp.push_back(m);
      });
    }
    for (int64_t l : comp) done_stamp_[l] = epoch_;
    if (static_cast<int64_t>(comp.size()) < min_n) {
      for (int64_t l : comp) set(l, 0);  // the whole component, too small
      return;
    }
    // Big: keep every not-yet-kept voxel connected to the visited ones through such voxels.
    for (int64_t start : comp) {
      if (filtered_[start] != 0) continue;
      set(start, 1);
      stack.assign(1, start);
      while (!stack.empty()) {
        const int64_t l = stack.back();
        stack.pop_back();
        for_neighbours(l, [&](int64_t m) {
          if (raw_[m] == 0 || filtered_[m] != 0) return;
          set(m, 1);
          done_stamp_[m] = epoch_;
          stack.push_back(m);
        });
      }
    }
  };
  for (int64_t f : raw_flipped_) {
    if (raw_[f] == 0) set(f, 0);
  }
  for (int64_t f : raw_flipped_) {
    classify(f);
    for_neighbours(f, classify);
  }
}

void StaticMap::fields_full(StaticMapUpdateReport* rep) {
  Stopwatch sw;
  const grid::GridGeometry3& g = params_.geometry;
  if (sdf_.empty()) sdf_ = grid::Grid<float, 3>(g, 0.0f);
  recompute_truncated_sdf(filtered_, params_.sdf_truncation_m, &sdf_);
  shared_sdf_.reset();
  shared_floor_.reset();
  rep->sdf_full = true;
  rep->sdf_windows = 1;
  rep->sdf_window_voxels = rep->sdf_written_voxels = sdf_.count();
  rep->timings.add("sdf", sw.elapsed_ms());
  sw.restart();
  floor_occ_ = grid::collapse_height_band(filtered_, params_.floor_band);
  if (floor_sdf_.empty()) floor_sdf_ = grid::Grid<float, 2>(floor_occ_.geometry(), 0.0f);
  recompute_truncated_sdf(floor_occ_, params_.floor_truncation_m, &floor_sdf_);
  rep->floor_full = true;
  rep->floor_windows = 1;
  rep->floor_window_cells = floor_sdf_.count();
  rep->timings.add("floor", sw.elapsed_ms());
}

void StaticMap::fields_incremental(StaticMapUpdateReport* rep) {
  Stopwatch sw;
  const grid::GridGeometry3& g = params_.geometry;
  const SdfWindowStats s3 =
      update_truncated_sdf(filtered_, filtered_changed_, params_.sdf_truncation_m,
                           params_.tile_voxels, params_.full_recompute_fraction, &sdf_);
  if (s3.windows > 0) shared_sdf_.reset();
  rep->sdf_full = s3.full;
  rep->sdf_windows = s3.windows;
  rep->sdf_window_voxels = s3.window_voxels;
  rep->sdf_written_voxels = s3.written;
  rep->timings.add("sdf", sw.elapsed_ms());
  sw.restart();
  // Columns of changed voxels inside the band: re-collapse them.
  floor_changed_.clear();
  const int64_t plane = g.size.x() * g.size.y();
  for (int64_t l : filtered_changed_) {
    const int64_t z = l / plane;
    if (z < band_z0_ || z > band_z1_) continue;
    const int64_t c = l % plane;
    uint8_t any = 0;
    for (int64_t zz = band_z0_; zz <= band_z1_ && !any; ++zz) any = filtered_[zz * plane + c];
    any = any != 0 ? 1 : 0;
    if (floor_occ_[c] != any) {
      floor_occ_[c] = any;
      floor_changed_.push_back(c);
    }
  }
  rep->floor_flips = static_cast<int64_t>(floor_changed_.size());
  const SdfWindowStats s2 =
      update_truncated_sdf(floor_occ_, floor_changed_, params_.floor_truncation_m,
                           params_.tile_voxels, params_.full_recompute_fraction, &floor_sdf_);
  if (s2.windows > 0) shared_floor_.reset();
  rep->floor_full = s2.full;
  rep->floor_windows = s2.windows;
  rep->floor_window_cells = s2.window_voxels;
  rep->timings.add("floor", sw.elapsed_ms());
}

distance::GridDistanceField3 StaticMap::sdf_field(distance::Outside outside) const {
  return distance::GridDistanceField3(sdf_, outside);
}

distance::GridDistanceField2 StaticMap::floor_field(distance::Outside outside) const {
  return distance::GridDistanceField2(floor_sdf_, outside);
}

std::shared_ptr<const distance::GridDistanceField3> StaticMap::shared_sdf_field(
    distance::Outside outside) {
  if (!shared_sdf_ || shared_sdf_->outside() != outside) {
    shared_sdf_ = std::make_shared<const distance::GridDistanceField3>(sdf_, outside);
  }
  return shared_sdf_;
}

std::shared_ptr<const distance::GridDistanceField2> StaticMap::shared_floor_field(
    distance::Outside outside) {
  if (!shared_floor_ || shared_floor_->outside() != outside) {
    shared_floor_ = std::make_shared<const distance::GridDistanceField2>(floor_sdf_, outside);
  }
  return shared_floor_;
}

}  // namespace rhap::perception
