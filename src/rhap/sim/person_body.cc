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

// Reference body (height 1.75 m) in the body frame: x forward, y left, z up, metres. Sizes are
// those of a clothed adult (trunk ≈ 0.35 m wide at the chest, 0.23 m deep; shoulders with arms
// ≈ 0.5 m wide), so that the silhouette reads as a person and not as a stick figure.
struct Dims {
  double hip_z = 0.91, hip_y = 0.092;
  double thigh = 0.42, shin = 0.42, shin_r = 0.057;
  Vec3 thigh_semi{0.082, 0.078, 0.25};  // ellipsoid along the thigh: tapers to the knee
  Vec3 calf_semi{0.066, 0.062, 0.15};   // ellipsoid on the upper shin, slightly behind it
  double ankle_z = 0.075;               // ankle height above the sole with a straight leg
  Vec3 sole_half{0.125, 0.046, 0.012};
  Vec3 shoe_semi{0.118, 0.046, 0.042};  // shoe upper (ellipsoid) on the sole
  double shoe_forward = 0.04;           // shoe centre ahead of the ankle
  Vec3 hips_c{0.0, 0.0, 0.935}, hips_semi{0.108, 0.162, 0.11};
  Vec3 belt_c{0.0, 0.0, 1.0}, belt_semi{0.106, 0.152, 0.022};
  Vec3 waist_c{0.004, 0.0, 1.07}, waist_semi{0.104, 0.152, 0.165};
  Vec3 chest_c{0.0, 0.0, 1.265}, chest_semi{0.118, 0.172, 0.2};
  double shoulder_z = 1.405, shoulder_half = 0.15, shoulder_r = 0.06;  // sloping
  double deltoid_y = 0.182, deltoid_r = 0.056;
  double arm_y = 0.19, upper_arm = 0.29, forearm = 0.25, arm_r = 0.051, forearm_r = 0.041;
  Vec3 hand_semi{0.044, 0.021, 0.085};  // across the palm, thickness, along the hand
  double abduction_rad = 0.07, elbow_rest_rad = 0.15, elbow_swing_rad = 0.3;
  double forearm_adduction_rad = 0.05;  // forearms hang a little back towards the thighs
  Vec3 collar_c{0.01, 0.0, 1.455}, collar_semi{0.072, 0.082, 0.026};
  double neck_z0 = 1.43, neck_z1 = 1.545, neck_r = 0.054, neck_x = 0.008;
  Vec3 head_c{0.012, 0.0, 1.635}, head_semi{0.098, 0.079, 0.115};  // 0.23 m tall
  Vec3 jaw_c{0.03, 0.0, 1.583}, jaw_semi{0.074, 0.066, 0.06};
  Vec3 hair_c{-0.006, 0.0, 1.663}, hair_semi{0.106, 0.086, 0.092};  // the crown
  Vec3 back_hair_c{-0.035, 0.0, 1.625}, back_hair_semi{0.08, 0.084, 0.1};
  Vec3 long_hair_c{-0.05, 0.0, 1.55}, long_hair_semi{0.07, 0.094, 0.15};
  // Facial features, on the face (x ≈ 0.11): eyes, brows, nose, mouth, ears.
  double eye_z = 1.648, eye_y = 0.033;
  Vec3 eye_semi{0.012, 0.015, 0.0085};
  double brow_z = 1.668;
  Vec3 brow_semi{0.01, 0.022, 0.0055};
  Vec3 nose_c{0.106, 0.0, 1.622}, nose_semi{0.024, 0.013, 0.03};
  Vec3 mouth_c{0.1, 0.0, 1.588}, mouth_semi{0.012, 0.024, 0.0075};
  Vec3 ear_semi{0.02, 0.012, 0.03};
};

