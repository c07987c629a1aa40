#include "rhap/distance/primitives.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::distance {

template <int D>
double ball_distance(const Ball<D>& ball, const Vec<D>& p_m, Vec<D>* J_d_p) {
  const Vec<D> v = p_m - ball.centre_m;
  const double n = v.norm();
  if (J_d_p) {
    if (n > 0.0) {
      *J_d_p = v / n;
    } else {
      *J_d_p = Vec<D>::UnitX();
    }
  }
  return n - ball.radius_m;
}

namespace {
// Signed distance of the box [-h, h] around the origin at offset v (per-axis), with gradient.
template <int D>
double centred_box_distance(const Vec<D>& v, const Vec<D>& half, Vec<D>* J) {
  Vec<D> q;
  for (int a = 0; a < D; ++a) q[a] = std::abs(v[a]) - half[a];
  const auto sgn = [&](int a) { return v[a] < 0.0 ? -1.0 : 1.0; };
  int imax = 0;
  for (int a = 1; a < D; ++a) {
    if (q[a] > q[imax]) imax = a;
  }
  if (q[imax] <= 0.0) {  // inside or on the surface: distance to the nearest face
    if (J) {
      J->setZero();
      (*J)[imax] = sgn(imax);
    }
    return q[imax];
  }
  Vec<D> out = q.cwiseMax(0.0);
  const double d = out.norm();
  if (J) {
    for (int a = 0; a < D; ++a) (*J)[a] = sgn(a) * out[a] / d;
  }
  return d;
}
}  // namespace

template <int D>
double box_distance(const AxisBox<D>& box, const Vec<D>& p_m, Vec<D>* J_d_p) {
  const Vec<D> centre = 0.5 * (box.min_m + box.max_m);
  const Vec<D> half = 0.5 * (box.max_m - box.min_m);
  return centred_box_distance<D>(p_m - centre, half, J_d_p);
}

double cylinder_distance(const VerticalCylinder& c, const Vec3& p_m, Vec3* J_d_p) {
  const Vec2 radial = p_m.head<2>() - c.centre_xy_m;
  const double rho = radial.norm();
  const double z_mid = c.base_z_m + 0.5 * c.height_m;
  // The cylinder is the box [-r, r] x [-h/2, h/2] in the (signed radial, vertical) half-plane.
  const Vec2 v(rho, p_m.z() - z_mid);
  const Vec2 half(c.radius_m, 0.5 * c.height_m);
  Vec2 J2;
  const double d = centred_box_distance<2>(v, half, J_d_p ? &J2 : nullptr);
  if (J_d_p) {
    const Vec2 u = rho > 0.0 ? Vec2(radial / rho) : Vec2::UnitX();
    J_d_p->head<2>() = J2[0] * u;
    J_d_p->z() = J2[1];
  }
  return d;
}

void validate_shape(const VerticalCylinder& c, const std::string& where) {
  check(c.centre_xy_m.allFinite() && std::isfinite(c.base_z_m), where,
        "cylinder centre and base height must be finite");
  check(std::isfinite(c.radius_m) && c.radius_m >= 0.0, where,
        "cylinder radius must be finite and >= 0");
  check(std::isfinite(c.height_m) && c.height_m >= 0.0, where,
        "cylinder height must be finite and >= 0");
}

template <int D>
void validate_shape(const Ball<D>& b, const std::string& where) {
  check(b.centre_m.allFinite(), where, "ball centre must be finite");
  check(std::isfinite(b.radius_m) && b.radius_m >= 0.0, where,
        "ball radius must be finite and >= 0");
}

template <int D>
void validate_shape(const AxisBox<D>& b, const std::string& where) {
  check(b.min_m.allFinite() && b.max_m.allFinite(), where, "box corners must be finite");
  check((b.min_m.array() <= b.max_m.array()).all(), where,
        "box min corner must be <= max corner on every axis");
}

namespace {
template <int D>
double shape_distance(const Ball<D>& s, const Vec<D>& p, Vec<D>* J) {
  return ball_distance<D>(s, p, J);
}
template <int D>
double shape_distance(const AxisBox<D>& s, const Vec<D>& p, Vec<D>* J) {
  return box_distance<D>(s, p, J);
}
double shape_distance(const VerticalCylinder& s, const Vec3& p, Vec3* J) {
  return cylinder_distance(s, p, J);
}
}  // namespace

template <typename Shape, int D>
ShapeField<Shape, D>::ShapeField(const Shape& shape) : shape_(shape) {
  validate_shape(shape_, "ShapeField");
}

template <typename Shape, int D>
double ShapeField<Shape, D>::distance(const Vec<D>& p_m, Vec<D>* J_d_p) const {
  return shape_distance(shape_, p_m, J_d_p);
}

template double ball_distance(const Ball<2>&, const Vec2&, Vec2*);
template double ball_distance(const Ball<3>&, const Vec3&, Vec3*);
template double box_distance(const AxisBox<2>&, const Vec2&, Vec2*);
template double box_distance(const AxisBox<3>&, const Vec3&, Vec3*);
template void validate_shape(const Ball<2>&, const std::string&);
template void validate_shape(const Ball<3>&, const std::string&);
template void validate_shape(const AxisBox<2>&, const std::string&);
template void validate_shape(const AxisBox<3>&, const std::string&);
template class ShapeField<Sphere, 3>;
template class ShapeField<Disc, 2>;
template class ShapeField<Box3, 3>;
template class ShapeField<Box2, 2>;
template class ShapeField<VerticalCylinder, 3>;

}  // namespace rhap::distance
