#pragma once
// An articulated-looking person for the synthetic RGB-D renderer, built from convex solids
// (render_world.h) in a body frame (x forward along heading, y left, z up) scaled by height/1.75,
// with the volumes of a clothed adult so that a COCO person detector (the dnn back-end) takes it
// for one: head (ellipsoid, ≈ 0.23 m tall, with a jaw) with eyes, brows, nose, mouth and ears,
// hair crown and back; collar and neck; chest and waist (ellipsoids ≈ 0.35 m wide, 0.23 m deep),
// sloping shoulders and deltoids; a belt; hips; arms a little away from the body (upper arm,
// forearm in shirt or skin colour, flat hand); legs with tapering thighs (ellipsoids), shins and
// calves; shoes (sole box and rounded upper). Clothing, hair and trousers use the renderer's cloth
// texture, all parts its soft (wrapped) lighting. The hip joint is at ≈ 0.52·height. Walking with
// gait phase φ: left hip flexion A·sin φ, right A·sin(φ + π), knee flexion in swing, arms
// swinging opposite to the legs; the amplitude grows with speed (A = amplitude·min(1,
// speed/reference_speed)) and is reduced until every part lies inside the person's collision
// cylinder (radius footprint_radius_m), so that truth labels never leave it. Gait phase advances
// by 2π per stride (two steps): φ += 2π·speed·dt / stride_length_m.
#include <cstdint>
#include <vector>

#include "rhap/sim/render_world.h"

namespace rhap::sim {

struct WalkerState;

struct RenderPerson {
  int id = 0;  // truth label id + 1 (ids ≥ 0 and < 65535)
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;  // walking direction (yaw in map)
  double speed_mps = 0.0;    // 0: standing, arms hanging
  double gait_phase_rad = 0.0;
  double height_m = 1.75;
  Colour shirt = rgb255(60, 90, 160);
  Colour trousers = rgb255(40, 44, 60);
  Colour skin = rgb255(224, 172, 140);
  Colour hair = rgb255(60, 40, 28);
  Colour shoes = rgb255(30, 30, 32);
  bool long_sleeves = false;  // forearms in shirt colour (else skin)
  bool long_hair = false;     // hair down to the shoulders (else short)
};

struct BodyParams {
  double stride_length_m = 1.4;      // distance walked per gait cycle (two steps)
  double hip_amplitude_rad = 0.32;   // peak hip flexion at reference speed (before fitting)
  double arm_amplitude_rad = 0.30;   // peak shoulder swing at reference speed
  double knee_flexion_rad = 0.55;    // peak knee flexion in swing at reference speed
  double reference_speed_mps = 1.2;  // amplitudes scale with min(1, speed/this)
  double footprint_radius_m = 0.29;  // every part stays within this of the person's axis
  double max_height_m = 1.99;        // taller people are refused (the cylinder is 2.0 m)

  template <class V>
  void visit(V& v) {
    v.field("stride_length_m", stride_length_m, "distance walked per gait cycle (two steps)");
    v.field("hip_amplitude_rad", hip_amplitude_rad, "peak hip flexion at reference speed");
    v.field("arm_amplitude_rad", arm_amplitude_rad, "peak shoulder swing at reference speed");
    v.field("knee_flexion_rad", knee_flexion_rad, "peak knee flexion in swing at reference speed");
    v.field("reference_speed_mps", reference_speed_mps, "amplitudes scale with min(1, speed/this)");
    v.field("footprint_radius_m", footprint_radius_m,
            "every part stays within this of the person's axis");
    v.field("max_height_m", max_height_m, "taller people are refused");
  }
};

// A person whose clothing, skin and hair colours, sleeves, hair length and height (in [1.62, 1.88]
// m) vary by id (deterministic: a hash of the id picks from palettes); the pose is as given.
RenderPerson person_with_colours(int id, const Vec2& position_m, double heading_rad = 0.0,
                                 double speed_mps = 0.0, double gait_phase_rad = 0.0);

// The solids of one person (label id + 1) in `map`. Throws rhap::Error for non-finite position,
// heading, speed or phase, a negative speed, an id outside [0, 65534] or a height outside
// (0.5, max_height_m].
std::vector<Solid> person_body(const RenderPerson& person, const BodyParams& params = {});

// φ + 2π·speed·dt / stride_length, wrapped to [0, 2π).
double advance_gait_phase(double phase_rad, double speed_mps, double dt_s,
                          double stride_length_m = 1.4);

// Turns the walkers of a simulation (walkers.h) into RenderPersons over time: keeps each id's
// gait phase (advanced by its speed between calls) and heading (the velocity direction while
// moving faster than 0.05 m/s, else the last one). Colours by id (person_with_colours). Walkers
// not present are left out.
class PeopleAnimator {
 public:
  explicit PeopleAnimator(BodyParams params = {}) : params_(params) {}
  std::vector<RenderPerson> update(const std::vector<WalkerState>& walkers, double t_s);

 private:
  struct Track {
    int id = 0;
    double heading_rad = 0.0, phase_rad = 0.0, t_s = 0.0;
  };
  BodyParams params_;
  std::vector<Track> tracks_;
};

}  // namespace rhap::sim