// Radial half-width of a shape about the body axis (x = y = 0) and its z range.
struct Extent {
  double radial, z_lo, z_hi;
};
Extent extent_of(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Extent {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, OrientedBox>) {
          Extent e{0.0, INFINITY, -INFINITY};
          for (int i = 0; i < 8; ++i) {
            const Vec3 sgn((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
            const Vec3 p = s.centre_m + s.map_R_box * sgn.cwiseProduct(s.half_extents_m);
            e.radial = std::max(e.radial, p.template head<2>().norm());
            e.z_lo = std::min(e.z_lo, p.z()), e.z_hi = std::max(e.z_hi, p.z());
          }
          return e;
        } else if constexpr (std::is_same_v<T, Capsule>) {
          return {std::max(s.a_m.template head<2>().norm(), s.b_m.template head<2>().norm()) +
                      s.radius_m,
                  std::min(s.a_m.z(), s.b_m.z()) - s.radius_m,
                  std::max(s.a_m.z(), s.b_m.z()) + s.radius_m};
        } else if constexpr (std::is_same_v<T, Ellipsoid>) {
          // Support function: the extent along unit u is √(uᵀ A u), A = R S² Rᵀ.
          const Eigen::Matrix3d A =
              s.map_R_axes * s.semi_axes_m.cwiseAbs2().asDiagonal() * s.map_R_axes.transpose();
          const double tr = A(0, 0) + A(1, 1), det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
          const double lmax = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
          const double rz = std::sqrt(A(2, 2));
          return {s.centre_m.template head<2>().norm() + std::sqrt(lmax), s.centre_m.z() - rz,
                  s.centre_m.z() + rz};
        } else {
          return {s.centre_xy_m.norm() + s.radius_m, s.base_z_m, s.base_z_m + s.height_m};
        }
      },
      shape);
}

