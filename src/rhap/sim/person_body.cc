#include "rhap/sim/person_body.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "rhap/core/error.h"
#include "rhap/sim/walkers.h"

namespace rhap::sim {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

uint64_t mix(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Reference body (height 1.75 m) in the body frame: x forward, y left, z up, metres.
struct Dims {
  double hip_z = 0.91, hip_y = 0.09;
  double thigh = 0.42, shin = 0.42, thigh_r = 0.068, shin_r = 0.052;
  double ankle_z = 0.07;  // ankle height above the sole with a straight leg
  Vec3 shoe_half{0.11, 0.042, 0.035};
  double shoe_forward = 0.035;  // shoe centre ahead of the ankle
  Vec3 pelvis_c{0.0, 0.0, 0.925}, pelvis_half{0.10, 0.16, 0.075};
  Vec3 torso_c{0.0, 0.0, 1.20}, torso_half{0.10, 0.16, 0.215};
  double shoulder_z = 1.40, shoulder_half = 0.145, shoulder_r = 0.07;  // width 0.43 m
  double arm_y = 0.18, upper_arm = 0.29, forearm = 0.25, arm_r = 0.042, forearm_r = 0.036;
  double hand_r = 0.042, abduction_rad = 0.06, elbow_rest_rad = 0.15, elbow_swing_rad = 0.3;
  double neck_z0 = 1.43, neck_z1 = 1.53, neck_r = 0.05;
  Vec3 head_c{0.01, 0.0, 1.635}, head_semi{0.10, 0.078, 0.115};     // 0.23 m tall
  Vec3 hair_c{-0.005, 0.0, 1.665}, hair_semi{0.105, 0.085, 0.095};  // covers the forehead
};

struct Pose {
  std::vector<Solid> parts;                   // in the body frame, unscaled
  double leg_extent = 0.0, arm_extent = 0.0;  // max horizontal distance from the axis
};

double radial(const Vec3& p) { return p.head<2>().norm(); }

Pose build(const RenderPerson& person, double leg_scale, double arm_scale, double knee_scale,
           const BodyParams& bp) {
  const Dims d;
  Pose pose;
  const uint16_t label = static_cast<uint16_t>(person.id + 1);
  auto add = [&](Shape s, const Colour& c) {
    Material m;
    m.albedo = c;
    pose.parts.push_back(Solid{std::move(s), m, label});
  };
  const double phi = person.gait_phase_rad;
  const double hip_amp = bp.hip_amplitude_rad * leg_scale;
  const double arm_amp = bp.arm_amplitude_rad * arm_scale;
  const double knee_amp = bp.knee_flexion_rad * knee_scale;

  // Legs: hip flexion h = A·sin ψ, knee flexion in swing (hip moving forward, cos ψ > 0).
  Vec3 ankle[2], knee[2], hip[2];
  double lowest = INFINITY;
  for (int s = 0; s < 2; ++s) {
    const double side = s == 0 ? 1.0 : -1.0;  // left, right
    const double psi = phi + (s == 0 ? 0.0 : M_PI);
    const double h = hip_amp * std::sin(psi);
    const double k = 0.04 + knee_amp * std::max(0.0, std::cos(psi + 0.6));
    hip[s] = Vec3(0.0, side * d.hip_y, d.hip_z);
    knee[s] = hip[s] + d.thigh * Vec3(std::sin(h), 0.0, -std::cos(h));
    ankle[s] = knee[s] + d.shin * Vec3(std::sin(h - k), 0.0, -std::cos(h - k));
    lowest = std::min(lowest, ankle[s].z());
  }
  const double drop = d.ankle_z - lowest;  // the lower foot stands on the floor (≤ 0)
  const Vec3 down(0.0, 0.0, drop);
  for (int s = 0; s < 2; ++s) {
    add(Capsule{hip[s] + down, knee[s] + down, d.thigh_r}, person.trousers);
    add(Capsule{knee[s] + down, ankle[s] + down, d.shin_r}, person.trousers);
    OrientedBox shoe;
    shoe.centre_m = ankle[s] + down + Vec3(d.shoe_forward, 0.0, -d.ankle_z + d.shoe_half.z());
    shoe.half_extents_m = d.shoe_half;
    add(shoe, person.shoes);
    for (const Vec3& p : {knee[s], ankle[s]})
      pose.leg_extent = std::max(pose.leg_extent, radial(p) + d.thigh_r);
    const Vec3 c = shoe.centre_m;
    pose.leg_extent =
        std::max(pose.leg_extent,
                 Vec2(std::abs(c.x()) + d.shoe_half.x(), std::abs(c.y()) + d.shoe_half.y()).norm());
  }

  // Trunk, neck, head.
  add(OrientedBox{d.pelvis_c + down, Eigen::Matrix3d::Identity(), d.pelvis_half}, person.trousers);
  add(OrientedBox{d.torso_c + down, Eigen::Matrix3d::Identity(), d.torso_half}, person.shirt);
  add(Capsule{Vec3(0.0, -d.shoulder_half, d.shoulder_z) + down,
              Vec3(0.0, d.shoulder_half, d.shoulder_z) + down, d.shoulder_r},
      person.shirt);
  add(Capsule{Vec3(0.0, 0.0, d.neck_z0) + down, Vec3(0.0, 0.0, d.neck_z1) + down, d.neck_r},
      person.skin);
  add(Ellipsoid{d.head_c + down, Eigen::Matrix3d::Identity(), d.head_semi}, person.skin);
  add(Ellipsoid{d.hair_c + down, Eigen::Matrix3d::Identity(), d.hair_semi}, person.hair);

  // Arms swing opposite to the leg of their side; the elbow flexes more in the forward swing.
  for (int s = 0; s < 2; ++s) {
    const double side = s == 0 ? 1.0 : -1.0;
    const double psi = phi + (s == 0 ? 0.0 : M_PI);
    const double a = -arm_amp * std::sin(psi);
    const double e =
        d.elbow_rest_rad + d.elbow_swing_rad * arm_scale * std::max(0.0, std::sin(-psi));
    const double ab = d.abduction_rad;
    const Vec3 shoulder(0.0, side * d.arm_y, d.shoulder_z);
    const Vec3 u1 = Vec3(std::sin(a), side * std::sin(ab), -std::cos(a)).normalized();
    const Vec3 elbow = shoulder + d.upper_arm * u1;
    const Vec3 u2 = Vec3(std::sin(a + e), side * std::sin(ab), -std::cos(a + e)).normalized();
    const Vec3 wrist = elbow + d.forearm * u2;
    const Vec3 hand = wrist + 0.5 * d.hand_r * u2;
    add(Capsule{shoulder + down, elbow + down, d.arm_r}, person.shirt);
    add(Capsule{elbow + down, wrist + down, d.forearm_r},
        person.long_sleeves ? person.shirt : person.skin);
    add(Ellipsoid{hand + down, Eigen::Matrix3d::Identity(), Vec3::Constant(d.hand_r)}, person.skin);
    pose.arm_extent = std::max({pose.arm_extent, radial(elbow) + d.arm_r,
                                radial(wrist) + d.forearm_r, radial(hand) + d.hand_r});
  }
  return pose;
}

Vec3 to_map(const Vec3& p_body, double scale, const Eigen::Matrix3d& R, const Vec3& origin) {
  return origin + R * (scale * p_body);
}

}  // namespace

RenderPerson person_with_colours(int id, const Vec2& position_m, double heading_rad,
                                 double speed_mps, double gait_phase_rad) {
  static const Colour kShirts[] = {
      rgb255(60, 90, 160),  rgb255(170, 40, 45),  rgb255(40, 120, 70),  rgb255(230, 230, 225),
      rgb255(30, 30, 35),   rgb255(200, 150, 40), rgb255(110, 60, 130), rgb255(90, 150, 190),
      rgb255(200, 100, 60), rgb255(120, 120, 125)};
  static const Colour kTrousers[] = {rgb255(40, 44, 60),    rgb255(30, 30, 32), rgb255(70, 85, 120),
                                     rgb255(150, 130, 100), rgb255(90, 90, 95), rgb255(60, 50, 40)};
  static const Colour kSkin[] = {rgb255(236, 192, 160), rgb255(224, 172, 140),
                                 rgb255(198, 140, 100), rgb255(150, 100, 70), rgb255(105, 70, 50)};
  static const Colour kHair[] = {rgb255(40, 30, 25), rgb255(90, 60, 35), rgb255(20, 20, 20),
                                 rgb255(170, 140, 90), rgb255(130, 130, 130)};
  const uint64_t h = mix(static_cast<uint64_t>(id) * 0x2545f4914f6cdd1dull + 7);
  RenderPerson p;
  p.id = id;
  p.position_m = position_m;
  p.heading_rad = heading_rad;
  p.speed_mps = speed_mps;
  p.gait_phase_rad = gait_phase_rad;
  p.shirt = kShirts[(h >> 8) % std::size(kShirts)];
  p.trousers = kTrousers[(h >> 16) % std::size(kTrousers)];
  p.skin = kSkin[(h >> 24) % std::size(kSkin)];
  p.hair = kHair[(h >> 32) % std::size(kHair)];
  p.long_sleeves = ((h >> 40) & 3) == 0;
  p.height_m = 1.62 + 0.26 * static_cast<double>((h >> 44) % 1000) / 1000.0;
  return p;
}

std::vector<Solid> person_body(const RenderPerson& person, const BodyParams& params) {
  const std::string where = "person " + std::to_string(person.id);
  check(person.id >= 0 && person.id < 65535, where, "id must be in [0, 65534] (labels are id + 1)");
  check(person.position_m.allFinite(), where, "position_m must be finite");
  check(std::isfinite(person.heading_rad), where, "heading_rad must be finite");
  check(std::isfinite(person.speed_mps) && person.speed_mps >= 0.0, where,
        "speed_mps must be finite and non-negative");
  check(std::isfinite(person.gait_phase_rad), where, "gait_phase_rad must be finite");
  check(std::isfinite(person.height_m) && person.height_m > 0.5 &&
            person.height_m <= params.max_height_m,
        where,
        "height_m = " + format_number(person.height_m) + " must be in (0.5, " +
            format_number(params.max_height_m) + "]");
  const double scale = person.height_m / 1.75;
  const double speed_scale = params.reference_speed_mps > 0.0
                                 ? std::min(1.0, person.speed_mps / params.reference_speed_mps)
                                 : 1.0;
  // Shrink leg and arm swing (independently) until the body fits its cylinder.
  const double limit = params.footprint_radius_m / scale;
  double legs = speed_scale, arms = speed_scale;
  Pose pose = build(person, legs, arms, speed_scale, params);
  for (int it = 0; it < 40 && (pose.leg_extent > limit || pose.arm_extent > limit); ++it) {
    if (pose.leg_extent > limit) legs *= 0.85;
    if (pose.arm_extent > limit) arms *= 0.85;
    if (it > 30) legs = arms = 0.0;
    pose = build(person, legs, arms, legs, params);
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(person.heading_rad, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 origin(person.position_m.x(), person.position_m.y(), 0.0);
  for (Solid& s : pose.parts) {
    std::visit(
        [&](auto& sh) {
          using T = std::decay_t<decltype(sh)>;
          if constexpr (std::is_same_v<T, OrientedBox>) {
            sh.centre_m = to_map(sh.centre_m, scale, R, origin);
            sh.half_extents_m *= scale;
            sh.map_R_box = R * sh.map_R_box;
          } else if constexpr (std::is_same_v<T, Capsule>) {
            sh.a_m = to_map(sh.a_m, scale, R, origin);
            sh.b_m = to_map(sh.b_m, scale, R, origin);
            sh.radius_m *= scale;
          } else if constexpr (std::is_same_v<T, Ellipsoid>) {
            sh.centre_m = to_map(sh.centre_m, scale, R, origin);
            sh.semi_axes_m *= scale;
            sh.map_R_axes = R * sh.map_R_axes;
          }
        },
        s.shape);
  }
  return std::move(pose.parts);
}

double advance_gait_phase(double phase_rad, double speed_mps, double dt_s, double stride_length_m) {
  check(std::isfinite(phase_rad) && std::isfinite(speed_mps) && std::isfinite(dt_s),
        "advance_gait_phase", "phase, speed and dt must be finite");
  check_positive(stride_length_m, "advance_gait_phase", "stride_length_m");
  const double p =
      std::fmod(phase_rad + kTwoPi * std::abs(speed_mps) * dt_s / stride_length_m, kTwoPi);
  return p < 0.0 ? p + kTwoPi : p;
}

std::vector<RenderPerson> PeopleAnimator::update(const std::vector<WalkerState>& walkers,
                                                 double t_s) {
  std::vector<RenderPerson> out;
  for (const WalkerState& w : walkers) {
    if (!w.present()) continue;
    auto it =
        std::find_if(tracks_.begin(), tracks_.end(), [&](const Track& t) { return t.id == w.id; });
    const double speed = w.velocity_mps.norm();
    if (it == tracks_.end()) {
      Track t;
      t.id = w.id;
      t.t_s = t_s;
      t.heading_rad = speed > 0.05 ? std::atan2(w.velocity_mps.y(), w.velocity_mps.x()) : 0.0;
      t.phase_rad = 0.0;
      tracks_.push_back(t);
      it = tracks_.end() - 1;
    } else {
      const double dt = std::max(0.0, t_s - it->t_s);
      it->phase_rad = advance_gait_phase(it->phase_rad, speed, dt, params_.stride_length_m);
      it->t_s = t_s;
      if (speed > 0.05) it->heading_rad = std::atan2(w.velocity_mps.y(), w.velocity_mps.x());
    }
    out.push_back(person_with_colours(w.id, w.position_m, it->heading_rad,
                                      speed > 0.05 ? speed : 0.0, it->phase_rad));
  }
  return out;
}

}  // namespace rhap::sim
