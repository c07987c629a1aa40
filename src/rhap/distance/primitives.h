#pragma once
// Exact signed distances (metres; < 0 inside) with gradients for the analytic solids of
// core/shapes.h. Where the gradient is not unique (on the medial axis, e.g. the cylinder's axis or
// a box's diagonal planes) a fixed valid choice is returned: +x for radial ties, the
// lowest axis index for box ties, +z for vertical ties.
//   ball:      d = ‖p − c‖ − r
//   box:       q = |p − c| − h;  d = ‖max(q, 0)‖ + min(max_a q_a, 0)
//   cylinder:  (ρ, ζ) = (‖p_xy − c_xy‖ − r, |z − z_mid| − h/2);  d as the box formula on (ρ, ζ)
#include <memory>
#include <string>

#include "rhap/core/shapes.h"
#include "rhap/distance/field.h"

namespace rhap::distance {

template <int D>
double ball_distance(const Ball<D>& ball, const Vec<D>& p_m, Vec<D>* J_d_p = nullptr);

template <int D>
double box_distance(const AxisBox<D>& box, const Vec<D>& p_m, Vec<D>* J_d_p = nullptr);

double cylinder_distance(const VerticalCylinder& cylinder, const Vec3& p_m, Vec3* J_d_p = nullptr);

// A shape as a DistanceField (validated on construction: finite, non-negative sizes).
template <typename Shape, int D>
class ShapeField final : public DistanceField<D> {
 public:
  explicit ShapeField(const Shape& shape);
  double distance(const Vec<D>& p_m, Vec<D>* J_d_p = nullptr) const override;
  const Shape& shape() const { return shape_; }

 private:
  Shape shape_;
};

using SphereField = ShapeField<Sphere, 3>;
using DiscField = ShapeField<Disc, 2>;
using BoxField3 = ShapeField<Box3, 3>;
using BoxField2 = ShapeField<Box2, 2>;
using CylinderField = ShapeField<VerticalCylinder, 3>;

// Throws rhap::Error naming `where` when the shape has non-finite values or negative sizes.
void validate_shape(const VerticalCylinder& c, const std::string& where);
template <int D>
void validate_shape(const Ball<D>& b, const std::string& where);
template <int D>
void validate_shape(const AxisBox<D>& b, const std::string& where);

}  // namespace rhap::distance
