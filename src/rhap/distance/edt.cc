#include "rhap/distance/edt.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/parallel.h"

// Pass order: the exact EDT is separable and the axes may be processed in any order. The first
// pass is a linear two-sided scan along the LAST (slowest, most strided) axis, done as forward and
// backward sweeps over whole contiguous planes in cache-sized chunks: every inner loop is a
// branch-free SIMD loop over adjacent x, and no strided line is ever gathered for it. The
// remaining axes are lower-envelope passes: axis 0 runs in place on contiguous rows; in 3-D
// axis 1 runs on tiles of kTile adjacent x columns of one z-slice (gathered into a contiguous
// buffer and scattered back), and both run slice by slice while the slice is in L2.

namespace rhap::distance {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// x columns gathered together for the strided axis-1 envelope (16 floats = one cache line).
constexpr int64_t kTile = 16;
// Target size in bytes of one chunk of the first-pass scan (forward results re-read from L2).
constexpr int64_t kScanChunkBytes = 256 * 1024;

// Per-thread buffers for the lower envelope of one line of up to n sites (and, in 3-D, for one
// tile of kTile gathered columns of length tile_n).
struct LineScratch {
  LineScratch(int64_t n, int64_t tile_n)
      : v(n),
        site(n + 1),
        site2(n + 1),
        starts(n + 2),
        f(n),
        g(n),
        g_line(n + 2),
        a(n),
        b(n),
        tile(tile_n * kTile),
        tile_occ(tile_n * kTile) {}
  std::vector<int32_t> v;         // sites of the parabolas in the envelope
  std::vector<int32_t> site;      // candidate sites after the first filter
  std::vector<int32_t> site2;     // candidate sites after the second filter
  std::vector<int32_t> starts;    // starts[q]: envelope parabolas whose interval begins at q
  std::vector<double> f;          // f(v)
  std::vector<double> g;          // f(v) + w²v²
  std::vector<double> g_line;     // f(q) + w²q² of every voxel of the line, guarded by +inf
  std::vector<float> a;           // signed distance: line of d² to occupied
  std::vector<float> b;           // signed distance: line of d² to free
  std::vector<float> tile;        // kTile gathered columns, one after the other
  std::vector<uint8_t> tile_occ;  // their occupancy
};

// d(q) = min_p w²(q − p)² + f(p) over sites p with finite f(p), +inf when there is none, in place
// (f is read completely before d is written). Felzenszwalb–Huttenlocher on g(p) = f(p) + w²p²:
// parabola p lies above min(P_l, P_r) of sites l < p < r (and can be dropped) iff
// (g_r − g_p)(p − l) ≤ (g_p − g_l)(r − p), i.e. s(p, r) ≤ s(l, p) with the intersection
// s(l, p) = (g_p − g_l) / (2w²(p − l)). With integer f and w = 1 every product is an exact integer
// in double, so the result is exact. Mispredicted branches dominate the classic algorithm, so
// two branch-free filters drop sites dominated by their neighbours (adjacent voxels, then
// neighbours in the filtered list) before the stack pass, and the output is written by a
// branch-free prefix count over the integer interval starts.
void envelope(float* line, int64_t n, double w2, LineScratch& s) {
  // g of every voxel, with +inf guards at −1 and n.
  double* gs = s.g_line.data() + 1;
  gs[-1] = kInf;
  gs[n] = kInf;
  for (int64_t q = 0; q < n; ++q) {
    const double dq = static_cast<double>(q);
    gs[q] = static_cast<double>(line[q]) + w2 * dq * dq;
  }
  // Adjacent sites: p is dominated iff 2g_p ≥ g_{p−1} + g_{p+1} (never next to an inf).
  int32_t* site = s.site.data();
  int64_t m = 0;
  for (int64_t q = 0; q < n; ++q) {
    const bool keep = gs[q] < kInf && !(2.0 * gs[q] >= gs[q - 1] + gs[q + 1]);
    site[m] = static_cast<int32_t>(q);
    m += keep;
  }
  if (m == 0) {
    std::fill(line, line + n, kInf);
    return;
  }
  if (m > 2) {
    // Neighbours in the filtered list (removing several at once is safe: see the header maths).
    int32_t* s2 = s.site2.data();
    int64_t m2 = 1;
    s2[0] = site[0];
    for (int64_t i = 1; i + 1 < m; ++i) {
      const int32_t l = site[i - 1];
      const int32_t p = site[i];
      const int32_t r = site[i + 1];
      const bool keep = !((gs[r] - gs[p]) * double(p - l) <= (gs[p] - gs[l]) * double(r - p));
      s2[m2] = p;
      m2 += keep;
    }
    s2[m2++] = site[m - 1];
    site = s2;
    m = m2;
  }
  int32_t* v = s.v.data();
  double* fv = s.f.data();
  double* g = s.g.data();
  int64_t k = -1;
  for (int64_t i = 0; i < m; ++i) {
    const int32_t q = site[i];
    const double gq = gs[q];
    while (k >= 1 &&
           (gq - g[k]) * double(v[k] - v[k - 1]) <= (g[k] - g[k - 1]) * double(q - v[k])) {
      --k;
    }
    ++k;
    v[k] = q;
    fv[k] = line[q];
    g[k] = gq;
  }
  // Parabola j is the minimum for q in [⌈s(v_{j−1}, v_j)⌉, ⌈s(v_j, v_{j+1})⌉).
  int32_t* starts = s.starts.data();
  std::fill(starts, starts + n + 1, 0);
  const double inv_2w2 = 0.5 / w2;
  const double n_d = static_cast<double>(n);
  for (int64_t j = 0; j < k; ++j) {
    double sj = (g[j + 1] - g[j]) * inv_2w2 / double(v[j + 1] - v[j]);
    sj = std::min(std::max(sj, -1.0), n_d);
    int64_t c = static_cast<int64_t>(sj);  // truncation, then up to the ceiling
    c += static_cast<double>(c) < sj;
    starts[std::max<int64_t>(c, 0)] += 1;
  }
  int64_t j = 0;
  for (int64_t q = 0; q < n; ++q) {
    j += starts[q];
    const double d = static_cast<double>(q - v[j]);
    line[q] = static_cast<float>(w2 * d * d + fv[j]);
  }
}

// Signed-distance line: h holds d² to the nearest voxel of the opposite state (d² to occupied on
// free voxels, d² to free on occupied ones); runs the envelope for both states and keeps for each
// voxel the one it needs. A target voxel whose two neighbours are also targets has f = 0 like them,
// so its parabola is the minimum only on (p − ½, p + ½), i.e. only at its own voxel, whose value
// is taken from the other envelope: it is left out (+inf). A line with one state needs one pass.
void signed_envelope(float* h, const uint8_t* occ, int64_t n, double w2, LineScratch& s) {
  int64_t n_occ = 0;
  for (int64_t q = 0; q < n; ++q) n_occ += occ[q] != 0;
  if (n_occ == 0 || n_occ == n) {
    envelope(h, n, w2, s);  // every voxel measures to the same (other) state
    return;
  }
  float* a = s.a.data();
  float* b = s.b.data();
  for (int64_t q = 0; q < n; ++q) {
    const bool o = occ[q] != 0;
    const bool same_left = q == 0 || (occ[q - 1] != 0) == o;
    const bool same_right = q + 1 == n || (occ[q + 1] != 0) == o;
    const float zero = same_left && same_right ? kInf : 0.0f;  // interior target: not needed
    a[q] = o ? zero : h[q];
    b[q] = o ? h[q] : zero;
  }
  envelope(a, n, w2, s);
  envelope(b, n, w2, s);
  for (int64_t q = 0; q < n; ++q) h[q] = occ[q] != 0 ? b[q] : a[q];
}

// First pass along the last axis (length nl, stride `plane`): h = w²·k² with k the distance in
// voxels along the line to the nearest target (kSigned: to the nearest voxel of the other state),
// +inf when the line has none. Counts are floats reset by multiplying with a 0/1 mask (branch-free,
// so it vectorises); "no target yet" is kFar, which + 1 leaves unchanged and whose w²·kFar² is
// beyond the float range, so it becomes +inf when the result is rounded to float.
enum class ScanMode { kToOccupied, kToFree, kSigned };
constexpr float kFar = 1e30f;

template <ScanMode kMode>
void scan_last_axis(const uint8_t* occ, float* out, int64_t plane, int64_t nl, double w2) {
  int64_t chunk = kScanChunkBytes / (static_cast<int64_t>(sizeof(float)) * nl);
  chunk = std::max<int64_t>(64, chunk / kTile * kTile);
  chunk = std::min(chunk, plane);
  const int64_t n_chunks = (plane + chunk - 1) / chunk;
#pragma omp parallel
  {
    std::vector<float> to_occ(chunk), to_free(chunk);
#pragma omp for schedule(static)
    for (int64_t ci = 0; ci < n_chunks; ++ci) {
      const int64_t c0 = ci * chunk;
      const int64_t len = std::min(chunk, plane - c0);
      float* __restrict co = to_occ.data();
      float* __restrict cf = to_free.data();
      // Voxels since the last target (forward sweep), then since the next one (backward).
      const auto step = [&](const uint8_t* __restrict o, int64_t c) {
        const float m_occ = static_cast<float>(o[c] != 0);
        if constexpr (kMode == ScanMode::kToOccupied) {
          co[c] = (co[c] + 1.0f) * (1.0f - m_occ);
          return co[c];
        } else if constexpr (kMode == ScanMode::kToFree) {
          cf[c] = (cf[c] + 1.0f) * m_occ;
          return cf[c];
        } else {
          co[c] = (co[c] + 1.0f) * (1.0f - m_occ);
          cf[c] = (cf[c] + 1.0f) * m_occ;
          return co[c] + cf[c];  // one of them is 0: the count to the other state
        }
      };
      std::fill(co, co + len, kFar);
      std::fill(cf, cf + len, kFar);
      for (int64_t z = 0; z < nl; ++z) {
        const uint8_t* __restrict o = occ + z * plane + c0;
        float* __restrict h = out + z * plane + c0;
        for (int64_t c = 0; c < len; ++c) h[c] = step(o, c);
      }
      std::fill(co, co + len, kFar);
      std::fill(cf, cf + len, kFar);
      for (int64_t z = nl - 1; z >= 0; --z) {
        const uint8_t* __restrict o = occ + z * plane + c0;
        float* __restrict h = out + z * plane + c0;
        for (int64_t c = 0; c < len; ++c) {
          const double d = std::min(h[c], step(o, c));
          h[c] = static_cast<float>(w2 * d * d);  // kFar → +inf
        }
      }
    }
  }
}

// Envelope along axis 1 of one z-slice (nx × ny, row stride nx), kTile x columns at a time.
void axis1_tile(float* slice, const uint8_t* occ_slice, int64_t nx, int64_t ny, int64_t x0,
                double w2, bool is_signed, LineScratch& s) {
  const int64_t bw = std::min(kTile, nx - x0);
  float* t = s.tile.data();
  uint8_t* to = s.tile_occ.data();
  for (int64_t y = 0; y < ny; ++y) {
    const float* row = slice + y * nx + x0;
    for (int64_t b = 0; b < bw; ++b) t[b * ny + y] = row[b];
  }
  if (is_signed) {
    for (int64_t y = 0; y < ny; ++y) {
      const uint8_t* row = occ_slice + y * nx + x0;
      for (int64_t b = 0; b < bw; ++b) to[b * ny + y] = row[b];
    }
    for (int64_t b = 0; b < bw; ++b) signed_envelope(t + b * ny, to + b * ny, ny, w2, s);
  } else {
    for (int64_t b = 0; b < bw; ++b) envelope(t + b * ny, ny, w2, s);
  }
  for (int64_t y = 0; y < ny; ++y) {
    float* row = slice + y * nx + x0;
    for (int64_t b = 0; b < bw; ++b) row[b] = t[b * ny + y];
  }
}

// Envelope along axis 0 of one contiguous row; for the signed field also the final
// sdf = √d²_occ − √d²_free (the row then holds √h on free voxels and −√h on occupied ones).
void axis0_row(float* row, const uint8_t* occ_row, int64_t nx, double w2, bool is_signed,
               LineScratch& s) {
  if (!is_signed) {
    if (nx > 1) envelope(row, nx, w2, s);
    return;
  }
  if (nx > 1) signed_envelope(row, occ_row, nx, w2, s);
  for (int64_t x = 0; x < nx; ++x) {
    const float r = std::sqrt(row[x]);
    row[x] = occ_row[x] != 0 ? -r : r;
  }
}

template <int D>
void prepare_out(const grid::OccupancyGrid<D>& occupancy, grid::Grid<float, D>* out,
                 const char* where) {
  check(out != nullptr, where, "output grid pointer is null");
  check(!occupancy.empty(), where, "occupancy grid is empty (default-constructed)");
  occupancy.geometry().validate(where);
  for (int a = 0; a < D; ++a) {
    check(occupancy.size()[a] < (int64_t{1} << 31), where,
          "axis " + std::to_string(a) + " has more than 2^31 voxels");
  }
  if (!(out->geometry() == occupancy.geometry()) || out->count() != occupancy.count()) {
    *out = grid::Grid<float, D>(occupancy.geometry());
  }
}

// Runs the whole transform; `mode` selects the target (or the signed field).
template <int D>
void transform(const grid::OccupancyGrid<D>& occupancy, ScanMode mode, grid::Grid<float, D>* out) {
  static_assert(D == 2 || D == 3, "EDT is instantiated for 2-D and 3-D grids");
  const grid::GridGeometry<D>& geo = occupancy.geometry();
  const Vec<D> w = geo.voxel_size_m;
  const int64_t nx = geo.size[0];
  const int64_t ny = geo.size[1];
  const int64_t nl = geo.size[D - 1];
  const int64_t plane = geo.count() / nl;
  const uint8_t* occ = occupancy.data();
  float* h = out->data();
  const double w2_last = w[D - 1] * w[D - 1];
  switch (mode) {
    case ScanMode::kToOccupied:
      scan_last_axis<ScanMode::kToOccupied>(occ, h, plane, nl, w2_last);
      break;
    case ScanMode::kToFree:
      scan_last_axis<ScanMode::kToFree>(occ, h, plane, nl, w2_last);
      break;
    case ScanMode::kSigned:
      scan_last_axis<ScanMode::kSigned>(occ, h, plane, nl, w2_last);
      break;
  }
  const bool is_signed = mode == ScanMode::kSigned;
  const double w2x = w[0] * w[0];
  const int64_t max_n = geo.size.maxCoeff();
  if constexpr (D == 2) {
#pragma omp parallel
    {
      LineScratch s(max_n, 0);
#pragma omp for schedule(static)
      for (int64_t y = 0; y < ny; ++y) axis0_row(h + y * nx, occ + y * nx, nx, w2x, is_signed, s);
    }
  } else {
    const double w2y = w[1] * w[1];
    const int64_t nz = geo.size[2];
    const int64_t slice = nx * ny;
    const int64_t n_tiles = (nx + kTile - 1) / kTile;
    if (nz >= 4 * num_threads()) {
      // Enough slices: both passes slice by slice while the slice is in cache.
#pragma omp parallel
      {
        LineScratch s(max_n, ny);
        // Dynamic: slices differ in work (furniture near the floor, empty space above); each
        // slice is computed the same way whichever thread takes it.
#pragma omp for schedule(dynamic, 1)
        for (int64_t z = 0; z < nz; ++z) {
          float* hs = h + z * slice;
          const uint8_t* os = occ + z * slice;
          if (ny > 1) {
            for (int64_t t = 0; t < n_tiles; ++t) {
              axis1_tile(hs, os, nx, ny, t * kTile, w2y, is_signed, s);
            }
          }
          for (int64_t y = 0; y < ny; ++y) {
            axis0_row(hs + y * nx, os + y * nx, nx, w2x, is_signed, s);
          }
        }
      }
    } else {
      // Few slices: parallel over tiles, then over rows (same per-line work, same result).
#pragma omp parallel
      {
        LineScratch s(max_n, ny);
        if (ny > 1) {
#pragma omp for schedule(static)
          for (int64_t i = 0; i < nz * n_tiles; ++i) {
            const int64_t z = i / n_tiles;
            axis1_tile(h + z * slice, occ + z * slice, nx, ny, (i % n_tiles) * kTile, w2y,
                       is_signed, s);
          }
        }
#pragma omp for schedule(static)
        for (int64_t r = 0; r < nz * ny; ++r) {
          axis0_row(h + r * nx, occ + r * nx, nx, w2x, is_signed, s);
        }
      }
    }
  }
}

}  // namespace

