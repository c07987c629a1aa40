#include "rhap/distance/slice.h"

namespace rhap::distance {
namespace {
template <typename F>
grid::Grid<float, 2> sample(const grid::GridGeometry2& xy, double z_m, const F& f) {
  grid::Grid<float, 2> out(xy);
#pragma omp parallel for schedule(static)
  for (int64_t l = 0; l < out.count(); ++l) {
    const Vec2 p = xy.centre_m(xy.unravel(l));
    out[l] = static_cast<float>(f(Vec3(p.x(), p.y(), z_m)));
  }
  return out;
}
}  // namespace

grid::Grid<float, 2> slice_at_height(const DistanceField3& field, const grid::GridGeometry2& xy,
                                     double z_m) {
  return sample(xy, z_m, [&](const Vec3& p) { return field.distance(p); });
}

grid::Grid<float, 2> slice_at_height(const TimedField3& field, const grid::GridGeometry2& xy,
                                     double z_m, double t_s) {
  return sample(xy, z_m, [&](const Vec3& p) { return field.distance(p, t_s); });
}

}  // namespace rhap::distance
