#include "rhap/sim/rgbd_renderer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "rhap/core/error.h"
#include "rhap/io/scene.h"
#include "rhap/perception/camera.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {
namespace {

using perception::back_project;
using perception::PinholeIntrinsics;

// An 8 × 6 m room with a table, a shelf and a pillar.
io::Scene room_scene() {
  io::Scene s;
  s.name = "room";
  auto wall = [&](Vec2 a, Vec2 b) {
    io::WallSegment w;
    w.from_m = a;
    w.to_m = b;
    w.thickness_m = 0.1;
    w.height_m = 2.5;
    s.walls.push_back(w);
  };
  wall({-4, -3}, {4, -3});
  wall({4, -3}, {4, 3});
  wall({4, 3}, {-4, 3});
  wall({-4, 3}, {-4, -3});
  Box3 table;
  table.min_m = Vec3(1.5, -2.0, 0.0);
  table.max_m = Vec3(2.7, -1.2, 0.75);
  Box3 shelf;
  shelf.min_m = Vec3(3.4, 0.5, 0.0);
  shelf.max_m = Vec3(3.9, 2.2, 1.8);
  s.boxes = {table, shelf};
  VerticalCylinder pillar;
  pillar.centre_xy_m = Vec2(0.8, 1.6);
  pillar.radius_m = 0.2;
  pillar.height_m = 2.5;
  s.cylinders = {pillar};
  return s;
}

std::vector<RenderPerson> some_people() {
  return {person_with_colours(0, Vec2(2.0, 0.3), M_PI, 1.3, 0.7),
          person_with_colours(1, Vec2(3.0, -1.0), 2.2, 1.0, 2.9),
          person_with_colours(4, Vec2(1.2, -0.5), -0.4, 0.0, 0.0)};
}

const perception::Isometry3 kCamera =
    perception::camera_pose_looking(Vec3(-2.5, -0.3, 1.1), 0.05, 0.2);

// Distance from a map point to the nearest surface of the static world.
double world_surface(const RenderWorld& world, const Vec3& p) {
  double best = world.floor ? std::abs(p.z() - world.floor_z_m) : INFINITY;
  for (const Solid& s : world.solids) best = std::min(best, surface_distance(s.shape, p));
  return best;
}

// ... and of one person's body.
double body_surface(const RenderPerson& person, const Vec3& p) {
  double best = INFINITY;
  for (const Solid& s : person_body(person)) best = std::min(best, surface_distance(s.shape, p));
  return best;
}

TEST(RgbdRenderer, DepthOfPlanesAndBoxFacesIsAnalytic) {
  RenderWorld world;
  world.floor = false;
  Box3 wall;
  wall.min_m = Vec3(3.0, -20, -20);
  wall.max_m = Vec3(3.2, 20, 20);
  world.add_box(wall, Material{});
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto T = perception::camera_pose_looking(Vec3(0, 0, 1.0), 0.0, 0.0);
  const auto f = render(world, {}, K, T, 1.5, RenderParams::exact());
  EXPECT_EQ(f.rgb_stamp_s, 1.5);
  EXPECT_EQ(f.depth_stamp_s, 1.5);
  ASSERT_TRUE(f.map_T_camera.has_value());
  perception::validate(f);
  for (float z : f.depth_m.data) ASSERT_NEAR(z, 3.0, 1e-6);
  // Image sizes that are not a multiple of the tile size, and an off-centre principal point.
  PinholeIntrinsics odd = K;
  odd.width = 101;
  odd.height = 77;
  odd.cx = 40.3;
  odd.cy = 41.9;
  const auto o = render(world, {}, odd, T, 0.0, RenderParams::exact());
  ASSERT_TRUE(o.depth_m.same_size(101, 77));
  for (float z : o.depth_m.data) ASSERT_NEAR(z, 3.0, 1e-6);

  // The floor seen by a tilted camera: every pixel's back-projection lies on z = 0.
  RenderWorld floor_only;
  const auto Tf = perception::camera_pose_looking(Vec3(0.3, -0.2, 1.2), 0.7, 0.6);
  const auto g = render(floor_only, {}, K, Tf, 0.0, RenderParams::exact());
  int64_t valid = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z = g.depth_m.at(u, v);
      // Rays above the horizon see nothing.
      const Vec3 d = Tf.linear() * back_project(K, u + 0.5, v + 0.5, 1.0);
      if (d.z() >= 0) {
        ASSERT_TRUE(std::isnan(z)) << u << "," << v;
        continue;
      }
      const double expected = -1.2 / d.z();  // d has optical z = 1: the depth itself
      ASSERT_NEAR(z, expected, 1e-6 * std::max(1.0, expected)) << u << "," << v;
      const Vec3 p = Tf * back_project(K, u + 0.5, v + 0.5, z);
      ASSERT_NEAR(p.z(), 0.0, 1e-5);
      ++valid;
    }
  EXPECT_GT(valid, int64_t{K.width * K.height} / 2);

