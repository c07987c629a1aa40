#pragma once
// Analytic depth images of a scene of axis boxes and the floor plane z = 0 seen by a pinhole
// camera (oracle input for the static-map tests and benchmarks). The depth of pixel (u, v) is the
// ray parameter t of the first hit along o + t·R·((u+½−cx)/fx, (v+½−cy)/fy, 1): that direction's
// optical z is 1, so t is the depth along the optical axis. NaN where nothing is hit.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rhap/core/shapes.h"
#include "rhap/perception/camera.h"
#include "rhap/perception/image.h"

namespace rhap::test {

struct BoxScene {
  std::vector<Box3> boxes;
  bool floor = true;  // the plane z = 0
};

// Ray parameter of the first point of box b on o + t·d (t >= 0), +inf when missed.
inline double ray_box_entry(const Vec3& o, const Vec3& d, const Box3& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t0 = 0.0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < b.min_m[a] || o[a] > b.max_m[a]) return kInf;
      continue;
    }
    double ta = (b.min_m[a] - o[a]) / d[a], tb = (b.max_m[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 ? t0 : kInf;
}

// hit_id (optional) gets 0 (nothing), 1 (floor) or 2 + box index per pixel.
inline perception::DepthImage render_box_scene(const BoxScene& s,
                                               const perception::PinholeIntrinsics& K,
                                               const perception::Isometry3& map_T_camera,
                                               perception::LabelImage* hit_id = nullptr) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  perception::DepthImage depth(K.width, K.height, std::numeric_limits<float>::quiet_NaN());
  if (hit_id) *hit_id = perception::LabelImage(K.width, K.height, 0);
  const Vec3 o = map_T_camera.translation();
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Vec3 d =
          map_T_camera.linear() * Vec3((u + 0.5 - K.cx) / K.fx, (v + 0.5 - K.cy) / K.fy, 1.0);
      double best = kInf;
      int id = 0;
      if (s.floor && d.z() < 0.0 && o.z() > 0.0) {
        best = -o.z() / d.z();
        id = 1;
      }
      for (size_t i = 0; i < s.boxes.size(); ++i) {
        const double t = ray_box_entry(o, d, s.boxes[i]);
        if (t < best) {
          best = t;
          id = 2 + static_cast<int>(i);
        }
      }
      if (std::isfinite(best)) depth.at(u, v) = static_cast<float>(best);
      if (hit_id) hit_id->at(u, v) = static_cast<uint16_t>(id);
    }
  }
  return depth;
}

}  // namespace rhap::test
