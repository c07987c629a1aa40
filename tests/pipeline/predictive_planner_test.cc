// The integrated framework without the simulator: person positions (or hand-made RGB-D frames)
// in, predictions, composite fields and a receding-horizon plan out.
#include "rhap/pipeline/predictive_planner.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/scenario.h"
#include "rhap/perception/segmenter.h"
#include "rhap/pipeline/rgbd_front_end.h"
#include "rhap/robot/registry.h"

namespace rhap::pipeline {
namespace {

const std::string kScenario =
    std::string(RHAP_SOURCE_DIR) + "/examples/scenarios/change_of_places.yaml";

struct World {
  io::Scenario sc = io::read_scenario(kScenario);
  grid::OccupancyGrid3 occ = io::rasterise3(sc.scene);
  std::shared_ptr<const distance::GridDistanceField3> field =
      std::make_shared<distance::GridDistanceField3>(
          distance::GridDistanceField3::from_occupancy(occ));
  std::shared_ptr<const distance::GridDistanceField2> floor =
      std::make_shared<distance::GridDistanceField2>(
          distance::signed_distance(grid::collapse_height_band(occ)), distance::Outside::kFree);

  PredictivePlanner planner(PredictionMode mode) const {
    PipelineParams pp = PipelineParams::hsr_among_people();
    pp.mode = mode;
    pp.planner.budget_clock = planning::BudgetClock::kModel;
    PredictivePlanner p(robot::make_robot("hsr"), field, floor, sc.person_goals_m, pp);
    p.set_goal(sc.goal_q);
    return p;
  }
};

TEST(PredictivePlanner, PlansToTheGoalWithNobodyAround) {
  const World w;
  PredictivePlanner p = w.planner(PredictionMode::kRhap);
  const CycleReport r = p.cycle(0.0, w.sc.start_q, VecX::Zero(8));
  EXPECT_TRUE(r.predictions.people.empty());
  EXPECT_EQ(r.plan.action, planning::CycleAction::kReplanned) << r.plan.message;
  ASSERT_TRUE(p.planner().has_trajectory());
  const planning::Trajectory& t = p.planner().trajectory();
  EXPECT_LT((t.q(t.size() - 1) - w.sc.goal_q).norm(), 1e-2);
}

// A person walking along +y at 1 m/s, observed for 3.2 s.
void observe_walker(PredictivePlanner& p, double t_now, const Vec2& at_now) {
  std::vector<PersonObservation> obs;
  for (double t = t_now - 3.2; t <= t_now + 1e-9; t += 0.1)
    obs.push_back({7, t, at_now + Vec2(0.0, 1.0) * (t - t_now)});
  p.observe(obs);
}

TEST(PredictivePlanner, PredictsEachModeAsDocumented) {
  const World w;
  const Vec2 at(1.0, -1.5);
  for (PredictionMode mode : {PredictionMode::kNone, PredictionMode::kCvm, PredictionMode::kRhap}) {
    SCOPED_TRACE(to_string(mode));
    PredictivePlanner p = w.planner(mode);
    observe_walker(p, 4.0, at);
    const CycleReport r = p.cycle(4.0, w.sc.start_q, VecX::Zero(8));
    ASSERT_EQ(r.predictions.people.size(), 1u);
    ASSERT_EQ(r.person_ids, std::vector<int>{7});
    const std::vector<Vec2>& path = r.predictions.people[0].positions_m;
    EXPECT_LT((path.front() - at).norm(), 0.05);
    if (mode == PredictionMode::kNone) {
      EXPECT_EQ(path.size(), 1u);  // held where last seen
    } else {
      // Walking on along +y at about 1 m/s (the composite's steps are 0.5 s); CVM straight on,
      // rhap bending towards the goal the heading points at.
      ASSERT_GE(path.size(), 3u);
      EXPECT_GT(path[2].y() - path[0].y(), 0.6);
      EXPECT_LT(std::abs(path[2].x() - path[0].x()), mode == PredictionMode::kCvm ? 0.05 : 0.6);
    }
    EXPECT_NE(r.plan.action, planning::CycleAction::kGoalReached);
  }
}

TEST(PredictivePlanner, ForgetsPeopleNotSeenForAWhile) {
  const World w;
  PredictivePlanner p = w.planner(PredictionMode::kCvm);
  observe_walker(p, 4.0, Vec2(1.0, -1.5));
  EXPECT_EQ(p.cycle(4.0, w.sc.start_q, VecX::Zero(8)).predictions.people.size(), 1u);
  // forget_after_s = 2 s later, nobody is composited.
  EXPECT_TRUE(p.cycle(6.5, w.sc.start_q, VecX::Zero(8)).predictions.people.empty());
}

// A hand-made frame: a camera 1 m up at the origin looking along +x at a wall 4 m away, and a
// person (truth label 1) 2 m in front of it.
perception::RgbdFrame frame_with_person(double t_s, double person_y_m) {
  perception::RgbdFrame f;
  f.intrinsics.width = 160;
  f.intrinsics.height = 120;
  f.intrinsics.fx = f.intrinsics.fy = 100.0;
  f.intrinsics.cx = 80.0;
  f.intrinsics.cy = 60.0;
  f.rgb_stamp_s = f.depth_stamp_s = t_s;
  f.rgb = perception::RgbImage(160, 120, 128);
  f.depth_m = perception::DepthImage(160, 120, 4.0f);
  f.truth_instances = perception::LabelImage(160, 120, 0);
  f.map_T_camera = perception::camera_pose_looking(Vec3(0.0, 0.0, 1.0), 0.0, 0.0);
  // The person: 0.4 m wide, from the floor to 1.7 m, at x = 2 m (u = cx − fx·y/x).
  const int u0 = static_cast<int>(80.0 - 100.0 * (person_y_m + 0.2) / 2.0);
  const int u1 = static_cast<int>(80.0 - 100.0 * (person_y_m - 0.2) / 2.0);
  const int v0 = static_cast<int>(60.0 - 100.0 * 0.7 / 2.0), v1 = 119;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      f.depth_m.at(u, v) = 2.0f;
      f.truth_instances.at(u, v) = 2;  // person id 1
    }
  return f;
}

TEST(RgbdFrontEnd, FramesBecomeTrackedPeopleForThePlanner) {
  const World w;
  PredictivePlanner p = w.planner(PredictionMode::kCvm);
  RgbdFrontEnd front(perception::make_segmenter("truth"), FrontEndParams{});
  FrontEndStep last;
  for (int k = 0; k < 10; ++k) {
    last = front.process(frame_with_person(0.1 * k, 0.05 * k));
    p.observe(last);
  }
  ASSERT_EQ(last.observations.size(), 1u);
  const PersonObservation& o = last.observations[0];
  EXPECT_DOUBLE_EQ(o.t_s, 0.9);
  // The visible surface is at x = 2 m; the body axis a little behind it.
  EXPECT_NEAR(o.position_m.x(), 2.1, 0.1);
  EXPECT_NEAR(o.position_m.y(), 0.45, 0.1);
  EXPECT_FALSE(last.map_changed);  // no static map kept
  const CycleReport r = p.cycle(0.9, w.sc.start_q, VecX::Zero(8));
  ASSERT_EQ(r.predictions.people.size(), 1u);
  EXPECT_LT((r.predictions.people[0].positions_m[0] - o.position_m).norm(), 0.1);
}

TEST(RgbdFrontEnd, KeepsTheStaticMapFromPeopleFreeDepth) {
  const World w;
  FrontEndParams fp;
  fp.map_from_camera = true;
  fp.map.geometry = w.occ.geometry();
  RgbdFrontEnd front(perception::make_segmenter("truth"), fp, &w.occ);
  ASSERT_NE(front.static_map(), nullptr);
  const FrontEndStep s = front.process(frame_with_person(0.0, 0.0));
  ASSERT_TRUE(s.map_update.has_value());
  EXPECT_GT(s.map_update->rays, 0);
  if (s.map_changed) {
    EXPECT_NE(s.static_field, nullptr);
    EXPECT_NE(s.floor_field, nullptr);
  }
  // Without a pose the frame is refused, saying why.
  perception::RgbdFrame no_pose = frame_with_person(0.1, 0.0);
  no_pose.map_T_camera.reset();
  EXPECT_THROW(front.process(no_pose), Error);
  fp.map.geometry = {};
  EXPECT_THROW(RgbdFrontEnd(perception::make_segmenter("truth"), fp), Error);
}

}  // namespace
}  // namespace rhap::pipeline