template <int D>
void squared_edt(const grid::OccupancyGrid<D>& occupancy, EdtTarget target,
                 grid::Grid<float, D>* out) {
  prepare_out(occupancy, out, "squared_edt");
  transform(occupancy, target == EdtTarget::kOccupied ? ScanMode::kToOccupied : ScanMode::kToFree,
            out);
}

template <int D>
grid::Grid<float, D> squared_edt(const grid::OccupancyGrid<D>& occupancy, EdtTarget target) {
  grid::Grid<float, D> out;
  squared_edt(occupancy, target, &out);
  return out;
}

template <int D>
void signed_distance(const grid::OccupancyGrid<D>& occupancy, grid::Grid<float, D>* out) {
  prepare_out(occupancy, out, "signed_distance");
  transform(occupancy, ScanMode::kSigned, out);
}

template <int D>
grid::Grid<float, D> signed_distance(const grid::OccupancyGrid<D>& occupancy) {
  grid::Grid<float, D> out;
  signed_distance(occupancy, &out);
  return out;
}

template void squared_edt<2>(const grid::OccupancyGrid<2>&, EdtTarget, grid::Grid<float, 2>*);
template void squared_edt<3>(const grid::OccupancyGrid<3>&, EdtTarget, grid::Grid<float, 3>*);
template grid::Grid<float, 2> squared_edt<2>(const grid::OccupancyGrid<2>&, EdtTarget);
template grid::Grid<float, 3> squared_edt<3>(const grid::OccupancyGrid<3>&, EdtTarget);
template void signed_distance<2>(const grid::OccupancyGrid<2>&, grid::Grid<float, 2>*);
template void signed_distance<3>(const grid::OccupancyGrid<3>&, grid::Grid<float, 3>*);
template grid::Grid<float, 2> signed_distance<2>(const grid::OccupancyGrid<2>&);
template grid::Grid<float, 3> signed_distance<3>(const grid::OccupancyGrid<3>&);

}  // namespace rhap::distance