// A rotation whose third column is the unit vector `axis` and whose second column is as close to
// `side` as possible (for limb ellipsoids: long axis along the bone, thin axis sideways).
Eigen::Matrix3d along(const Vec3& axis, const Vec3& side = Vec3::UnitY()) {
  const Vec3 z = axis.normalized();
  Vec3 y = side - side.dot(z) * z;
  if (y.norm() < 1e-9) y = z.unitOrthogonal();
  y.normalize();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

struct Pose {
  std::vector<Solid> parts;                   // in the body frame, unscaled
  double leg_extent = 0.0, arm_extent = 0.0;  // max horizontal distance from the axis
};

Colour scaled(const Colour& c, float k) { return {c.r * k, c.g * k, c.b * k}; }
Colour mixed(const Colour& a, const Colour& b, float t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

constexpr Material::Pattern kPlain = Material::Pattern::kPlain;
constexpr Material::Pattern kCloth = Material::Pattern::kCloth;

// Collects one person's parts (label id + 1, soft wrapped lighting) in the body frame, keeping
// the largest horizontal distance from the axis of the leg parts and of the arm parts.
class PartCollector {
 public:
  enum Group { kTrunk, kLeg, kArm };
  explicit PartCollector(uint16_t label) : label_(label) {}
  void add(Shape s, const Colour& c, Group g = kTrunk, Material::Pattern pattern = kPlain) {
    Material m;
    m.albedo = c;
    m.pattern = pattern;
    m.wrap = 0.5f;
    const double r = extent_of(s).radial;
    if (g == kLeg) pose_.leg_extent = std::max(pose_.leg_extent, r);
    if (g == kArm) pose_.arm_extent = std::max(pose_.arm_extent, r);
    pose_.parts.push_back(Solid{std::move(s), m, label_});
  }
  Pose take() { return std::move(pose_); }

 private:
  uint16_t label_;
  Pose pose_;
};

// Hip, knee and ankle of both legs (0 left, 1 right) before the body is lowered to the floor,
// with each hip's flexion h and knee flexion k.
struct LegJoints {
  Vec3 hip[2], knee[2], ankle[2];
  double hip_flexion[2], knee_flexion[2];
  double lowest_ankle_z = INFINITY;
};

// Legs at gait phase φ: hip flexion h = A·sin ψ, knee flexion k = 0.04 + K·max(0, cos(ψ + 0.6))
// in swing (ψ = φ for the left leg, φ + π for the right).
LegJoints leg_joints(const Dims& d, double phi, double hip_amp, double knee_amp) {
  LegJoints j;
  for (int s = 0; s < 2; ++s) {
    const double side = s == 0 ? 1.0 : -1.0;  // left, right
    const double psi = phi + (s == 0 ? 0.0 : M_PI);
    const double h = hip_amp * std::sin(psi);
    const double k = 0.04 + knee_amp * std::max(0.0, std::cos(psi + 0.6));
    j.hip_flexion[s] = h, j.knee_flexion[s] = k;
    j.hip[s] = Vec3(0.0, side * d.hip_y, d.hip_z);
    j.knee[s] = j.hip[s] + d.thigh * Vec3(std::sin(h), 0.0, -std::cos(h));
    j.ankle[s] = j.knee[s] + d.shin * Vec3(std::sin(h - k), 0.0, -std::cos(h - k));
    j.lowest_ankle_z = std::min(j.lowest_ankle_z, j.ankle[s].z());
  }
  return j;
}

// Thighs, shins, calves and shoes of both legs, lowered by `down`.
void add_legs(const Dims& d, const LegJoints& j, const RenderPerson& person, const Vec3& down,
              PartCollector* parts) {
  const auto kLeg = PartCollector::kLeg;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Colour sole = scaled(person.shoes, 0.6f);
  for (int s = 0; s < 2; ++s) {
    const Vec3 thigh_dir = (j.knee[s] - j.hip[s]).normalized();
    const Vec3 shin_dir = (j.ankle[s] - j.knee[s]).normalized();
    const double shin_angle = j.hip_flexion[s] - j.knee_flexion[s];
    parts->add(Ellipsoid{0.5 * (j.hip[s] + j.knee[s]) + down + Vec3(0.0, 0.0, 0.02),
                         along(thigh_dir), d.thigh_semi},
               person.trousers, kLeg, kCloth);
    parts->add(Capsule{j.knee[s] + down, j.ankle[s] + down, d.shin_r}, person.trousers, kLeg,
               kCloth);
    parts->add(Ellipsoid{j.knee[s] + down + 0.3 * d.shin * shin_dir -
                             0.012 * Vec3(std::cos(shin_angle), 0.0, std::sin(shin_angle)),
                         along(shin_dir), d.calf_semi},
               person.trousers, kLeg, kCloth);
    // Shoe: a flat sole on the floor (the foot stays flat) and a rounded upper.
    const Vec3 a = j.ankle[s] + down;
    const double sole_z = a.z() - d.ankle_z;
    OrientedBox sole_box;
    sole_box.centre_m = Vec3(a.x() + d.shoe_forward, a.y(), sole_z + d.sole_half.z());
    sole_box.half_extents_m = d.sole_half;
    parts->add(sole_box, sole, kLeg);
    parts->add(
        Ellipsoid{Vec3(a.x() + d.shoe_forward - 0.005, a.y(), sole_z + d.shoe_semi.z() + 0.004), I,
                  d.shoe_semi},
        person.shoes, kLeg);
  }
}

// The trunk from the hips to the neck: hips, belt, waist, chest, sloping shoulders, deltoids,
// collar and neck, lowered by `down`.
void add_trunk(const Dims& d, const RenderPerson& person, const Vec3& down, PartCollector* parts) {
  const auto kTrunk = PartCollector::kTrunk;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  parts->add(Ellipsoid{d.hips_c + down, I, d.hips_semi}, person.trousers, kTrunk, kCloth);
  parts->add(Ellipsoid{d.belt_c + down, I, d.belt_semi}, rgb255(45, 32, 24));
  parts->add(Ellipsoid{d.waist_c + down, I, d.waist_semi}, person.shirt, kTrunk, kCloth);
  parts->add(Ellipsoid{d.chest_c + down, I, d.chest_semi}, person.shirt, kTrunk, kCloth);
  for (double side : {1.0, -1.0})  // from the base of the neck, sloping down to the shoulder
    parts->add(
        Capsule{Vec3(0.0, 0.0, d.shoulder_z + 0.035) + down,
                Vec3(0.0, side * d.shoulder_half, d.shoulder_z - 0.005) + down, d.shoulder_r},
        person.shirt, kTrunk, kCloth);
  for (double side : {1.0, -1.0})
    parts->add(Capsule{Vec3(0.0, side * d.deltoid_y, d.shoulder_z - 0.02) + down,
                       Vec3(0.0, side * d.deltoid_y, d.shoulder_z - 0.02) + down, d.deltoid_r},
               person.shirt, kTrunk, kCloth);
  parts->add(Ellipsoid{d.collar_c + down, I, d.collar_semi},
             mixed(person.shirt, rgb255(235, 235, 230), 0.35f));
  parts->add(Capsule{Vec3(d.neck_x, 0.0, d.neck_z0) + down, Vec3(d.neck_x, 0.0, d.neck_z1) + down,
                     d.neck_r},
             scaled(person.skin, 0.93f));
}

// The head: skull, jaw, hair (crown, back, optionally long), then the facial features sunk half
// their depth into the head ellipsoid's surface (eyes, brows, ears, nose, mouth).
void add_head(const Dims& d, const RenderPerson& person, const Vec3& down, PartCollector* parts) {
  const auto kTrunk = PartCollector::kTrunk;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  parts->add(Ellipsoid{d.head_c + down, I, d.head_semi}, person.skin);
  parts->add(Ellipsoid{d.jaw_c + down, I, d.jaw_semi}, person.skin);
  parts->add(Ellipsoid{d.hair_c + down, I, d.hair_semi}, person.hair, kTrunk, kCloth);
  parts->add(Ellipsoid{d.back_hair_c + down, I, d.back_hair_semi}, person.hair, kTrunk, kCloth);
  if (person.long_hair)  // down the back of the head to the shoulders, framing the face
    parts->add(Ellipsoid{d.long_hair_c + down, I, d.long_hair_semi}, person.hair, kTrunk, kCloth);
  // The point of the head ellipsoid's front surface at (y, z).
  auto on_face = [&](double y, double z) {
    const Vec3 q = Vec3(0.0, y, z) - d.head_c;
    const double f =
        1.0 - std::pow(q.y() / d.head_semi.y(), 2) - std::pow(q.z() / d.head_semi.z(), 2);
    return Vec3(d.head_c.x() + d.head_semi.x() * std::sqrt(std::max(0.0, f)), y, z);
  };
  const Colour eye = rgb255(38, 28, 26), brow = scaled(person.hair, 0.8f);
  const Colour lips = mixed(person.skin, rgb255(120, 50, 50), 0.45f);
  for (double side : {1.0, -1.0}) {
    parts->add(
        Ellipsoid{on_face(side * d.eye_y, d.eye_z) - Vec3(0.006, 0.0, 0.0) + down, I, d.eye_semi},
        eye);
    parts->add(
        Ellipsoid{on_face(side * d.eye_y, d.brow_z) - Vec3(0.004, 0.0, 0.0) + down, I, d.brow_semi},
        brow);
    parts->add(
        Ellipsoid{Vec3(d.head_c.x() - 0.01, side * d.head_semi.y(), d.head_c.z() - 0.01) + down, I,
                  d.ear_semi},
        scaled(person.skin, 0.92f));
  }
  parts->add(Ellipsoid{d.nose_c + down, I, d.nose_semi}, person.skin);
  parts->add(Ellipsoid{on_face(0.0, d.mouth_c.z()) - Vec3(0.005, 0.0, 0.0) + down, I, d.mouth_semi},
             lips);
}

// Arms swing opposite to the leg of their side (shoulder angle a = −A·sin ψ); the elbow flexes
// more in the forward swing, e = rest + swing·max(0, sin(−ψ)). Upper arm, forearm and hand.
void add_arms(const Dims& d, const RenderPerson& person, double arm_amp, double arm_scale,
              const Vec3& down, PartCollector* parts) {
  const auto kArm = PartCollector::kArm;
  const double phi = person.gait_phase_rad;
  for (int s = 0; s < 2; ++s) {
    const double side = s == 0 ? 1.0 : -1.0;
    const double psi = phi + (s == 0 ? 0.0 : M_PI);
    const double a = -arm_amp * std::sin(psi);
    const double e =
        d.elbow_rest_rad + d.elbow_swing_rad * arm_scale * std::max(0.0, std::sin(-psi));
    const double ab = d.abduction_rad;
    const double ab2 = ab - d.forearm_adduction_rad;
    const Vec3 shoulder(0.0, side * d.arm_y, d.shoulder_z);
    const Vec3 u1 = Vec3(std::sin(a), side * std::sin(ab), -std::cos(a)).normalized();
    const Vec3 elbow = shoulder + d.upper_arm * u1;
    const Vec3 u2 = Vec3(std::sin(a + e), side * std::sin(ab2), -std::cos(a + e)).normalized();
    const Vec3 wrist = elbow + d.forearm * u2;
    const Vec3 hand = wrist + (d.hand_semi.z() - 0.01) * u2;
    parts->add(Capsule{shoulder + down, elbow + down, d.arm_r}, person.shirt, kArm, kCloth);
    parts->add(Capsule{elbow + down, wrist + down, d.forearm_r},
               person.long_sleeves ? person.shirt : person.skin, kArm,
               person.long_sleeves ? kCloth : kPlain);
    parts->add(Ellipsoid{hand + down, along(u2, Vec3(0.0, side, 0.0)), d.hand_semi}, person.skin,
               kArm);
  }
}

// The unscaled body in the body frame with swing amplitudes scaled by leg_scale, arm_scale and
// knee_scale; the lower foot stands on the floor.
Pose build(const RenderPerson& person, double leg_scale, double arm_scale, double knee_scale,
           const BodyParams& bp) {
  const Dims d;
  PartCollector parts(static_cast<uint16_t>(person.id + 1));
  const double hip_amp = bp.hip_amplitude_rad * leg_scale;
  const double arm_amp = bp.arm_amplitude_rad * arm_scale;
  const double knee_amp = bp.knee_flexion_rad * knee_scale;
  const LegJoints legs = leg_joints(d, person.gait_phase_rad, hip_amp, knee_amp);
  const double drop = d.ankle_z - legs.lowest_ankle_z;  // the lower foot on the floor (≤ 0)
  const Vec3 down(0.0, 0.0, drop);
  add_legs(d, legs, person, down, &parts);
  add_trunk(d, person, down, &parts);
  add_head(d, person, down, &parts);
  add_arms(d, person, arm_amp, arm_scale, down, &parts);
  return parts.take();
}

Vec3 to_map(const Vec3& p_body, double scale, const Eigen::Matrix3d& R, const Vec3& origin) {
  return origin + R * (scale * p_body);
}

}  // namespace

RenderPerson person_with_colours(int id, const Vec2& position_m, double heading_rad,
                                 double speed_mps, double gait_phase_rad) {
  static const Colour kShirts[] = {
      rgb255(60, 90, 160),  rgb255(170, 40, 45),   rgb255(40, 120, 70),   rgb255(230, 230, 225),
      rgb255(30, 30, 35),   rgb255(200, 150, 40),  rgb255(110, 60, 130),  rgb255(90, 150, 190),
      rgb255(200, 100, 60), rgb255(120, 120, 125), rgb255(205, 185, 150), rgb255(120, 35, 48),
      rgb255(95, 100, 55),  rgb255(215, 150, 160), rgb255(35, 45, 85),    rgb255(240, 240, 236)};
  static const Colour kTrousers[] = {
      rgb255(40, 44, 60), rgb255(30, 30, 32), rgb255(70, 85, 120), rgb255(150, 130, 100),
      rgb255(90, 90, 95), rgb255(60, 50, 40), rgb255(55, 70, 105), rgb255(175, 160, 130)};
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
  p.long_hair = ((h >> 58) % 3) == 0;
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
