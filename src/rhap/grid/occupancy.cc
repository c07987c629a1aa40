#include "rhap/grid/occupancy.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::grid {
namespace {

// Inclusive index range of voxel centres within [lo_m, hi_m] along `axis`, clipped to the grid.
template <int D>
bool centre_range(const GridGeometry<D>& g, int axis, double lo_m, double hi_m, int64_t* first,
                  int64_t* last) {
  const double lo = (lo_m - g.origin_m[axis]) / g.voxel_size_m[axis];
  const double hi = (hi_m - g.origin_m[axis]) / g.voxel_size_m[axis];
  *first = std::max<int64_t>(0, static_cast<int64_t>(std::ceil(lo - 1e-9)));
  *last = std::min<int64_t>(g.size[axis] - 1, static_cast<int64_t>(std::floor(hi + 1e-9)));
  return *first <= *last;
}

// Calls f(idx) for every voxel whose centre lies in the axis box [lo, hi] (clipped to the grid).
template <int D, typename F>
void for_each_in_box(const GridGeometry<D>& g, const Vec<D>& lo, const Vec<D>& hi, F&& f) {
  Veci<D> first, last;
  for (int a = 0; a < D; ++a) {
    if (!centre_range(g, a, lo[a], hi[a], &first[a], &last[a])) return;
  }
  Veci<D> idx = first;
  while (true) {
    f(idx);
    int a = 0;
    for (; a < D; ++a) {
      if (++idx[a] <= last[a]) break;
      idx[a] = first[a];
    }
    if (a == D) return;
  }
}

template <int D>
void check_finite(const Vec<D>& v, const std::string& where) {
  check(v.allFinite(), where, "coordinates must be finite");
}

}  // namespace

template <int D>
int64_t mark_box(OccupancyGrid<D>& grid, const AxisBox<D>& box) {
  check_finite<D>(box.min_m, "mark_box");
  check_finite<D>(box.max_m, "mark_box");
  check((box.min_m.array() <= box.max_m.array()).all(), "mark_box",
        "box min corner must be <= max corner on every axis");
  int64_t marked = 0;
  for_each_in_box<D>(grid.geometry(), box.min_m, box.max_m, [&](const Veci<D>& idx) {
    uint8_t& v = grid.at(idx);
    marked += (v == 0);
    v = 1;
  });
  return marked;
}

template <int D>
int64_t mark_ball(OccupancyGrid<D>& grid, const Ball<D>& ball) {
  check_finite<D>(ball.centre_m, "mark_ball");
  check(std::isfinite(ball.radius_m) && ball.radius_m >= 0, "mark_ball",
        "radius must be finite and >= 0");
  int64_t marked = 0;
  const Vec<D> r = Vec<D>::Constant(ball.radius_m);
  const double r2 = ball.radius_m * ball.radius_m;
  const GridGeometry<D>& g = grid.geometry();
  for_each_in_box<D>(g, ball.centre_m - r, ball.centre_m + r, [&](const Veci<D>& idx) {
    if ((g.centre_m(idx) - ball.centre_m).squaredNorm() > r2) return;
    uint8_t& v = grid.at(idx);
    marked += (v == 0);
    v = 1;
  });
  return marked;
}

namespace {
void check_cylinder(const VerticalCylinder& c) {
  check(c.centre_xy_m.allFinite() && std::isfinite(c.base_z_m), "mark_cylinder",
        "centre and base must be finite");
  check(
      std::isfinite(c.radius_m) && c.radius_m >= 0 && std::isfinite(c.height_m) && c.height_m >= 0,
      "mark_cylinder", "radius and height must be finite and >= 0");
}
}  // namespace

int64_t mark_cylinder(OccupancyGrid3& grid, const VerticalCylinder& c) {
  check_cylinder(c);
  const GridGeometry3& g = grid.geometry();
  const Vec3 lo(c.centre_xy_m.x() - c.radius_m, c.centre_xy_m.y() - c.radius_m, c.base_z_m);
  const Vec3 hi(c.centre_xy_m.x() + c.radius_m, c.centre_xy_m.y() + c.radius_m,
                c.base_z_m + c.height_m);
  const double r2 = c.radius_m * c.radius_m;
  int64_t marked = 0;
  for_each_in_box<3>(g, lo, hi, [&](const Vec3i& idx) {
    if ((g.centre_m(idx).head<2>() - c.centre_xy_m).squaredNorm() > r2) return;
    uint8_t& v = grid.at(idx);
    marked += (v == 0);
    v = 1;
  });
  return marked;
}

int64_t mark_cylinder(OccupancyGrid2& grid, const VerticalCylinder& c) {
  check_cylinder(c);
  return mark_ball<2>(grid, Disc{c.centre_xy_m, c.radius_m});
}

template <int D>
PointInsertReport mark_points(OccupancyGrid<D>& grid, const std::vector<Vec<D>>& points_m) {
  PointInsertReport report;
  const GridGeometry<D>& g = grid.geometry();
  for (const Vec<D>& p : points_m) {
    if (!p.allFinite()) {
      ++report.non_finite;
      continue;
    }
    const Veci<D> idx = g.index_of(p);
    if (!g.contains_index(idx)) {
      ++report.outside;
      continue;
    }
    grid.at(idx) = 1;
    ++report.inserted;
  }
  return report;
}

template <int D>
int64_t count_occupied(const OccupancyGrid<D>& grid) {
  return std::count_if(grid.values().begin(), grid.values().end(),
                       [](uint8_t v) { return v != 0; });
}

template int64_t mark_box(OccupancyGrid2&, const Box2&);
template int64_t mark_box(OccupancyGrid3&, const Box3&);
template int64_t mark_ball(OccupancyGrid2&, const Disc&);
template int64_t mark_ball(OccupancyGrid3&, const Sphere&);
template PointInsertReport mark_points(OccupancyGrid2&, const std::vector<Vec2>&);
template PointInsertReport mark_points(OccupancyGrid3&, const std::vector<Vec3>&);
template int64_t count_occupied(const OccupancyGrid2&);
template int64_t count_occupied(const OccupancyGrid3&);

}  // namespace rhap::grid
