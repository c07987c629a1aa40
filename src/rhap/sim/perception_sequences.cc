#include "rhap/sim/perception_sequences.h"

#include <cmath>
#include <random>

#include "rhap/core/error.h"

namespace rhap::sim {

namespace {

// Position, heading and speed along a polyline walked at constant speed, ping-pong or once.
PersonTruth walk(const ScriptedPerson& p, double t) {
  PersonTruth out;
  out.id = p.id;
  const auto& w = p.waypoints_m;
  std::vector<double> cum = {0.0};
  for (size_t i = 1; i < w.size(); ++i) cum.push_back(cum.back() + (w[i] - w[i - 1]).norm());
  const double L = cum.back();
  double s = std::max(0.0, t - p.start_s) * p.speed_mps;
  bool backwards = false;
  out.speed_mps = p.speed_mps;
  if (p.ping_pong && L > 0) {
    // Legs of L / speed seconds, each followed by turn_pause_s standing (turning round).
    const double leg_s = L / p.speed_mps, cycle_s = 2 * (leg_s + p.turn_pause_s);
    double c = std::fmod(std::max(0.0, t - p.start_s), cycle_s);
    backwards = c >= leg_s + p.turn_pause_s;
    if (backwards) c -= leg_s + p.turn_pause_s;
    if (c >= leg_s) out.speed_mps = 0.0;  // turning at the end of the leg
    s = std::min(c, leg_s) * p.speed_mps;
    if (backwards) s = L - s;
    const bool turning = out.speed_mps == 0.0;
    if (turning) backwards = !backwards;  // facing the way they will walk next
  } else if (s >= L) {
    s = L;
    out.speed_mps = 0.0;
  }
  size_t i = 1;
  while (i + 1 < w.size() && cum[i] < s) ++i;
  const Vec2 seg = w[i] - w[i - 1];
  const double len = std::max(1e-12, seg.norm());
  out.position_m = w[i - 1] + seg * std::clamp((s - cum[i - 1]) / len, 0.0, 1.0);
  const Vec2 dir = backwards ? -seg : seg;
  out.heading_rad = std::atan2(dir.y(), dir.x());
  return out;
}

// Random points in the front half of the room, at least min_step_m apart.
std::vector<Vec2> random_points(std::mt19937_64& rng, int n, const Vec2& lo, const Vec2& hi,
                                double min_step_m) {
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::vector<Vec2> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Vec2 p(ux(rng), uy(rng));
    if (pts.empty() || (p - pts.back()).norm() >= min_step_m) pts.push_back(p);
  }
  return pts;
}

}  // namespace

const char* to_string(SequenceCamera c) {
  switch (c) {
    case SequenceCamera::kRobot:
      return "robot";
    case SequenceCamera::kStatic:
      return "static";
  }
  return "unknown";
}

SequenceCamera parse_sequence_camera(const std::string& name) {
  for (SequenceCamera c : {SequenceCamera::kRobot, SequenceCamera::kStatic})
    if (name == to_string(c)) return c;
  throw Error("camera '" + name + "' is unknown; use robot or static");
}

io::Scene perception_room() {
  io::Scene s;
  s.name = "perception_room";
  s.dimensions = 3;
  s.geometry.size = Vec3i(240, 200, 44);
  s.geometry.voxel_size_m = Vec3::Constant(0.05);
  s.geometry.origin_m = Vec3(-3.0, -5.0, 0.025);
  auto wall = [&](Vec2 a, Vec2 b) { s.walls.push_back({a, b, 0.1, 2.2}); };
  wall({-2.0, -4.0}, {8.0, -4.0});
  wall({8.0, -4.0}, {8.0, 4.0});
  wall({8.0, 4.0}, {-2.0, 4.0});
  wall({-2.0, 4.0}, {-2.0, -4.0});
  // Furniture: a desk and a shelf on the right, a cabinet on the left, a pillar at the back.
  s.boxes.push_back({Vec3(3.0, -3.8, 0.0), Vec3(4.6, -3.0, 0.75)});
  s.boxes.push_back({Vec3(6.2, -3.9, 0.0), Vec3(7.9, -3.5, 1.8)});
  s.boxes.push_back({Vec3(5.0, 3.3, 0.0), Vec3(6.0, 3.9, 1.1)});
  s.cylinders.push_back({Vec2(7.2, 2.6), 0.25, 2.2, 0.0});
  return s;
}

