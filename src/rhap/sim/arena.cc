#include "rhap/sim/arena.h"

namespace rhap::sim {

io::Scene oxford_ihm_arena() {
  io::Scene s;
  s.name = "oxford_ihm_arena";
  s.dimensions = 2;
  s.geometry = grid::GridGeometry3::make(Vec3i(112, 168, 1), Vec3(-3.0, -3.8, 0.0), 0.05);
  const auto wall = [&](Vec2 a, Vec2 b) { s.walls.push_back({a, b, 0.1, 2.0}); };
  wall({-2.65, -3.3}, {-2.65, 4.1});  // left
  wall({2.1, -2.0}, {2.1, 4.1});      // right, open below y = −2 ...
  wall({-2.65, -3.3}, {1.3, -3.3});   // bottom, open right of x = 1.3 ...
  wall({1.3, -3.3}, {1.3, -3.7});     // ... into an alcove (the exit of the real room,
  wall({1.3, -3.7}, {2.5, -3.7});     //     closed here so walkers stay in the arena)
  wall({2.5, -3.7}, {2.5, -2.0});
  wall({2.1, -2.0}, {2.5, -2.0});
  wall({-2.65, 4.1}, {-0.3, 4.1});  // top, left of the door
  wall({0.7, 4.1}, {2.1, 4.1});     // top, right of the door
  wall({-0.3, 4.1}, {-0.3, 4.5});   // the door's vestibule
  wall({0.7, 4.1}, {0.7, 4.5});
  wall({-0.3, 4.5}, {0.7, 4.5});
  const auto box = [&](Vec2 lo, Vec2 hi) {
    s.boxes.push_back(Box3{Vec3(lo.x(), lo.y(), 0.0), Vec3(hi.x(), hi.y(), 0.8)});
  };
  box({-2.6, 0.85}, {-1.7, 1.55});                                             // sofa
  box({-2.6, -0.05}, {-1.7, 0.05});                                            // shelf
  box({0.05, 1.2}, {0.5, 1.55});                                               // cabinet
  s.cylinders.push_back(VerticalCylinder{Vec2(-0.45, -1.7), 0.3, 0.75, 0.0});  // round table
  return s;
}

std::vector<Vec2> oxford_ihm_goals() {
  return {Vec2(0.0, 4.0), Vec2(1.6, -3.0), Vec2(-0.73, -2.4), Vec2(-1.82, 0.62)};
}

}  // namespace rhap::sim