  // A box face seen obliquely: the depth is that of the plane x = 1 along each ray.
  RenderWorld box_world;
  box_world.floor = false;
  Box3 b;
  b.min_m = Vec3(1.0, -0.5, 0.5);
  b.max_m = Vec3(1.6, 0.5, 1.5);
  box_world.add_box(b, Material{});
  const auto Tb = perception::camera_pose_looking(Vec3(0, 0.1, 1.05), 0.1, 0.05);
  const auto h = render(box_world, {}, K, Tb, 0.0, RenderParams::exact());
  int64_t on_face = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Vec3 d = Tb.linear() * back_project(K, u + 0.5, v + 0.5, 1.0);
      const double t = (1.0 - Tb.translation().x()) / d.x();  // plane x = 1
      const Vec3 p = Tb.translation() + t * d;
      if (std::abs(p.y()) < 0.49 && p.z() > 0.51 && p.z() < 1.49) {
        ASSERT_NEAR(h.depth_m.at(u, v), t, 1e-6) << u << "," << v;
        ++on_face;
      }
    }
  EXPECT_GT(on_face, 10000);
}

TEST(RgbdRenderer, EveryDepthPixelBackProjectsOntoASurface) {
  const RenderWorld world = render_world_from_scene(room_scene());
  const auto people = some_people();
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto f = render(world, people, K, kCamera, 0.0, RenderParams::exact());
  int64_t person_pixels = 0;
  double worst = 0.0;
  for (int v = 0; v < K.height; v += 2)
    for (int u = 0; u < K.width; u += 2) {
      const float z = f.depth_m.at(u, v);
      ASSERT_TRUE(std::isfinite(z)) << "the room is closed: " << u << "," << v;
      const Vec3 p = kCamera * back_project(K, u + 0.5, v + 0.5, z);
      // A labelled pixel lies on that person's body, any other on the static world.
      const uint16_t label = f.truth_instances.at(u, v);
      double d = INFINITY;
      if (label == 0) {
        d = world_surface(world, p);
      } else {
        for (const RenderPerson& person : people)
          if (person.id + 1 == label) d = body_surface(person, p);
        ++person_pixels;
      }
      worst = std::max(worst, d);
      ASSERT_LT(d, 1e-5) << u << "," << v << " label " << label;
    }
  EXPECT_GT(person_pixels, 2000);
  RecordProperty("worst_surface_distance_m", std::to_string(worst));
}

