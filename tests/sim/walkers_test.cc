#include "rhap/sim/walkers.h"

#include <gtest/gtest.h>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/io/scene.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/evaluate.h"
#include "rhap/prediction/goals.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/sim/arena.h"
#include "rhap/sim/walker_dataset.h"

namespace rhap::sim {
namespace {

grid::Grid<float, 2> arena_sdf() {
  return distance::signed_distance(io::rasterise2(oxford_ihm_arena()));
}

TEST(Walkers, FollowTheirRouteAroundObstaclesAtHumanSpeeds) {
  const auto sdf = arena_sdf();
  WalkerWorld world(sdf, oxford_ihm_goals(), WalkerParams{}, 7);
  WalkerSpec spec;
  spec.id = 1;
  spec.start_m = oxford_ihm_goals()[0];
  spec.route = {1, 3, 2};
  world.add(spec);
  double max_speed = 0.0, min_clearance = INFINITY;
  for (int i = 0; i < 900 && world.walkers()[0].phase != WalkerState::Phase::kDone; ++i) {
    world.step(0.1);
    const WalkerState& s = world.walkers()[0];
    max_speed = std::max(max_speed, s.velocity_mps.norm());
    min_clearance = std::min(min_clearance, world.field().distance(s.position_m));
  }
  const WalkerState& s = world.walkers()[0];
  EXPECT_EQ(s.phase, WalkerState::Phase::kDone);
  EXPECT_EQ(s.goals_reached, 3);
  EXPECT_LT((s.position_m - oxford_ihm_goals()[2]).norm(), 0.6);
  EXPECT_GT(max_speed, 0.9);
  EXPECT_LT(max_speed, 1.4 * 1.3 + 1e-9);
  EXPECT_GT(min_clearance, 0.1);  // never inside furniture
  EXPECT_EQ(world.arrivals()[1], 1);
}

TEST(Walkers, GiveWayToTheRobotOnlyAtCloseRange) {
  const auto sdf = arena_sdf();
  WalkerParams p;
  p.robot_response = RobotResponse::kGiveWay;
  WalkerSpec spec;
  spec.id = 1;
  spec.start_m = Vec2(0.6, -2.0);
  spec.route = {0};  // up to the door, straight past x ≈ 0.5
  spec.speed_mps = 1.2;
  // A robot far off the path changes nothing; one on the path is walked around.
  for (const Vec2& robot : {Vec2(-2.0, -2.5), Vec2(0.45, 1.0)}) {
    WalkerWorld world(sdf, oxford_ihm_goals(), p, 3);
    WalkerWorld alone(sdf, oxford_ihm_goals(), p, 3);
    world.add(spec);
    alone.add(spec);
    double closest = INFINITY, deviation = 0.0;
    for (int i = 0; i < 100; ++i) {
      world.step(0.1, {Disc{robot, 0.25}});
      alone.step(0.1);
      closest = std::min(closest, (world.walkers()[0].position_m - robot).norm());
      deviation = std::max(deviation,
                           (world.walkers()[0].position_m - alone.walkers()[0].position_m).norm());
    }
    if (robot.x() < -1.0) {
      EXPECT_LT(deviation, 1e-9);
    } else {
      EXPECT_GT(closest, 0.25 + 0.3 - 0.1);  // little or no overlap of person and robot discs
      EXPECT_GT(deviation, 0.1);
    }
  }
}

// Yield-late walkers (the default): they never step aside; a robot in their corridor ahead makes
// them brake to a stop short of it (a forced yield, counted once); a robot beside their path, or
// behind them, changes nothing. Ignoring walkers walk through it.
TEST(Walkers, YieldLateWalkersBrakeForARobotInTheirWayAndNeverStepAside) {
  const auto sdf = arena_sdf();
  WalkerSpec spec;
  spec.id = 1;
  spec.start_m = Vec2(0.6, -2.0);
  spec.route = {0};  // up to the door, straight past x ≈ 0.5
  spec.speed_mps = 1.2;
  struct Case {
    RobotResponse response;
    Vec2 robot;
    bool yields;
  };
  for (const Case& c : {Case{RobotResponse::kYieldLate, Vec2(0.5, 0.5), true},
                        Case{RobotResponse::kYieldLate, Vec2(1.5, 0.5), false},
                        Case{RobotResponse::kIgnore, Vec2(0.5, 0.5), false}}) {
    WalkerParams p;
    p.robot_response = c.response;
    WalkerWorld world(sdf, oxford_ihm_goals(), p, 3);
    WalkerWorld alone(sdf, oxford_ihm_goals(), p, 3);
    world.add(spec);
    alone.add(spec);
    const Disc robot{c.robot, 0.25};
    double closest = INFINITY, deviation = 0.0;
    std::vector<Vec2> walked, alone_path;
    for (int i = 0; i < 100; ++i) {
      world.step(0.05, {robot});
      alone.step(0.05);
      const WalkerState& w = world.walkers()[0];
      closest = std::min(closest, (w.position_m - c.robot).norm() - 0.25 - p.radius_m);
      deviation = std::max(deviation, (w.position_m - alone.walkers()[0].position_m).norm());
      walked.push_back(w.position_m);
      alone_path.push_back(alone.walkers()[0].position_m);
    }
    // How far the walker ever was from the path it walks alone (stepping aside would show).
    double lateral = 0.0;
    for (const Vec2& a : walked) {
      double d = INFINITY;
      for (const Vec2& b : alone_path) d = std::min(d, (a - b).norm());
      lateral = std::max(lateral, d);
    }
    const WalkerState& w = world.walkers()[0];
    if (c.yields) {
      EXPECT_EQ(w.forced_yields, 1);
      EXPECT_TRUE(w.yielding);
      EXPECT_GT(closest, 0.0);                 // never touched the robot
      EXPECT_LT(closest, p.yield_distance_m);  // ... but came within the yield distance
      EXPECT_LT(lateral, 0.05);                // and did not step aside (a sidestep: > 0.3 m)
      EXPECT_LT(w.velocity_mps.norm(), 0.05);  // stands, waiting
    } else {
      EXPECT_EQ(w.forced_yields, 0);
      EXPECT_LT(deviation, 1e-9);
    }
    if (c.response == RobotResponse::kIgnore) {
      EXPECT_LT(closest, 0.0);  // walks through it
    }
  }
  // The robot steps out of the way: the walker carries on; a second block is a second yield.
  WalkerParams p;
  WalkerWorld world(sdf, oxford_ihm_goals(), p, 3);
  world.add(spec);
  for (int i = 0; i < 60; ++i) world.step(0.05, {Disc{Vec2(0.5, 0.5), 0.25}});
  ASSERT_EQ(world.walkers()[0].forced_yields, 1);
  for (int i = 0; i < 40; ++i) world.step(0.05, {Disc{Vec2(1.6, 0.5), 0.25}});
  EXPECT_GT(world.walkers()[0].velocity_mps.norm(), 0.8);
  EXPECT_FALSE(world.walkers()[0].yielding);
  const double y = world.walkers()[0].position_m.y();
  for (int i = 0; i < 60; ++i) world.step(0.05, {Disc{Vec2(0.5, y + 1.0), 0.25}});
  EXPECT_EQ(world.walkers()[0].forced_yields, 2);
  EXPECT_EQ(to_string(parse_robot_response("yield-late")), std::string("yield-late"));
  EXPECT_THROW(parse_robot_response("polite"), Error);
}

// A copy of the world carries on exactly as the original does without the robot (the true
// future the true-future method is handed).
TEST(Walkers, ACopyOfTheWorldFollowsTheSameFuture) {
  const auto sdf = arena_sdf();
  WalkerWorld world(sdf, oxford_ihm_goals(), WalkerParams{}, 5);
  WalkerSpec spec;
  spec.id = 1;
  spec.start_m = oxford_ihm_goals()[0];
  world.add(spec);  // random goals and pauses: the copy must share the random stream's state
  for (int i = 0; i < 50; ++i) world.step(0.05);
  WalkerWorld copy = world;
  for (int i = 0; i < 400; ++i) {
    world.step(0.05);
    copy.step(0.05);
  }
  EXPECT_EQ(copy.walkers()[0].position_m, world.walkers()[0].position_m);
  EXPECT_EQ(copy.walkers()[0].goals_reached, world.walkers()[0].goals_reached);
  EXPECT_GE(world.walkers()[0].goals_reached, 1);
}

TEST(Walkers, BadInputIsAnError) {
  const auto sdf = arena_sdf();
  EXPECT_THROW(WalkerWorld(sdf, {Vec2(0.0, 0.0), Vec2(-0.45, -1.7)}, WalkerParams{}, 1),
               Error);  // a goal inside the round table
  WalkerWorld world(sdf, oxford_ihm_goals(), WalkerParams{}, 1);
  WalkerSpec inside;
  inside.start_m = Vec2(-0.45, -1.7);
  EXPECT_THROW(world.add(inside), Error);
  WalkerSpec bad_route;
  bad_route.route = {9};
  EXPECT_THROW(world.add(bad_route), Error);
  EXPECT_THROW(world.step(0.0), Error);
  WalkerParams p;
  p.speed_max_mps = 0.5;  // below speed_min
  EXPECT_THROW(WalkerWorld(sdf, oxford_ihm_goals(), p, 1), Error);
  WalkerParams q;
  q.yield_distance_m = 0.01;  // inside the stopping distance
  EXPECT_THROW(WalkerWorld(sdf, oxford_ihm_goals(), q, 1), Error);
}

// Goal discovery (the paper's rule: 0.5 m cells, slow samples, n_i > ½·N_max) on generated
// Oxford-IHM-like recordings, and the full predictor beating CVM from 3.2 s on. Discovery never
// reports a place that is not a goal; it misses one when that goal's pauses straddle a cell
// border so that neither cell reaches half the peak, which happens in some recordings: over the
// first six seeds (6 minutes each) all four goals are found in at least five.
TEST(WalkerDataset, GoalDiscoveryFindsTheTrueGoalsAndRhapBeatsCvm) {
  const auto sdf = arena_sdf();
  int complete = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    WalkerDatasetParams wp;
    wp.duration_s = 360.0;
    const WalkerDataset w = generate_walker_dataset(sdf, oxford_ihm_goals(), wp, seed);
    // Cells laid over the recording's extent, as `rhap goals discover` lays them.
    Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
    for (const auto& t : w.dataset.tracks)
      for (const Vec2& q : t.positions_m) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
    prediction::GoalMap map = prediction::GoalMap::covering(lo, hi);
    for (const auto& t : w.dataset.tracks) {
      std::vector<prediction::TrackSample> s;
      for (size_t k = 0; k < t.times_s.size(); ++k) s.push_back({t.times_s[k], t.positions_m[k]});
      map.observe(s);
    }
    const std::vector<Vec2> found = map.goal_positions();
    const auto nearest = [](const Vec2& p, const std::vector<Vec2>& set) {
      double d = INFINITY;
      for (const Vec2& q : set) d = std::min(d, (p - q).norm());
      return d;
    };
    EXPECT_GE(found.size(), 1u) << "seed " << seed;
    for (const Vec2& f : found)
      EXPECT_LT(nearest(f, w.goals_m), 0.5) << "seed " << seed << ": found " << f.transpose();
    int hit = 0;
    for (const Vec2& g : w.goals_m) hit += nearest(g, found) < 0.5;
    complete += hit == static_cast<int>(w.goals_m.size());
  }
  EXPECT_GE(complete, 5) << "recordings (of 6) in which all goals were found";

