#pragma once
// Rendered test sequences for person perception, modelled on the tasks of the Kinect Tracking
// Precision dataset (Munaro & Menegatti 2014) that the paper's Table (image processing) uses:
//   back_and_forth — one person walks back and forth (turning on the spot for 0.6 s) 2–6 m in front
//   of the robot (1.1 m/s); random_walk    — one person walks between random points of the room's
//   front half (0.9 m/s); side_by_side   — two people, 0.7 m apart, walk back and forth together;
//   running        — one person runs across the room and back (2.6 m/s);
//   group          — four people walk between random points, occluding each other.
// The room is 10 m × 8 m with furniture; the camera is the HSR head camera (xtion_640x480) on a
// robot that drives slowly back and forth and turns its base (a moving robot camera, as in KTP),
// or a fixed RealSense-like camera in a corner (`static`). People follow scripted polylines at
// constant speed, so their ground truth is exact at any time.
#include <optional>
#include <string>
#include <vector>

#include "rhap/io/scene.h"
#include "rhap/perception/camera.h"

namespace rhap::sim {

struct ScriptedPerson {
  int id = 0;
  std::vector<Vec2> waypoints_m;  // walked in order at speed_mps ...
  bool ping_pong = false;         // ... then back again, repeatedly (else: stops at the end)
  double speed_mps = 1.0;
  double start_s = 0.0;       // absent before this time
  double turn_pause_s = 0.6;  // ping-pong: standing this long at each end (turning round)
};

struct PersonTruth {
  int id = 0;
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

enum class SequenceCamera { kRobot, kStatic };
const char* to_string(SequenceCamera c);
// "robot" | "static" (rhap::Error otherwise).
SequenceCamera parse_sequence_camera(const std::string& name);

struct PerceptionSequence {
  std::string name;
  std::string description;
  io::Scene scene;  // the room (rendered and used as the prior map)
  double duration_s = 20.0;
  double frame_hz = 15.0;
  SequenceCamera camera = SequenceCamera::kRobot;
  perception::PinholeIntrinsics intrinsics;
  std::vector<ScriptedPerson> people;
  // The robot's configuration (8-DoF planner coordinates) at t: base drives slowly back and forth
  // and turns (camera kRobot), stands still (kStatic).
  VecX robot_q(double t_s) const;
  // The camera pose at t: the HSR head camera at robot_q(t), or the fixed camera.
  perception::Isometry3 camera_pose(double t_s) const;
  // The people present at t.
  std::vector<PersonTruth> people_at(double t_s) const;
  std::optional<perception::Isometry3> static_pose;  // kStatic
};

// back_and_forth, random_walk, side_by_side, running, group.
const std::vector<std::string>& perception_sequence_names();
// Throws rhap::Error for an unknown name (listing the known ones). seed varies the random walks.
PerceptionSequence make_perception_sequence(const std::string& name,
                                            SequenceCamera camera = SequenceCamera::kRobot,
                                            uint64_t seed = 1);
// The room every sequence uses.
io::Scene perception_room();

}  // namespace rhap::sim