TEST(RgbdRenderer, PersonLabelsLieInsideTheirCylinder) {
  const RenderWorld world = render_world_from_scene(room_scene());
  const auto people = some_people();
  const PinholeIntrinsics K = perception::realsense_640x480();
  const auto f = render(world, people, K, kCamera, 0.0, RenderParams::exact());
  std::vector<int64_t> count(6, 0);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const uint16_t l = f.truth_instances.at(u, v);
      if (l == 0) continue;
      const auto it = std::find_if(people.begin(), people.end(),
                                   [&](const RenderPerson& p) { return p.id + 1 == l; });
      ASSERT_NE(it, people.end()) << "label " << l;
      const Vec3 p = kCamera * back_project(K, u + 0.5, v + 0.5, f.depth_m.at(u, v));
      ASSERT_LE((p.head<2>() - it->position_m).norm(), 0.3) << u << "," << v;
      ASSERT_GE(p.z(), -1e-6);
      ASSERT_LE(p.z(), 2.0);
      ++count[l];
    }
  EXPECT_GT(count[1], 1000);
  EXPECT_GT(count[2], 1000);
  EXPECT_GT(count[5], 1000);
}

TEST(RgbdRenderer, PersonBehindAWallIsNotVisible) {
  RenderWorld world;
  io::WallSegment w;
  w.from_m = Vec2(3.0, -4.0);
  w.to_m = Vec2(3.0, 4.0);
  w.height_m = 2.5;
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto T = perception::camera_pose_looking(Vec3(0, 0, 1.2), 0.0, 0.1);
  const std::vector<RenderPerson> person = {person_with_colours(3, Vec2(5.0, 0.2), 0.0, 1.2, 1.0)};
  auto labelled = [&](const RenderWorld& wd) {
    const auto f = render(wd, person, K, T, 0.0, RenderParams::exact());
    return std::count(f.truth_instances.data.begin(), f.truth_instances.data.end(), 4);
  };
  EXPECT_GT(labelled(world), 2000);
  world.add_wall(w, Material{});
  EXPECT_EQ(labelled(world), 0);
}

// σ of the depth of a fronto-parallel wall at distance z, over most of the image.
double measured_sigma(double z, double* mean) {
  RenderWorld world;
  world.floor = false;
  Box3 wall;
  wall.min_m = Vec3(z, -50, -50);
  wall.max_m = Vec3(z + 0.2, 50, 50);
  world.add_box(wall, Material{});
  RenderParams params;
  params.depth.quantise = false;
  params.depth.edge_dropout_probability = 0.0;
  params.depth.random_dropout_probability = 0.0;
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto T = perception::camera_pose_looking(Vec3(0, 0, 1.0), 0.0, 0.0);
  const auto f = render(world, {}, K, T, 0.0, params, 11);
  double s = 0, s2 = 0;
  int64_t n = 0;
  for (float d : f.depth_m.data) {
    if (!std::isfinite(d)) continue;
    s += d - z, s2 += (d - z) * (d - z), ++n;
  }
  EXPECT_GT(n, int64_t{K.width * K.height} * 99 / 100);
  *mean = s / n;
  return std::sqrt(s2 / n - (s / n) * (s / n));
}

TEST(RgbdRenderer, DepthNoiseFollowsTheModel) {
  const DepthNoiseParams p;
  for (double z : {2.0, 4.0}) {
    double mean = 0;
    const double sigma = measured_sigma(z, &mean);
    const double model =
        p.sigma_base_m + p.sigma_quadratic_per_m * (z - p.sigma_offset_m) * (z - p.sigma_offset_m);
    EXPECT_NEAR(sigma, model, 0.1 * model) << "z = " << z;
    EXPECT_NEAR(mean, 0.0, 0.02 * model) << "z = " << z;  // unbiased (4·σ/√N ≈ 0.007σ)
  }
}