const std::vector<std::string>& perception_sequence_names() {
  static const std::vector<std::string> names = {"back_and_forth", "random_walk", "side_by_side",
                                                 "running", "group"};
  return names;
}

VecX PerceptionSequence::robot_q(double t) const {
  VecX q = VecX::Zero(8);
  q[6] = -1.57;  // wrist flexed (the neutral arm)
  if (camera == SequenceCamera::kRobot) {
    q[0] = 0.4 * std::sin(2 * M_PI * t / 16.0);
    q[1] = 0.3 * std::sin(2 * M_PI * t / 23.0);
    q[2] = 0.3 * std::sin(2 * M_PI * t / 11.0);
  }
  return q;
}

perception::Isometry3 PerceptionSequence::camera_pose(double t) const {
  if (camera == SequenceCamera::kStatic) return *static_pose;
  return perception::hsr_head_camera_pose(robot_q(t));
}

std::vector<PersonTruth> PerceptionSequence::people_at(double t) const {
  std::vector<PersonTruth> out;
  for (const ScriptedPerson& p : people)
    if (t >= p.start_s) out.push_back(walk(p, t));
  return out;
}

PerceptionSequence make_perception_sequence(const std::string& name, SequenceCamera camera,
                                            uint64_t seed) {
  PerceptionSequence s;
  s.name = name;
  s.scene = perception_room();
  s.camera = camera;
  s.intrinsics = camera == SequenceCamera::kRobot ? perception::xtion_640x480()
                                                  : perception::realsense_640x480();
  if (camera == SequenceCamera::kStatic)
    s.static_pose = perception::camera_pose_look_at(Vec3(-1.8, -3.8, 2.0), Vec3(4.0, 0.5, 0.6));
  std::mt19937_64 rng(seed);
  const Vec2 lo(1.8, -2.6), hi(6.8, 2.6);  // where people walk: in front of the robot
  if (name == "back_and_forth") {
    s.description = "one person walks back and forth in front of the robot";
    s.people.push_back({0, {Vec2(2.0, 0.4), Vec2(6.5, -0.4)}, true, 1.1, 0.0});
  } else if (name == "random_walk") {
    s.description = "one person walks between random points";
    s.people.push_back({0, random_points(rng, 12, lo, hi, 1.5), false, 0.9, 0.0});
  } else if (name == "side_by_side") {
    s.description = "two people walk side by side, back and forth";
    s.people.push_back({0, {Vec2(2.0, 0.35), Vec2(6.5, 0.35)}, true, 1.0, 0.0});
    s.people.push_back({1, {Vec2(2.0, -0.35), Vec2(6.5, -0.35)}, true, 1.0, 0.0});
  } else if (name == "running") {
    s.description = "one person runs across the room and back";
    s.people.push_back({0, {Vec2(3.5, -3.2), Vec2(4.5, 3.2)}, true, 2.6, 0.0});
  } else if (name == "group") {
    s.description = "four people walk between random points, occluding each other";
    for (int k = 0; k < 4; ++k)
      s.people.push_back({k, random_points(rng, 12, lo, hi, 1.5), false, 0.8 + 0.1 * k, 0.0});
  } else {
    std::string known;
    for (const auto& n : perception_sequence_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("perception sequence '" + name + "' is unknown; known: " + known);
  }
  return s;
}

}  // namespace rhap::sim
