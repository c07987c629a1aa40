// The receding-horizon planner's safety property over many seeded random situations: random boxes
// in an 8 × 6 m arena, a random free start and goal for the HSR, 0–4 people walking straight or
// curved futures, random cycle times. At every cycle the trajectory it hands out is collision-free
// from now on against the field of that cycle (checked here independently, every sphere at every
// 1/10 of a support interval), or there is none and the action says so (stopped / at the goal);
// no NaN in any state; no exception escapes. The one documented exception, an escape (evasion.h),
// is flagged in the message and checked against the static part only.
// RHAP_PROPERTY_CASES=N runs N cases (default 60, for `make test`).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/occupancy.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/robot/mobile_manipulator.h"

namespace rhap::planning {
namespace {

int case_count() {
  const char* env = std::getenv("RHAP_PROPERTY_CASES");
  return env ? std::max(1, std::atoi(env)) : 60;
}

// Least clearance (sphere surface to field) of q at time t_s.
double clearance(const robot::RobotModel& robot, const distance::TimedField3& field, const VecX& q,
                 double t_s) {
  std::vector<Vec3> centres;
  robot.sphere_centres(q, &centres);
  double c = INFINITY;
  for (size_t s = 0; s < centres.size(); ++s)
    c = std::min(c, field.distance(centres[s], t_s) - robot.spheres()[s].radius_m);
  return c;
}

struct RandomCase {
  std::shared_ptr<distance::GridDistanceField3> walls;
  std::vector<std::pair<Vec2, Vec2>> people;  // start position, velocity
  std::vector<double> turn_rad_per_s;         // 0: straight
  VecX start, goal;
};

RandomCase make_case(uint64_t seed, const robot::MobileManipulator& hsr) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  grid::OccupancyGrid3 occ(
      grid::GridGeometry3::make(Vec3i(80, 60, 16), Vec3(-4.0, -3.0, 0.05), 0.1), 0);
  grid::mark_box(occ, Box3{Vec3(-4.0, -3.0, 0.0), Vec3(4.0, -2.9, 1.6)});  // walls
  grid::mark_box(occ, Box3{Vec3(-4.0, 2.9, 0.0), Vec3(4.0, 3.0, 1.6)});
  const int boxes = static_cast<int>(u(rng) * 4);
  for (int b = 0; b < boxes; ++b) {
    const Vec3 lo(-3.0 + 6.0 * u(rng), -2.5 + 5.0 * u(rng), 0.0);
    grid::mark_box(occ,
                   Box3{lo, lo + Vec3(0.2 + 0.8 * u(rng), 0.2 + 0.8 * u(rng), 0.4 + 1.0 * u(rng))});
  }
  RandomCase c;
  c.walls = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  const distance::StaticTimedField<3> walls(c.walls);
  const auto free_q = [&] {
    for (int tries = 0; tries < 200; ++tries) {
      const VecX q = robot::hsr_q(-3.2 + 6.4 * u(rng), -2.2 + 4.4 * u(rng),
                                  -M_PI + 2 * M_PI * u(rng), robot::hsr_go_arm());
      if (clearance(hsr, walls, q, 0.0) > 0.05) return q;
    }
    return VecX();
  };
  c.start = free_q();
  c.goal = free_q();
  const int people = static_cast<int>(u(rng) * 5);
  for (int j = 0; j < people; ++j) {
    const double heading = 2 * M_PI * u(rng), speed = 0.3 + 1.1 * u(rng);
    c.people.push_back({Vec2(-3.5 + 7.0 * u(rng), -2.5 + 5.0 * u(rng)),
                        speed * Vec2(std::cos(heading), std::sin(heading))});
    c.turn_rad_per_s.push_back(u(rng) < 0.5 ? 0.0 : -0.6 + 1.2 * u(rng));
  }
  return c;
}

// Person j at time t: a straight line, or a circle arc at the given turn rate.
Vec2 person_at(const RandomCase& c, size_t j, double t) {
  const auto& [p0, v] = c.people[j];
  const double w = c.turn_rad_per_s[j];
  if (w == 0.0) return p0 + v * t;
  const double a = w * t;
  const Vec2 rot(v.x() * std::cos(a) - v.y() * std::sin(a),
                 v.x() * std::sin(a) + v.y() * std::cos(a));
  // ∫ R(w s) v ds = (R(w t) − I)·J⁻¹ v / w with J the 90° rotation.
  const Vec2 perp(v.y(), -v.x());
  const Vec2 rot_perp(rot.y(), -rot.x());
  return p0 - (rot_perp - perp) / w;
}

TEST(RecedingHorizonProperty, AHandedOutTrajectoryNeverCollidesWithWhatThePlannerWasGiven) {
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  const int cases = case_count();
  int cycles = 0, with_trajectory = 0, stopped = 0, escapes = 0, skipped = 0;
  for (int k = 0; k < cases; ++k) {
    const RandomCase c = make_case(1000 + k, *hsr);
    if (c.start.size() == 0 || c.goal.size() == 0) {
      ++skipped;  // no free configuration drawn (a crowded arena)
      continue;
    }
    RecedingHorizonParams params;
    params.budget_clock = BudgetClock::kModel;  // seeded runs do not depend on the machine
    RecedingHorizonPlanner rh(hsr, params);
    rh.set_goal(c.goal);
    std::mt19937_64 rng(77 + k);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    VecX q = c.start, v = VecX::Zero(8);
    double t = 0.0;
    for (int cycle = 0; cycle < 6; ++cycle) {
      distance::Predictions pred;
      pred.t0_s = t;
      CycleWorld world;
      for (size_t j = 0; j < c.people.size(); ++j) {
        distance::PersonPrediction p;
        for (int s = 0; s < 20; ++s) p.positions_m.push_back(person_at(c, j, t + 0.5 * s));
        world.moving_obstacles.push_back({{t, 0.5, p.positions_m}, 0.3});
        pred.people.push_back(std::move(p));
      }
      auto field = std::make_shared<distance::LazyCompositeField>(
          c.walls, distance::CompositeParams{}, pred);
      world.field = field;
      world.static_field = c.walls;
      CycleResult r;
      ASSERT_NO_THROW(r = rh.cycle(t, q, v, world)) << "case " << k << " cycle " << cycle;
      ++cycles;
      const std::string where = "case " + std::to_string(k) + " cycle " + std::to_string(cycle) +
                                " (" + to_string(r.action) + ": " + r.message + ")";
      if (!rh.has_trajectory()) {
        EXPECT_TRUE(r.action == CycleAction::kStopped || r.action == CycleAction::kGoalReached)
            << where;
        stopped += r.action == CycleAction::kStopped;
        break;
      }
      ++with_trajectory;
      const Trajectory& traj = rh.trajectory();
      for (const VecX& x : traj.states) ASSERT_TRUE(x.allFinite()) << where;
      const bool escape = r.message.find("escaping") != std::string::npos;
      escapes += escape;
      const distance::StaticTimedField<3> walls(c.walls);
      const distance::TimedField3& against =
          escape ? static_cast<const distance::TimedField3&>(walls) : *field;
      const double end = traj.time(traj.size() - 1);
      const double step = traj.dt_s / params.check_per_interval;
      VecX qs;
      for (double ts = std::max(t, traj.t0_s); ts <= end + 1e-9; ts += step) {
        traj.at(ts, &qs);
        ASSERT_TRUE(qs.allFinite()) << where;
        ASSERT_GE(clearance(*hsr, against, qs, ts), -1e-6) << where << " at t = " << ts;
      }
      // Follow the plan exactly for a random 0.2–0.8 s, then re-check.
      const double dt = 0.2 + 0.6 * u(rng);
      t += dt;
      traj.at(std::min(t, end), &q, &v);
      if (t > end) v.setZero();
    }
  }
  // The cases exercised what they are for.
  EXPECT_GT(with_trajectory, cases);
  EXPECT_LT(skipped, cases / 4);
  std::printf("%d cases (%d skipped): %d cycles, %d with a trajectory, %d stops, %d escapes\n",
              cases, skipped, cycles, with_trajectory, stopped, escapes);
  RecordProperty("cycles", cycles);
  RecordProperty("stops", stopped);
  RecordProperty("escapes", escapes);
}

}  // namespace
}  // namespace rhap::planning