TEST(RgbdRenderer, RangeLimitsQuantisationAndEdgeDropouts) {
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto T = perception::camera_pose_looking(Vec3(0, 0, 1.0), 0.0, 0.0);
  auto wall_at = [](double x) {
    RenderWorld w;
    w.floor = false;
    Box3 b;
    b.min_m = Vec3(x, -50, -50);
    b.max_m = Vec3(x + 0.2, 50, 50);
    w.add_box(b, Material{});
    return w;
  };
  const RenderParams noisy;
  for (double x : {0.3, 9.0}) {
    const auto f = render(wall_at(x), {}, K, T, 0.0, noisy, 3);
    EXPECT_EQ(perception::valid_depth_pixels(f.depth_m), 0) << x;
    const auto g = render(wall_at(x), {}, K, T, 0.0, RenderParams::exact(), 3);
    EXPECT_EQ(perception::valid_depth_pixels(g.depth_m), int64_t{K.width * K.height}) << x;
  }
  // Quantised depths are f·B/(k·step) for integers k.
  const auto q = render(wall_at(3.0), {}, K, T, 0.0, noisy, 4);
  const DepthNoiseParams& dp = noisy.depth;
  int64_t valid = 0;
  for (float z : q.depth_m.data) {
    if (!std::isfinite(z)) continue;
    const double k = dp.disparity_focal_px * dp.disparity_baseline_m / z / dp.disparity_step_px;
    ASSERT_NEAR(k, std::round(k), 1e-3);
    ++valid;
  }
  EXPECT_GT(valid, int64_t{K.width * K.height} * 99 / 100);

  // With edge dropout probability 1, every pixel next to a depth jump has no return.
  RenderWorld room = render_world_from_scene(room_scene());
  RenderParams edges;
  edges.depth.edge_dropout_probability = 1.0;
  edges.depth.random_dropout_probability = 0.0;
  const auto e = render(room, some_people(), K, kCamera, 0.0, edges, 5);
  const auto x = render(room, some_people(), K, kCamera, 0.0, RenderParams::exact(), 5);
  int64_t jumps = 0;
  for (int v = 1; v + 1 < K.height; ++v)
    for (int u = 1; u + 1 < K.width; ++u) {
      const double z = x.depth_m.at(u, v);
      const bool jump = std::abs(x.depth_m.at(u + 1, v) - z) > 0.1 ||
                        std::abs(x.depth_m.at(u - 1, v) - z) > 0.1 ||
                        std::abs(x.depth_m.at(u, v + 1) - z) > 0.1 ||
                        std::abs(x.depth_m.at(u, v - 1) - z) > 0.1;
      if (!jump) continue;
      ++jumps;
      ASSERT_TRUE(std::isnan(e.depth_m.at(u, v))) << u << "," << v;
    }
  EXPECT_GT(jumps, 500);
}

TEST(RgbdRenderer, DeterministicPerSeedAndThreadCount) {
  const RenderWorld world = render_world_from_scene(room_scene());
  const auto people = some_people();
  const PinholeIntrinsics K = perception::xtion_640x480();
  const auto a = render(world, people, K, kCamera, 0.0, {}, 42);
  const auto b = render(world, people, K, kCamera, 0.0, {}, 42);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto c = render(world, people, K, kCamera, 0.0, {}, 42);
  omp_set_num_threads(threads);
  const auto d = render(world, people, K, kCamera, 0.0, {}, 43);
  auto same_depth = [](const perception::DepthImage& x, const perception::DepthImage& y) {
    for (size_t i = 0; i < x.data.size(); ++i) {
      const bool nx = std::isnan(x.data[i]), ny = std::isnan(y.data[i]);
      if (nx != ny || (!nx && x.data[i] != y.data[i])) return false;
    }
    return true;
  };
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_TRUE(same_depth(a.depth_m, b.depth_m));
  EXPECT_EQ(a.rgb.data, c.rgb.data);
  EXPECT_TRUE(same_depth(a.depth_m, c.depth_m));
  EXPECT_EQ(a.truth_instances.data, c.truth_instances.data);
  EXPECT_NE(a.rgb.data, d.rgb.data);
  EXPECT_FALSE(same_depth(a.depth_m, d.depth_m));
  EXPECT_EQ(a.truth_instances.data, d.truth_instances.data);  // labels are noise-free
}

