#pragma once
// SE(2) in plain coordinates T = (x_m, y_m, θ_rad), θ unbounded (never wrapped, except by log).
// With R(θ) the rotation and t = (x, y): a∘b = (t_a + R(θ_a)·t_b, θ_a + θ_b), T⁻¹ = (−R(θ)ᵀt, −θ),
// between(a, b) = a⁻¹∘b. Exp(ρ, θ) = (V(θ)·ρ, θ) with V(θ) = (sinθ/θ)·I +
// ((1−cosθ)/θ)·[[0,−1],[1,0]]; Log is its inverse with the angle wrapped into (−π, π]. Every
// Jacobian is with respect to these coordinates (not a Lie-algebra perturbation), because the
// optimiser updates q additively.
#include "rhap/core/types.h"

namespace rhap::gp::se2 {

using Mat3 = Eigen::Matrix3d;

// θ wrapped into (−π, π].
double wrap_angle(double theta_rad);

// The body-frame velocity of an SE(2)×Rⁿ configuration q = [x, y, θ, …] moving from q0 to q1
// in dt: the base's displacement rotated into q1's frame, θ's change wrapped, the rest plain.
VecX body_velocity(const VecX& q0, const VecX& q1, double dt);

// c = a∘b; J_c_a = ∂c/∂a, J_c_b = ∂c/∂b.
Vec3 compose(const Vec3& a, const Vec3& b, Mat3* J_c_a = nullptr, Mat3* J_c_b = nullptr);

// T⁻¹; J_inv_T = ∂T⁻¹/∂T.
Vec3 inverse(const Vec3& T, Mat3* J_inv_T = nullptr);

// d = a⁻¹∘b = (R(θ_a)ᵀ·(t_b − t_a), θ_b − θ_a) (angle not wrapped); J_d_a, J_d_b.
Vec3 between(const Vec3& a, const Vec3& b, Mat3* J_d_a = nullptr, Mat3* J_d_b = nullptr);

// ξ = Log(T) = (V(φ)⁻¹·t, φ), φ = wrap_angle(θ); V(φ)⁻¹ = α·I − (φ/2)·[[0,−1],[1,0]] with
// α = (φ/2)·cot(φ/2) (a series near φ = 0; smooth and finite on (−π, π]). J_xi_T = ∂ξ/∂T (the
// wrap has derivative 1; at the cut θ ≡ π mod 2π the Jacobian is the one from the (−π, π] side).
Vec3 log(const Vec3& T, Mat3* J_xi_T = nullptr);

// T = Exp(ξ) = (V(ξ_θ)·ρ, ξ_θ) (a series near ξ_θ = 0, exact at 0); J_T_xi = ∂T/∂ξ. Any finite ξ.
Vec3 exp(const Vec3& xi, Mat3* J_T_xi = nullptr);

}  // namespace rhap::gp::se2
