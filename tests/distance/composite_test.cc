#include "rhap/distance/composite.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/core/rng.h"
#include "rhap/distance/primitives.h"
#include "rhap/grid/occupancy.h"
#include "support/numeric.h"

namespace rhap::distance {
namespace {

std::shared_ptr<const GridDistanceField3> room_field() {
  grid::OccupancyGrid3 occ(
      grid::GridGeometry3::make(Vec3i(60, 50, 24), Vec3(-1.5, -1.25, 0.025), 0.05), 0);
  grid::mark_box(occ, Box3{Vec3(-1.5, -1.25, 0.0), Vec3(-1.4, 1.25, 1.2)});  // a wall
  grid::mark_box(occ, Box3{Vec3(0.5, 0.2, 0.0), Vec3(0.9, 0.6, 0.75)});      // a table
  return std::make_shared<GridDistanceField3>(GridDistanceField3::from_occupancy(occ));
}

Predictions walkers(double t0) {
  Predictions p;
  p.t0_s = t0;
  PersonPrediction a, b;
  for (int k = 0; k < 12; ++k) a.positions_m.push_back(Vec2(-1.0 + 0.15 * k, -0.5 + 0.05 * k));
  b.positions_m = {Vec2(0.8, -0.9), Vec2(0.7, -0.8)};  // fewer than n: the last is held
  p.people = {a, b};
  return p;
}

// Oracle: the composite by its definition, person by person.
double oracle(const DistanceField3& s, const Predictions& pred, const CompositeParams& params,
              const Vec3& p, double t) {
  double d = s.distance(p);
  for (size_t j = 0; j < pred.people.size(); ++j) {
    d = std::min(d, cylinder_distance(person_cylinder_at(pred, j, params, t), p));
  }
  return d;
}

TEST(PredictedPeople, InterpolatesHoldsAndGrows) {
  CompositeParams params;
  params.radius_growth_mps = 0.1;
  const Predictions p = walkers(10.0);
  // Between steps 2 and 3 of person 0.
  VerticalCylinder c = person_cylinder_at(p, 0, params, 10.0 + 1.25);
  EXPECT_TRUE(c.centre_xy_m.isApprox(Vec2(-1.0 + 0.15 * 2.5, -0.5 + 0.05 * 2.5)));
  EXPECT_NEAR(c.radius_m, 0.3 + 0.125, 1e-12);
  // Before t0: the first position, no growth.
  c = person_cylinder_at(p, 0, params, 3.0);
  EXPECT_TRUE(c.centre_xy_m.isApprox(Vec2(-1.0, -0.5)));
  EXPECT_NEAR(c.radius_m, 0.3, 1e-12);
  // Person 1 has two predictions: held after the second.
  c = person_cylinder_at(p, 1, params, 10.0 + 4.0);
  EXPECT_TRUE(c.centre_xy_m.isApprox(Vec2(0.7, -0.8)));
  // Beyond the n = 20 step horizon (9.5 s) the radius stops growing.
  EXPECT_NEAR(person_cylinder_at(p, 1, params, 100.0).radius_m, 0.3 + 0.1 * 9.5, 1e-12);
}

TEST(LazyComposite, EqualsDefinitionAndGradientIsNumeric) {
  const auto s = room_field();
  CompositeParams params;
  params.radius_growth_mps = 0.05;
  LazyCompositeField lazy(s, params);
  const Predictions pred = walkers(2.0);
  lazy.update(pred);
  Rng rng(5);
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(rng.uniform(-1.6, 1.6), rng.uniform(-1.3, 1.3), rng.uniform(0, 1.3));
    const double t = rng.uniform(0.0, 14.0);
    Vec3 J;
    const double d = lazy.distance(p, t, &J);
    EXPECT_DOUBLE_EQ(d, oracle(*s, pred, params, p, t));
    const Vec3 Jn =
        testing::numeric_gradient<3>([&](const Vec3& x) { return lazy.distance(x, t); }, p, 1e-7);
    if ((J - Jn).norm() > 1e-3) {
      // At a switch between minimising terms (or a medial axis) the numeric gradient is a blend.
      const Vec3 e = 1e-5 * Vec3::Ones();
      Vec3 Jp, Jm;
      lazy.distance(p + e, t, &Jp);
      lazy.distance(p - e, t, &Jm);
      if (!Jp.isApprox(Jm, 1e-6)) continue;
    }
    EXPECT_LT((J - Jn).norm(), 1e-3) << p.transpose() << " t " << t;
  }
}

TEST(LazyComposite, NoPeopleIsTheStaticField) {
  const auto s = room_field();
  LazyCompositeField lazy(s);
  const Vec3 p(0.1, 0.2, 0.3);
  EXPECT_EQ(lazy.distance(p, 0.0), s->distance(p));
  lazy.update(Predictions{});
  EXPECT_EQ(lazy.distance(p, 5.0), s->distance(p));
}

TEST(LazyComposite, AnUpdatedStaticMapReplacesTheStaticPart) {
  LazyCompositeField lazy(room_field());
  lazy.update(walkers(0.0));
  // A map that has learnt of a new obstacle: the composite answers with it, people included.
  grid::OccupancyGrid3 occ(
      grid::GridGeometry3::make(Vec3i(60, 50, 24), Vec3(-1.5, -1.25, 0.025), 0.05), 0);
  grid::mark_box(occ, Box3{Vec3(0.0, 0.0, 0.0), Vec3(0.2, 0.2, 1.0)});
  const auto updated =
      std::make_shared<GridDistanceField3>(GridDistanceField3::from_occupancy(occ));
  lazy.set_static_field(updated);
  for (const Vec3& p : {Vec3(0.1, 0.1, 0.5), Vec3(-1.0, -0.5, 0.5), Vec3(0.7, 0.4, 0.3)})
    EXPECT_DOUBLE_EQ(lazy.distance(p, 0.5), oracle(*updated, walkers(0.0), {}, p, 0.5));
  EXPECT_THROW(lazy.set_static_field(nullptr), Error);
}

TEST(MaterialisedComposite, ExactAtVoxelCentresAndStepsWithinTruncation) {
  const auto s = room_field();
  CompositeParams params;
  params.radius_growth_mps = 0.05;
  params.truncation_m = 0.6;
  LazyCompositeField lazy(s, params);
  MaterialisedCompositeField mat(s, params);
  const Predictions pred = walkers(1.0);
  lazy.update(pred);
  mat.update(pred);
  const auto& g = s->geometry();
  int64_t checked = 0;
  for (int k = 0; k < params.num_steps; ++k) {
    const double t = 1.0 + k * params.dt_s;
    for (int64_t l = 0; l < s->values().count(); l += 7) {
      const Vec3 p = g.centre_m(g.unravel(l));
      const double want = lazy.distance(p, t);
      const double got = mat.step_field(k).values()[l];
      if (want <= params.truncation_m) {
        ASSERT_NEAR(got, want, 1e-5) << "step " << k << " voxel " << l;
        ++checked;
      } else {
        ASSERT_GT(got, params.truncation_m - 1e-5);  // both are above the truncation
      }
      ASSERT_NEAR(mat.distance(p, t), got, 1e-6);
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(MaterialisedComposite, AgreesWithLazyBetweenVoxelsAndSteps) {
  const auto s = room_field();
  CompositeParams params;
  LazyCompositeField lazy(s, params);
  MaterialisedCompositeField mat(s, params);
  const Predictions pred = walkers(0.0);
  lazy.update(pred);
  mat.update(pred);
  Rng rng(9);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(rng.uniform(-1.4, 1.4), rng.uniform(-1.2, 1.2), rng.uniform(0.05, 1.1));
    // At the support times the only difference is trilinear interpolation of a 1-Lipschitz field:
    // at most a voxel diagonal (0.05·√3 m) where both are within the truncation.
    const double t = rng.integer(0, 19) * params.dt_s;
    const double dl = lazy.distance(p, t);
    if (dl > params.truncation_m - 0.1) continue;
    EXPECT_NEAR(mat.distance(p, t), dl, 0.05 * std::sqrt(3.0)) << p.transpose();
  }
}

TEST(MaterialisedComposite, BlendsBetweenStepsAndHoldsBeyond) {
  const auto s = room_field();
  MaterialisedCompositeField mat(s);
  mat.update(walkers(0.0));
  const Vec3 p(-0.5, -0.3, 1.0);
  const double d3 = mat.distance(p, 1.5), d4 = mat.distance(p, 2.0);
  EXPECT_NEAR(mat.distance(p, 1.75), 0.5 * (d3 + d4), 1e-9);
  EXPECT_EQ(mat.distance(p, 9.5), mat.distance(p, 50.0));
  EXPECT_EQ(mat.distance(p, -3.0), mat.distance(p, 0.0));
}

TEST(MaterialisedComposite, PeopleOutsideTheMapAffectOnlyWhatIsInReach) {
  const auto s = room_field();
  CompositeParams params;
  params.truncation_m = 1.0;
  MaterialisedCompositeField mat(s, params);
  LazyCompositeField lazy(s, params);
  Predictions pred;
  pred.people = {PersonPrediction{{Vec2(2.0, 0.0)}}, PersonPrediction{{Vec2(50.0, 1e9)}}};
  mat.update(pred);
  lazy.update(pred);
  // The first person stands beyond the map (last centre x = 1.45; its side at x = 1.7): voxels
  // within the truncation still see it; the second is far away and changes nothing.
  const Vec3 p(1.4, 0.0, 1.0);
  EXPECT_NEAR(mat.distance(p, 0.0), lazy.distance(p, 0.0), 1e-5);
  EXPECT_NEAR(lazy.distance(p, 0.0), 0.3, 1e-9);
}

TEST(Composite, BadInputIsRejectedAndKeepsThePreviousFields) {
  const auto s = room_field();
  MaterialisedCompositeField mat(s);
  LazyCompositeField lazy(s);
  mat.update(walkers(0.0));
  lazy.update(walkers(0.0));
  const Vec3 p(-0.9, -0.5, 1.0);
  const double before = mat.distance(p, 0.0);
  Predictions bad = walkers(0.0);
  bad.people[0].positions_m[3] = Vec2(NAN, 0);
  EXPECT_THROW(mat.update(bad), Error);
  EXPECT_THROW(lazy.update(bad), Error);
  EXPECT_EQ(mat.distance(p, 0.0), before);
  EXPECT_LT(lazy.distance(p, 0.0), 0.0);  // still inside person 0 at its first position
  bad = walkers(0.0);
  bad.people[1].positions_m.clear();
  EXPECT_THROW(mat.update(bad), Error);
  bad = walkers(NAN);
  EXPECT_THROW(lazy.update(bad), Error);
  CompositeParams params;
  params.dt_s = 0;
  EXPECT_THROW(LazyCompositeField(s, params), Error);
  params = CompositeParams{};
  params.radius_growth_mps = -1;
  EXPECT_THROW(MaterialisedCompositeField(s, params), Error);
  EXPECT_THROW(LazyCompositeField(nullptr), Error);
}

}  // namespace
}  // namespace rhap::distance
