#include "rhap/distance/primitives.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "support/numeric.h"

namespace rhap::distance {
namespace {

// Analytic gradients vs central differences at random points, away from medial-axis kinks.
template <typename F>
void expect_gradients_match(const F& field, const Vec3& lo, const Vec3& hi, uint64_t seed) {
  Rng rng(seed);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                 rng.uniform(lo.z(), hi.z()));
    Vec3 J;
    field.distance(p, &J);
    const Vec3 Jn =
        testing::numeric_gradient<3>([&](const Vec3& x) { return field.distance(x); }, p, 1e-7);
    // Skip points within a numeric step of a medial-axis kink.
    if ((J - Jn).norm() > 1e-4) {
      Vec3 Jp, Jm;
      const Vec3 e = 1e-5 * Vec3::Ones();
      field.distance(p + e, &Jp);
      field.distance(p - e, &Jm);
      if (!Jp.isApprox(Jm, 1e-6)) continue;
    }
    EXPECT_NEAR((J - Jn).norm(), 0.0, 1e-4) << p.transpose();
    EXPECT_NEAR(J.norm(), 1.0, 1e-9);  // a true distance field has unit gradient
  }
}

TEST(Primitives, SphereValuesAndGradient) {
  const SphereField s(Sphere{Vec3(1, 2, 3), 0.5});
  Vec3 J;
  EXPECT_NEAR(s.distance(Vec3(1, 2, 4), &J), 0.5, 1e-12);
  EXPECT_TRUE(J.isApprox(Vec3(0, 0, 1)));
  EXPECT_NEAR(s.distance(Vec3(1, 2, 3), &J), -0.5, 1e-12);
  EXPECT_NEAR(J.norm(), 1.0, 1e-12);
  expect_gradients_match(s, Vec3(0, 1, 2), Vec3(2, 3, 4), 1);
}

TEST(Primitives, BoxValuesAndGradient) {
  const BoxField3 b(Box3{Vec3(0, 0, 0), Vec3(2, 1, 0.5)});
  Vec3 J;
  EXPECT_NEAR(b.distance(Vec3(3, 0.5, 0.25), &J), 1.0, 1e-12);
  EXPECT_TRUE(J.isApprox(Vec3(1, 0, 0)));
  EXPECT_NEAR(b.distance(Vec3(3, 2, 0.25), &J), std::sqrt(2.0), 1e-12);  // beyond an edge
  EXPECT_NEAR(b.distance(Vec3(1, 0.5, 0.4), &J), -0.1, 1e-12);           // inside, near the top
  EXPECT_TRUE(J.isApprox(Vec3(0, 0, 1)));
  expect_gradients_match(b, Vec3(-1, -1, -1), Vec3(3, 2, 1.5), 2);
  EXPECT_THROW(BoxField3(Box3{Vec3(1, 0, 0), Vec3(0, 1, 1)}), Error);
}

TEST(Primitives, CylinderValuesAndGradient) {
  VerticalCylinder c;  // the default person: r 0.3 m, h 2.0 m, on the floor
  c.centre_xy_m = Vec2(1, -1);
  const CylinderField f(c);
  Vec3 J;
  EXPECT_NEAR(f.distance(Vec3(2, -1, 1), &J), 0.7, 1e-12);
  EXPECT_TRUE(J.isApprox(Vec3(1, 0, 0)));
  EXPECT_NEAR(f.distance(Vec3(1, -1, 2.5), &J), 0.5, 1e-12);  // above the top
  EXPECT_TRUE(J.isApprox(Vec3(0, 0, 1)));
  EXPECT_NEAR(f.distance(Vec3(1.7, -1, 2.3), &J), 0.5, 1e-12);  // beyond the rim
  EXPECT_TRUE(J.isApprox(Vec3(0.8, 0, 0.6)));
  EXPECT_NEAR(f.distance(Vec3(1.1, -1, 1.0), &J), -0.2, 1e-12);  // inside, nearest the side
  EXPECT_NEAR(f.distance(Vec3(1, -1, 1.0), &J), -0.3, 1e-12);    // on the axis
  EXPECT_NEAR(J.norm(), 1.0, 1e-12);
  expect_gradients_match(f, Vec3(0, -2, -0.5), Vec3(2, 0, 2.5), 3);
  c.radius_m = -1;
  EXPECT_THROW(CylinderField{c}, Error);
}

TEST(Primitives, DiscAndBox2) {
  const DiscField d(Disc{Vec2(0, 0), 1.0});
  Vec2 J;
  EXPECT_NEAR(d.distance(Vec2(3, 4), &J), 4.0, 1e-12);
  EXPECT_TRUE(J.isApprox(Vec2(0.6, 0.8)));
  const BoxField2 b(Box2{Vec2(0, 0), Vec2(1, 1)});
  EXPECT_NEAR(b.distance(Vec2(0.5, 0.9), &J), -0.1, 1e-12);
  EXPECT_TRUE(J.isApprox(Vec2(0, 1)));
}

}  // namespace
}  // namespace rhap::distance