TEST(RgbdRenderer, RejectsBadInputWithClearMessages) {
  const RenderWorld world;
  const PinholeIntrinsics good = perception::xtion_640x480();
  auto message = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "(no rhap::Error)";
  };
  PinholeIntrinsics bad = good;
  bad.fx = 0.0;
  EXPECT_NE(message([&] { render(world, {}, bad, kCamera, 0.0); }).find("fx"), std::string::npos);
  perception::Isometry3 T = kCamera;
  T.translation().x() = NAN;
  EXPECT_NE(message([&] { render(world, {}, good, T, 0.0); }).find("map_T_camera"),
            std::string::npos);
  EXPECT_NE(message([&] { render(world, {}, good, kCamera, NAN); }).find("stamp_s"),
            std::string::npos);
  RenderPerson p = person_with_colours(2, Vec2(NAN, 1.0));
  const std::string m = message([&] { render(world, {p}, good, kCamera, 0.0); });
  EXPECT_NE(m.find("person 2"), std::string::npos) << m;
  EXPECT_NE(m.find("position_m"), std::string::npos) << m;
  p = person_with_colours(2, Vec2(1.0, 1.0));
  p.height_m = 2.3;
  EXPECT_NE(message([&] { render(world, {p}, good, kCamera, 0.0); }).find("height_m"),
            std::string::npos);
  RenderParams params;
  params.depth.max_range_m = 0.1;
  EXPECT_NE(message([&] { render(world, {}, good, kCamera, 0.0, params); }).find("max_range_m"),
            std::string::npos);
  RenderWorld broken;
  Box3 b;
  b.min_m = Vec3(1, 1, 1);
  b.max_m = Vec3(0, 2, 2);  // min > max
  broken.add_box(b, Material{});
  EXPECT_NE(message([&] { render(broken, {}, good, kCamera, 0.0); }).find("solid 0"),
            std::string::npos);
}

