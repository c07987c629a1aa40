#include "rhap/gp/se2.h"

#include <cmath>
#include <numbers>

namespace rhap::gp::se2 {
namespace {

// Below this |θ| the closed forms lose digits to cancellation; their Taylor series (kept to θ⁶)
// are then exact to rounding.
constexpr double kSeriesBelow = 1e-2;

// J·p with J = [[0, −1], [1, 0]] (rotation by +90°, also dR/dθ = J·R).
Vec2 perp(const Vec2& p) { return Vec2(-p.y(), p.x()); }

Eigen::Matrix2d rot(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// A = sinθ/θ, B = (1−cosθ)/θ and their derivatives: V(θ) = A·I + B·J.
struct VCoeffs {
  double A, B, dA, dB;
};

VCoeffs v_coeffs(double t) {
  const double t2 = t * t;
  if (std::abs(t) < kSeriesBelow) {
    return {1.0 - t2 / 6.0 + t2 * t2 / 120.0 - t2 * t2 * t2 / 5040.0,
            t * (0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0),
            t * (-1.0 / 3.0 + t2 / 30.0 - t2 * t2 / 840.0 + t2 * t2 * t2 / 45360.0),
            0.5 - t2 / 8.0 + t2 * t2 / 144.0 - t2 * t2 * t2 / 5760.0};
  }
  const double s = std::sin(t), c = std::cos(t), h = std::sin(0.5 * t);
  const double one_minus_c = 2.0 * h * h;
  return {s / t, one_minus_c / t, (t * c - s) / t2, (t * s - one_minus_c) / t2};
}

// α = (θ/2)·cot(θ/2) and dα/dθ = (sinθ − θ)/(2(1−cosθ)): V(θ)⁻¹ = α·I − (θ/2)·J.
void alpha_coeffs(double t, double* alpha, double* dalpha) {
  const double t2 = t * t;
  if (std::abs(t) < kSeriesBelow) {
    *alpha = 1.0 - t2 / 12.0 - t2 * t2 / 720.0 - t2 * t2 * t2 / 30240.0;
    *dalpha = t * (-1.0 / 6.0 - t2 / 180.0 - t2 * t2 / 5040.0);
    return;
  }
  const double h = std::sin(0.5 * t);
  const double one_minus_c = 2.0 * h * h;
  *alpha = 0.5 * t * std::cos(0.5 * t) / h;
  *dalpha = (std::sin(t) - t) / (2.0 * one_minus_c);
}

}  // namespace

double wrap_angle(double theta_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::remainder(theta_rad, kTwoPi);  // in [−π, π]
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

VecX body_velocity(const VecX& q0, const VecX& q1, double dt) {
  VecX v = (q1 - q0) / dt;
  v[2] = wrap_angle(q1[2] - q0[2]) / dt;
  const double c = std::cos(q1[2]), s = std::sin(q1[2]);
  const double vx = v[0], vy = v[1];
  v[0] = c * vx + s * vy;
  v[1] = -s * vx + c * vy;
  return v;
}

Vec3 compose(const Vec3& a, const Vec3& b, Mat3* J_c_a, Mat3* J_c_b) {
  const Eigen::Matrix2d Ra = rot(a.z());
  const Vec2 Rtb = Ra * b.head<2>();
  Vec3 c;
  c << a.head<2>() + Rtb, a.z() + b.z();
  if (J_c_a) {
    J_c_a->setIdentity();
    J_c_a->block<2, 1>(0, 2) = perp(Rtb);
  }
  if (J_c_b) {
    J_c_b->setZero();
    J_c_b->topLeftCorner<2, 2>() = Ra;
    (*J_c_b)(2, 2) = 1.0;
  }
  return c;
}

Vec3 inverse(const Vec3& T, Mat3* J_inv_T) {
  const Eigen::Matrix2d Rt = rot(T.z()).transpose();
  const Vec2 Rtt = Rt * T.head<2>();
  Vec3 inv;
  inv << -Rtt, -T.z();
  if (J_inv_T) {
    J_inv_T->setZero();
    J_inv_T->topLeftCorner<2, 2>() = -Rt;
    J_inv_T->block<2, 1>(0, 2) = perp(Rtt);  // −d(R(−θ))/dθ·t = J·R(−θ)·t
    (*J_inv_T)(2, 2) = -1.0;
  }
  return inv;
}

Vec3 between(const Vec3& a, const Vec3& b, Mat3* J_d_a, Mat3* J_d_b) {
  const Eigen::Matrix2d Rt = rot(a.z()).transpose();
  const Vec2 dt = Rt * (b.head<2>() - a.head<2>());
  Vec3 d;
  d << dt, b.z() - a.z();
  if (J_d_a) {
    J_d_a->setZero();
    J_d_a->topLeftCorner<2, 2>() = -Rt;
    J_d_a->block<2, 1>(0, 2) = -perp(dt);  // d(R(−θ))/dθ = −J·R(−θ)
    (*J_d_a)(2, 2) = -1.0;
  }
  if (J_d_b) {
    J_d_b->setZero();
    J_d_b->topLeftCorner<2, 2>() = Rt;
    (*J_d_b)(2, 2) = 1.0;
  }
  return d;
}

Vec3 log(const Vec3& T, Mat3* J_xi_T) {
  const double phi = wrap_angle(T.z());
  double alpha, dalpha;
  alpha_coeffs(phi, &alpha, &dalpha);
  const Vec2 t = T.head<2>();
  const Vec2 Jt = perp(t);
  Vec3 xi;
  xi << alpha * t - 0.5 * phi * Jt, phi;
  if (J_xi_T) {
    J_xi_T->setZero();
    (*J_xi_T)(0, 0) = alpha;
    (*J_xi_T)(0, 1) = 0.5 * phi;
    (*J_xi_T)(1, 0) = -0.5 * phi;
    (*J_xi_T)(1, 1) = alpha;
    J_xi_T->block<2, 1>(0, 2) = dalpha * t - 0.5 * Jt;
    (*J_xi_T)(2, 2) = 1.0;
  }
  return xi;
}

Vec3 exp(const Vec3& xi, Mat3* J_T_xi) {
  const VCoeffs k = v_coeffs(xi.z());
  const Vec2 rho = xi.head<2>();
  const Vec2 Jrho = perp(rho);
  Vec3 T;
  T << k.A * rho + k.B * Jrho, xi.z();
  if (J_T_xi) {
    J_T_xi->setZero();
    (*J_T_xi)(0, 0) = k.A;
    (*J_T_xi)(0, 1) = -k.B;
    (*J_T_xi)(1, 0) = k.B;
    (*J_T_xi)(1, 1) = k.A;
    J_T_xi->block<2, 1>(0, 2) = k.dA * rho + k.dB * Jrho;
    (*J_T_xi)(2, 2) = 1.0;
  }
  return T;
}

}  // namespace rhap::gp::se2
