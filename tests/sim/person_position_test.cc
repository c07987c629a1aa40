// Body positions of rendered people: the visible-surface → body-axis offset o(α) of the localizer
// (person_localizer.h) against the rendered bodies' true axes, seen from the front and the side,
// with and without the heading. Oracle: the position the renderer put the person at.
#include <gtest/gtest.h>

#include <cmath>

#include "rhap/perception/camera.h"
#include "rhap/perception/person_localizer.h"
#include "rhap/perception/truth_segmenter.h"
#include "rhap/sim/person_body.h"
#include "rhap/sim/render_world.h"
#include "rhap/sim/rgbd_renderer.h"

namespace rhap::sim {
namespace {

struct Errors {
  double with_heading_m = 0.0, without_heading_m = 0.0;
};

// Mean floor-position error over walkers at 2–4 m in front of a head-height camera, heading at
// angle alpha to the viewing ray, at several gait phases.
Errors mean_errors(double alpha_rad) {
  const RenderWorld world;  // nothing but the people
  const perception::PinholeIntrinsics K = perception::xtion_640x480();
  const perception::Isometry3 pose = perception::camera_pose_looking(Vec3(0, 0, 1.0), 0.0, 0.0);
  const perception::LocalizerParams params;
  Errors e;
  int n = 0;
  for (double range : {2.0, 3.0, 4.0})
    for (double phase : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
      const Vec2 truth(range, 0.2);
      const double heading = std::atan2(truth.y(), truth.x()) + alpha_rad;
      const RenderPerson p = person_with_colours(0, truth, heading, 1.2, phase);
      const perception::RgbdFrame f = render(world, {p}, K, pose, 0.0, {}, 7 + n);
      const auto d =
          perception::localize_people(f, perception::TruthSegmenter().segment(f), params);
      EXPECT_EQ(d.size(), 1u) << "range " << range << ", phase " << phase;
      if (d.size() != 1) continue;
      const Vec2 h(std::cos(heading), std::sin(heading));
      e.with_heading_m +=
          (perception::position_with_heading(d[0], params, h).head<2>() - truth).norm();
      e.without_heading_m += (d[0].position_m.head<2>() - truth).norm();
      ++n;
    }
  e.with_heading_m /= std::max(n, 1);
  e.without_heading_m /= std::max(n, 1);
  return e;
}

TEST(RenderedPersonPosition, TheHeadingPlacesWalkersOnTheirAxisFromTheFrontAndTheSide) {
  const Errors front = mean_errors(M_PI);     // walking towards the camera
  const Errors back = mean_errors(0.0);       // walking away
  const Errors side = mean_errors(M_PI / 2);  // crossing
  // With the heading: within 3 cm of the axis from every side.
  EXPECT_LT(front.with_heading_m, 0.03);
  EXPECT_LT(back.with_heading_m, 0.03);
  EXPECT_LT(side.with_heading_m, 0.03);
  // Without it the mean offset is ≈ 3 cm short side-on and ≈ 2–3 cm long front-on: the heading
  // helps both.
  EXPECT_LT(side.with_heading_m, side.without_heading_m - 0.01);
  EXPECT_LT(front.with_heading_m, front.without_heading_m - 0.01);
}

}  // namespace
}  // namespace rhap::sim