  WalkerDatasetParams p;
  p.duration_s = 360.0;
  const WalkerDataset d = generate_walker_dataset(sdf, oxford_ihm_goals(), p, 11);
  ASSERT_EQ(d.dataset.tracks.size(), 2u);
  for (int v : d.visits) EXPECT_GE(v, 5);

  prediction::ProtocolParams protocol;
  protocol.resampling = prediction::Resampling::kLinear;
  prediction::EvaluationParams ep;
  ep.context.goals_m = d.goals_m;
  ep.context.obstacles = std::make_shared<distance::GridDistanceField2>(sdf);
  const prediction::CvmPredictor cvm;
  const prediction::GpPredictor rhap(prediction::GpPredictorParams::paper_oxford_ihm());
  const prediction::EvaluationTable t =
      prediction::evaluate(d.dataset, protocol, {&cvm, &rhap}, ep);
  ASSERT_EQ(t.methods.size(), 2u);
  ASSERT_GT(t.methods[0].cells[0].problems(), 300);
  for (size_t h = 1; h < ep.horizons_s.size(); ++h) {
    const auto& c = t.methods[0].cells[h];
    const auto& r = t.methods[1].cells[h];
    EXPECT_LT(r.ade_m.mean(), 0.9 * c.ade_m.mean()) << c.horizon_s << " s";
    EXPECT_LT(r.fde_m.mean(), 0.9 * c.fde_m.mean()) << c.horizon_s << " s";
  }
}

}  // namespace
}  // namespace rhap::sim

namespace rhap::sim {
namespace {

TEST(WalkerDataset, RefusesRecordingsWithoutBound) {
  const auto sdf = arena_sdf();
  WalkerDatasetParams wp;
  wp.duration_s = 6e10;  // --minutes 1e9
  EXPECT_THROW(generate_walker_dataset(sdf, oxford_ihm_goals(), wp, 1), Error);
  wp.duration_s = 10.0;
  wp.walkers = 100000;  // far more people than the 43 m² of floor hold
  try {
    generate_walker_dataset(sdf, oxford_ihm_goals(), wp, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at most one per m²"), std::string::npos) << e.what();
  }
  wp.walkers = 20;  // crowded but possible
  EXPECT_NO_THROW(generate_walker_dataset(sdf, oxford_ihm_goals(), wp, 1));
}

}  // namespace
}  // namespace rhap::sim
