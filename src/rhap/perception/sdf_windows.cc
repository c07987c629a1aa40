#include "rhap/perception/sdf_windows.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/distance/edt.h"

namespace rhap::perception {
namespace {

template <int D>
struct Box {
  Veci<D> lo, hi;  // inclusive voxel index range
  int64_t volume() const { return (hi - lo + Veci<D>::Ones()).prod(); }
};

template <int D>
Box<D> grown(const Box<D>& b, int64_t r, const Veci<D>& size) {
  Box<D> g;
  for (int a = 0; a < D; ++a) {
    g.lo[a] = std::max<int64_t>(0, b.lo[a] - r);
    g.hi[a] = std::min<int64_t>(size[a] - 1, b.hi[a] + r);
  }
  return g;
}

template <int D>
Box<D> merged(const Box<D>& a, const Box<D>& b) {
  return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)};
}

template <int D>
void check_square(const grid::GridGeometry<D>& g, const char* where) {
  for (int a = 1; a < D; ++a) {
    check(g.voxel_size_m[a] == g.voxel_size_m[0], where,
          "voxels must be cubic/square (one voxel_size_m on every axis), got " + describe(g));
  }
}

// Exact EDT, in voxel units, of `occ` restricted to `outer`, written back (scaled by the voxel
// size and clamped to ±trunc) on `inner` ⊆ outer.
template <int D>
struct WindowScratch {
  grid::OccupancyGrid<D> occ;
  grid::Grid<float, D> sdf;
};

template <int D>
void window_sdf(const grid::OccupancyGrid<D>& occ, const Box<D>& outer, const Box<D>& inner,
                double voxel_m, double trunc_m, grid::Grid<float, D>* sdf, WindowScratch<D>* ws) {
  const grid::GridGeometry<D>& g = occ.geometry();
  const Veci<D> n = outer.hi - outer.lo + Veci<D>::Ones();
  if (ws->occ.empty() || ws->occ.size() != n) {
    ws->occ = grid::OccupancyGrid<D>(
        grid::GridGeometry<D>::make(n, Vec<D>::Zero(), 1.0, "SDF window"), 0);
  }
  const int64_t nx = n[0];
  const int64_t rows = ws->occ.count() / nx;
  // Copy rows of x.
  for (int64_t r = 0; r < rows; ++r) {
    Veci<D> idx = outer.lo;
    int64_t rest = r;
    for (int a = 1; a < D; ++a) {
      idx[a] += rest % n[a];
      rest /= n[a];
    }
    std::copy_n(occ.data() + g.linear(idx), nx, ws->occ.data() + r * nx);
  }
  {
    // Small windows (and the 2-D floor field) run on one thread: an OpenMP region costs more than
    // their work, a lot more on a busy machine. The result does not depend on the thread count.
    constexpr int64_t kSerialBelow = int64_t{1} << 17;
    ScopedThreads serial(ws->occ.count() < kSerialBelow ? 1 : num_threads());
    distance::signed_distance(ws->occ, &ws->sdf);
  }
  const float lo = static_cast<float>(-trunc_m), hi = static_cast<float>(trunc_m);
  const Veci<D> m = inner.hi - inner.lo + Veci<D>::Ones();
  const int64_t mrows = m.prod() / m[0];
  for (int64_t r = 0; r < mrows; ++r) {
    Veci<D> idx = inner.lo;
    int64_t rest = r;
    for (int a = 1; a < D; ++a) {
      idx[a] += rest % m[a];
      rest /= m[a];
    }
    const float* src = ws->sdf.data() + ws->occ.geometry().linear(idx - outer.lo);
    float* dst = sdf->data() + g.linear(idx);
    for (int64_t x = 0; x < m[0]; ++x) {
      dst[x] = std::clamp(static_cast<float>(voxel_m * static_cast<double>(src[x])), lo, hi);
    }
  }
}

template <int D>
Box<D> whole(const Veci<D>& size) {
  return {Veci<D>::Zero(), size - Veci<D>::Ones()};
}

