#include "rhap/distance/composite.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/distance/primitives.h"

namespace rhap::distance {

LazyCompositeField::LazyCompositeField(std::shared_ptr<const DistanceField3> static_field,
                                       const CompositeParams& params)
    : static_field_(std::move(static_field)), params_(params) {
  check(static_field_ != nullptr, "LazyCompositeField", "the static field is null");
  params_.validate();
}

LazyCompositeField::LazyCompositeField(std::shared_ptr<const DistanceField3> static_field,
                                       const CompositeParams& params, Predictions predictions)
    : LazyCompositeField(std::move(static_field), params) {
  update(std::move(predictions));
}

void LazyCompositeField::set_static_field(std::shared_ptr<const DistanceField3> static_field) {
  check(static_field != nullptr, "LazyCompositeField", "the static field is null");
  static_field_ = std::move(static_field);
}

void LazyCompositeField::update(Predictions predictions) {
  predictions.validate();
  predictions_ = std::move(predictions);
}

double LazyCompositeField::distance(const Vec3& p_m, double t_s, Vec3* J_d_p) const {
  double best = static_field_->distance(p_m, J_d_p);
  Vec3 J;
  for (size_t j = 0; j < predictions_.people.size(); ++j) {
    const VerticalCylinder c = person_cylinder_at(predictions_, j, params_, t_s);
    const double d = cylinder_distance(c, p_m, J_d_p ? &J : nullptr);
    if (d < best) {
      best = d;
      if (J_d_p) *J_d_p = J;
    }
  }
  return best;
}

MaterialisedCompositeField::MaterialisedCompositeField(
    std::shared_ptr<const GridDistanceField3> static_field, const CompositeParams& params)
    : static_field_(std::move(static_field)), params_(params) {
  check(static_field_ != nullptr, "MaterialisedCompositeField", "the static field is null");
  params_.validate();
  // Until the first update every step equals the static field.
  steps_.assign(static_cast<size_t>(params_.num_steps), *static_field_);
}

namespace {

// dst = min(dst, d_cyl) over voxel centres within `truncation_m` of the cylinder's bounding box.
// The signed distance of a vertical cylinder splits into a radial term per (x, y) column and a
// vertical term per z slice: d = ‖(max(ρ, 0), max(ζ, 0))‖ + min(max(ρ, ζ), 0).
void composite_cylinder(const grid::GridGeometry3& g, const VerticalCylinder& c,
                        double truncation_m, float* dst, std::vector<float>* radial) {
  const double lo[3] = {c.centre_xy_m.x() - c.radius_m - truncation_m,
                        c.centre_xy_m.y() - c.radius_m - truncation_m, c.base_z_m - truncation_m};
  const double hi[3] = {c.centre_xy_m.x() + c.radius_m + truncation_m,
                        c.centre_xy_m.y() + c.radius_m + truncation_m,
                        c.base_z_m + c.height_m + truncation_m};
  int64_t first[3], last[3];
  for (int a = 0; a < 3; ++a) {
    // Clamp in double before converting, so far-away people cannot overflow the index type.
    const double top = static_cast<double>(g.size[a] - 1);
    const double f = std::ceil((lo[a] - g.origin_m[a]) / g.voxel_size_m[a]);
    const double l = std::floor((hi[a] - g.origin_m[a]) / g.voxel_size_m[a]);
    if (f > top || l < 0.0) return;  // entirely outside the map: nothing within truncation
    first[a] = static_cast<int64_t>(std::max(f, 0.0));
    last[a] = static_cast<int64_t>(std::min(l, top));
  }
  const int64_t nx = last[0] - first[0] + 1, ny = last[1] - first[1] + 1;
  radial->resize(static_cast<size_t>(nx * ny));
  for (int64_t y = 0; y < ny; ++y) {
    const double py = g.origin_m.y() + (first[1] + y) * g.voxel_size_m.y() - c.centre_xy_m.y();
    for (int64_t x = 0; x < nx; ++x) {
      const double px = g.origin_m.x() + (first[0] + x) * g.voxel_size_m.x() - c.centre_xy_m.x();
      (*radial)[y * nx + x] = static_cast<float>(std::sqrt(px * px + py * py) - c.radius_m);
    }
  }
  // Columns whose radial distance alone exceeds the truncation cannot change (the bounding box's
  // corners): mark them so the z loop skips them.
  const float skip = static_cast<float>(truncation_m);
  std::vector<int64_t> span(static_cast<size_t>(2 * ny));  // per row: [first, end) within reach
  for (int64_t y = 0; y < ny; ++y) {
    const float* rad = radial->data() + y * nx;
    int64_t x0 = 0, x1 = nx;
    while (x0 < nx && rad[x0] > skip) ++x0;
    while (x1 > x0 && rad[x1 - 1] > skip) --x1;
    span[2 * y] = x0;
    span[2 * y + 1] = x1;
  }
  const double z_mid = c.base_z_m + 0.5 * c.height_m;
  const int64_t sx = g.size.x(), sxy = g.size.x() * g.size.y();
  for (int64_t z = first[2]; z <= last[2]; ++z) {
    const float zeta = static_cast<float>(
        std::abs(g.origin_m.z() + z * g.voxel_size_m.z() - z_mid) - 0.5 * c.height_m);
    const float zeta_out = std::max(zeta, 0.0f);
    if (zeta <= 0.0f) {
      // Within the cylinder's height band the distance is max(ρ, ζ): no square root.
      for (int64_t y = 0; y < ny; ++y) {
        float* row = dst + z * sxy + (first[1] + y) * sx + first[0];
        const float* rad = radial->data() + y * nx;
        for (int64_t x = span[2 * y]; x < span[2 * y + 1]; ++x) {
          row[x] = std::min(row[x], std::max(rad[x], zeta));
        }
      }
      continue;
    }
    for (int64_t y = 0; y < ny; ++y) {
      float* row = dst + z * sxy + (first[1] + y) * sx + first[0];
      const float* rad = radial->data() + y * nx;
      for (int64_t x = span[2 * y]; x < span[2 * y + 1]; ++x) {
        const float rho = rad[x];
        const float ro = std::max(rho, 0.0f);
        const float d =
            std::sqrt(ro * ro + zeta_out * zeta_out) + std::min(std::max(rho, zeta), 0.0f);
        row[x] = std::min(row[x], d);
      }
    }
  }
}

}  // namespace

void MaterialisedCompositeField::update(const Predictions& predictions) {
  predictions.validate();
  const grid::Grid<float, 3>& base = static_field_->values();
  const size_t bytes = static_cast<size_t>(base.count()) * sizeof(float);
  const int n = params_.num_steps;
#pragma omp parallel
  {
    std::vector<float> radial;
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) {
      float* dst = steps_[k].mutable_values().data();
      std::memcpy(dst, base.data(), bytes);
      const double t_s = predictions.t0_s + k * params_.dt_s;
      for (size_t j = 0; j < predictions.people.size(); ++j) {
        composite_cylinder(base.geometry(), person_cylinder_at(predictions, j, params_, t_s),
                           params_.truncation_m, dst, &radial);
      }
    }
  }
  t0_s_ = predictions.t0_s;
  bytes_written_ = static_cast<uint64_t>(bytes) * static_cast<uint64_t>(n);
}

double MaterialisedCompositeField::distance(const Vec3& p_m, double t_s, Vec3* J_d_p) const {
  check(std::isfinite(t_s), "MaterialisedCompositeField::distance", "time is not finite");
  const int n = params_.num_steps;
  const double s = std::clamp((t_s - t0_s_) / params_.dt_s, 0.0, static_cast<double>(n - 1));
  const int k0 = std::min(static_cast<int>(std::floor(s)), n - 1);
  const int k1 = std::min(k0 + 1, n - 1);
  const double w = s - k0;
  const double d0 = steps_[k0].distance(p_m, J_d_p);
  if (k1 == k0 || w == 0.0) return d0;
  Vec3 J1;
  const double d1 = steps_[k1].distance(p_m, J_d_p ? &J1 : nullptr);
  if (J_d_p) *J_d_p = (1.0 - w) * *J_d_p + w * J1;
  return (1.0 - w) * d0 + w * d1;
}

}  // namespace rhap::distance
