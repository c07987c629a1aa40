#pragma once
// Plain solid shapes in the `map` frame, shared by rasterisation (grid) and analytic signed
// distances (distance). All lengths in metres.
#include "rhap/core/types.h"

namespace rhap {

// Axis-aligned box [min_m, max_m] (per-axis, min <= max).
template <int D>
struct AxisBox {
  Vec<D> min_m = Vec<D>::Zero();
  Vec<D> max_m = Vec<D>::Zero();
};
using Box2 = AxisBox<2>;
using Box3 = AxisBox<3>;

// Ball of radius_m around centre_m (a disc in 2-D, a sphere in 3-D).
template <int D>
struct Ball {
  Vec<D> centre_m = Vec<D>::Zero();
  double radius_m = 0.0;
};
using Disc = Ball<2>;
using Sphere = Ball<3>;

// Vertical (z-axis) solid cylinder: axis through (x, y) = centre_xy_m, spanning
// z in [base_z_m, base_z_m + height_m]. A person is one (defaults radius 0.3 m, height 2.0 m).
struct VerticalCylinder {
  Vec2 centre_xy_m = Vec2::Zero();
  double radius_m = 0.3;
  double height_m = 2.0;
  double base_z_m = 0.0;
};

}  // namespace rhap