// Brings `sdf` up to date with `occ` after the voxels in `changed` changed state.
template <int D>
SdfWindowStats update_windows(const grid::OccupancyGrid<D>& occ,
                              const std::vector<int64_t>& changed, double trunc_m, int tile,
                              double full_fraction, grid::Grid<float, D>* sdf,
                              WindowScratch<D>* ws) {
  SdfWindowStats st;
  if (changed.empty()) return st;
  const grid::GridGeometry<D>& g = occ.geometry();
  const double voxel_m = g.voxel_size_m[0];
  // R voxels: a value can change only within R of a change.
  const double r_d = std::ceil(trunc_m / voxel_m - 1e-9);
  const int64_t R = r_d > 1e9 ? int64_t{1000000000} : static_cast<int64_t>(r_d);
  const Veci<D> size = g.size;
  const auto cost = [&](const Box<D>& b) { return grown(b, 2 * R, size).volume(); };
  const auto full = [&]() {
    st = SdfWindowStats{};
    st.full = true;
    st.windows = 1;
    st.window_voxels = occ.count();
    st.written = occ.count();
    window_sdf(occ, whole<D>(size), whole<D>(size), voxel_m, trunc_m, sdf, ws);
    return st;
  };
  // Tight boxes of the changes per tile, coarser tiles until there are at most kMaxBoxes.
  constexpr size_t kMaxBoxes = 48;
  std::vector<Box<D>> boxes;
  for (int64_t t = tile;; t *= 2) {
    Veci<D> nt;
    for (int a = 0; a < D; ++a) nt[a] = (size[a] + t - 1) / t;
    const int64_t n_tiles = nt.prod();
    if (n_tiles > 4 * static_cast<int64_t>(changed.size()) + 4096) continue;  // too fine
    std::vector<int32_t> slot(static_cast<size_t>(n_tiles), -1);
    std::vector<std::pair<int64_t, Box<D>>> tiles;
    for (int64_t l : changed) {
      const Veci<D> idx = g.unravel(l);
      int64_t tl = 0;
      for (int a = D - 1; a >= 0; --a) tl = tl * nt[a] + idx[a] / t;
      int32_t& s = slot[static_cast<size_t>(tl)];
      if (s < 0) {
        s = static_cast<int32_t>(tiles.size());
        tiles.push_back({tl, Box<D>{idx, idx}});
      } else {
        Box<D>& b = tiles[static_cast<size_t>(s)].second;
        b.lo = b.lo.cwiseMin(idx);
        b.hi = b.hi.cwiseMax(idx);
      }
    }
    if (tiles.size() > kMaxBoxes && n_tiles > 1) continue;
    std::sort(tiles.begin(), tiles.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& tb : tiles) boxes.push_back(tb.second);
    break;
  }
  // Greedy: merge two boxes while one window costs no more than the two.
  for (bool again = true; again;) {
    again = false;
    for (size_t i = 0; i < boxes.size(); ++i) {
      for (size_t j = i + 1; j < boxes.size();) {
        const Box<D> m = merged(boxes[i], boxes[j]);
        if (cost(m) <= cost(boxes[i]) + cost(boxes[j])) {
          boxes[i] = m;
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          again = true;
          j = i + 1;
        } else {
          ++j;
        }
      }
    }
  }
  int64_t total = 0;
  for (const Box<D>& b : boxes) total += cost(b);
  if (static_cast<double>(total) > full_fraction * static_cast<double>(occ.count())) return full();
  for (const Box<D>& b : boxes) {
    const Box<D> outer = grown(b, 2 * R, size);
    const Box<D> inner = grown(b, R, size);
    window_sdf(occ, outer, inner, voxel_m, trunc_m, sdf, ws);
    ++st.windows;
    st.window_voxels += outer.volume();
    st.written += inner.volume();
  }
  return st;
}

// Thread-local scratch for the window EDTs (one map per thread is the usual case).
template <int D>
WindowScratch<D>& window_scratch() {
  thread_local WindowScratch<D> ws;
  return ws;
}

}  // namespace

template <int D>
grid::Grid<float, D> truncated_signed_distance(const grid::OccupancyGrid<D>& occupancy,
                                               double truncation_m) {
  const char* where = "truncated_signed_distance";
  check(!occupancy.empty(), where, "occupancy grid is empty");
  check_square(occupancy.geometry(), where);
  check(truncation_m > 0.0, where,
        "truncation_m = " + format_number(truncation_m) + " must be > 0");
  grid::Grid<float, D> out(occupancy.geometry(), 0.0f);
  WindowScratch<D> ws;
  const Box<D> all = whole<D>(occupancy.size());
  window_sdf(occupancy, all, all, occupancy.geometry().voxel_size_m[0], truncation_m, &out, &ws);
  return out;
}

template <int D>
void recompute_truncated_sdf(const grid::OccupancyGrid<D>& occ, double truncation_m,
                             grid::Grid<float, D>* sdf) {
  if (sdf->empty()) *sdf = grid::Grid<float, D>(occ.geometry(), 0.0f);
  const Box<D> all = whole<D>(occ.size());
  window_sdf(occ, all, all, occ.geometry().voxel_size_m[0], truncation_m, sdf,
             &window_scratch<D>());
}

template <int D>
SdfWindowStats update_truncated_sdf(const grid::OccupancyGrid<D>& occ,
                                    const std::vector<int64_t>& changed, double truncation_m,
                                    int tile_voxels, double full_fraction,
                                    grid::Grid<float, D>* sdf) {
  return update_windows(occ, changed, truncation_m, tile_voxels, full_fraction, sdf,
                        &window_scratch<D>());
}

template grid::Grid<float, 2> truncated_signed_distance(const grid::OccupancyGrid<2>&, double);
template grid::Grid<float, 3> truncated_signed_distance(const grid::OccupancyGrid<3>&, double);
template void recompute_truncated_sdf(const grid::OccupancyGrid<2>&, double, grid::Grid<float, 2>*);
template void recompute_truncated_sdf(const grid::OccupancyGrid<3>&, double, grid::Grid<float, 3>*);
template SdfWindowStats update_truncated_sdf(const grid::OccupancyGrid<2>&,
                                             const std::vector<int64_t>&, double, int, double,
                                             grid::Grid<float, 2>*);
template SdfWindowStats update_truncated_sdf(const grid::OccupancyGrid<3>&,
                                             const std::vector<int64_t>&, double, int, double,
                                             grid::Grid<float, 3>*);

}  // namespace rhap::perception