TEST(RenderPersonBody, FitsItsCylinderWithHumanProportions) {
  for (double height : {1.55, 1.75, 1.95})
    for (double speed : {0.0, 0.6, 1.2, 1.8})
      for (int k = 0; k < 16; ++k) {
        RenderPerson p = person_with_colours(k, Vec2(1.0, -2.0), 0.4 * k, speed, 0.41 * k);
        p.height_m = height;
        const auto parts = person_body(p);
        double top = -INFINITY, bottom = INFINITY, extent = 0;
        for (const Solid& s : parts) {
          EXPECT_EQ(s.label, k + 1);
          std::visit(
              [&](const auto& sh) {
                using T = std::decay_t<decltype(sh)>;
                auto point = [&](const Vec3& c, double r_xy, double r_z) {
                  extent = std::max(extent, (c.head<2>() - p.position_m).norm() + r_xy);
                  top = std::max(top, c.z() + r_z);
                  bottom = std::min(bottom, c.z() - r_z);
                };
                if constexpr (std::is_same_v<T, Capsule>) {
                  point(sh.a_m, sh.radius_m, sh.radius_m);
                  point(sh.b_m, sh.radius_m, sh.radius_m);
                } else if constexpr (std::is_same_v<T, OrientedBox>) {
                  for (int i = 0; i < 8; ++i) {
                    const Vec3 sgn((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
                    point(sh.centre_m + sh.map_R_box * sgn.cwiseProduct(sh.half_extents_m), 0, 0);
                  }
                } else if constexpr (std::is_same_v<T, Ellipsoid>) {
                  // Exact extents from the support function √(uᵀ A u), A = R S² Rᵀ: along z
                  // √A_zz; horizontally at most √λ_max of A's x-y block.
                  const Eigen::Matrix3d A = sh.map_R_axes *
                                            sh.semi_axes_m.cwiseAbs2().asDiagonal() *
                                            sh.map_R_axes.transpose();
                  const Eigen::Matrix2d Axy = A.topLeftCorner<2, 2>();
                  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Axy);
                  point(sh.centre_m, std::sqrt(eig.eigenvalues().maxCoeff()), std::sqrt(A(2, 2)));
                }
              },
              s.shape);
        }
        EXPECT_LE(extent, 0.3) << height << " " << speed << " " << k;
        EXPECT_NEAR(bottom, 0.0, 1e-9);  // a foot on the floor
        EXPECT_LE(top, 2.0);
        EXPECT_NEAR(top, height, 0.05 * height);
      }
}

TEST(RenderPersonBody, GaitPhaseAdvancesOneCyclePerStride) {
  EXPECT_NEAR(advance_gait_phase(0.0, 1.4, 0.5), M_PI, 1e-12);
  EXPECT_NEAR(advance_gait_phase(1.0, 1.4, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(advance_gait_phase(0.0, 0.7, 1.0, 0.7), 0.0, 1e-12);
  EXPECT_THROW(advance_gait_phase(0.0, 1.0, 1.0, 0.0), Error);
}

TEST(RgbdRenderer, AntialiasingChangesOnlySilhouetteColours) {
  const RenderWorld world = render_world_from_scene(room_scene());
  const PinholeIntrinsics K = perception::xtion_640x480();
  RenderParams plain = RenderParams::exact();
  RenderParams aa = plain;
  aa.rgb.antialias = true;
  const auto a = render(world, some_people(), K, kCamera, 0.0, plain);
  const auto b = render(world, some_people(), K, kCamera, 0.0, aa);
  EXPECT_EQ(a.truth_instances.data, b.truth_instances.data);
  int64_t changed = 0;
  for (int v = 1; v + 1 < K.height; ++v)
    for (int u = 1; u + 1 < K.width; ++u) {
      ASSERT_EQ(a.depth_m.at(u, v), b.depth_m.at(u, v));
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs |= a.rgb.at(u, v, c) != b.rgb.at(u, v, c);
      changed += differs;
    }
  // Silhouettes only: a few per cent of the pixels.
  EXPECT_GT(changed, 1000);
  EXPECT_LT(changed, K.width * K.height / 10);
}

TEST(RenderPersonBody, AnimatorKeepsPhaseAndHeadingPerWalker) {
  PeopleAnimator animator;
  WalkerState w;
  w.id = 7;
  w.phase = WalkerState::Phase::kWalking;
  w.position_m = Vec2(1.0, 2.0);
  w.velocity_mps = Vec2(0.0, 1.4);
  WalkerState waiting;
  waiting.id = 8;  // not present: left out
  auto people = animator.update({w, waiting}, 0.0);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].id, 7);
  EXPECT_NEAR(people[0].heading_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(people[0].gait_phase_rad, 0.0, 1e-12);
  people = animator.update({w}, 0.25);  // a quarter stride at 1.4 m/s
  EXPECT_NEAR(people[0].gait_phase_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(people[0].speed_mps, 1.4, 1e-12);
  w.velocity_mps = Vec2::Zero();  // stops: heading kept, standing pose
  people = animator.update({w}, 0.5);
  EXPECT_NEAR(people[0].heading_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(people[0].speed_mps, 0.0);
  EXPECT_EQ(people[0].shirt.r, person_with_colours(7, Vec2::Zero()).shirt.r);
}

TEST(RenderWorldFromScene, BuildsWallsBoxesAndCylinders) {
  const RenderWorld w = render_world_from_scene(room_scene());
  EXPECT_TRUE(w.floor);
  ASSERT_EQ(w.solids.size(), 2u + 1u + 4u);
  // The first wall (y = −3, 0.1 m thick): its inner face at y = −2.95, up to 2.5 m.
  const Shape& wall = w.solids[3].shape;
  EXPECT_NEAR(surface_distance(wall, Vec3(0.0, -2.95, 1.0)), 0.0, 1e-12);
  EXPECT_NEAR(surface_distance(wall, Vec3(0.0, -3.0, 2.5)), 0.0, 1e-12);
  EXPECT_NEAR(surface_distance(wall, Vec3(0.0, -2.5, 1.0)), 0.45, 1e-12);
  EXPECT_NEAR(surface_distance(w.solids[2].shape, Vec3(1.0, 1.6, 1.0)), 0.0, 1e-12);
}

}  // namespace
}  // namespace rhap::sim
