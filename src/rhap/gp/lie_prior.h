#pragma once
// The GP prior and GP interpolation on SE(2)×Rⁿ for a mobile base (GPMP2
// GaussianProcessPriorLie / GaussianProcessInterpolatorLie on Pose2Vector; reference §2.1–2.2).
// Layout (d = 3 + n): q = [x_m, y_m, θ_rad (unbounded), joints(n)], v = [v_x, v_y, ω (body-frame
// twist of the base), joint rates(n)]. r = Log(q_i⁻¹∘q_{i+1}) = [se2::log(se2::between(base_i,
// base_{i+1})); joints_{i+1} − joints_i], e = [r − Δt·v_i; v_{i+1} − v_i], covariance Q(Δt).
// All Jacobians are d-column matrices with respect to the plain coordinates of q and v.
#include "rhap/core/types.h"
#include "rhap/gp/constant_velocity.h"

namespace rhap::gp {

// r = Log(q_i⁻¹∘q_{i+1}) (size d; its angle is wrapped into (−π, π]); J_r_qi, J_r_qip1 (d×d).
// q_i, q_ip1: equal sizes >= 3, finite.
VecX lie_log_between(const VecX& q_i, const VecX& q_ip1, MatX* J_r_qi = nullptr,
                     MatX* J_r_qip1 = nullptr);

// q∘Exp(ξ) = [se2::compose(base, se2::exp(ξ_base)); joints + ξ_joints]; J_out_q, J_out_xi (d×d).
VecX lie_compose_exp(const VecX& q, const VecX& xi, MatX* J_out_q = nullptr,
                     MatX* J_out_xi = nullptr);

// e = [r − Δt·v_i; v_{i+1} − v_i] (size 2d) with its four 2d×d Jacobians (GPMP2's H1…H4, in
// coordinates). All four vectors of equal size d >= 3 and finite; Δt finite and > 0.
// Note the sign: for θ ≡ 0 this is −linear_prior_error([q_i; v_i], [q_{i+1}; v_{i+1}], Δt) (the
// same cost), as in GPMP2.
VecX lie_prior_error(const VecX& q_i, const VecX& v_i, const VecX& q_ip1, const VecX& v_ip1,
                     double dt_s, MatX* J_e_qi = nullptr, MatX* J_e_vi = nullptr,
                     MatX* J_e_qip1 = nullptr, MatX* J_e_vip1 = nullptr);

// GP interpolation at interp.tau_s() (GPMP2 GaussianProcessInterpolatorLie), with r as above:
//   ξ(τ)  = Λ_top·[0; v_i] + Ψ_top·[r; v_{i+1}],   q(τ) = q_i∘Exp(ξ(τ))  (lie_compose_exp),
//   v(τ)  = Λ_bot·[0; v_i] + Ψ_bot·[r; v_{i+1}] = dξ/dτ,
// i.e. v(τ) is GPMP2's interpolated velocity: the rate of the local coordinates ξ in the tangent
// space at q_i, NOT re-expressed in the body frame at q(τ) (the two agree at τ = 0 and for
// constant-twist motion). v(0) = v_i and v(Δt) = v_{i+1} exactly. q(τ)'s angle is θ_i + ξ_θ
// (unwrapped; at τ = Δt it equals θ_{i+1} up to a multiple of 2π). interp.dof() must equal d.
// q_tau, v_tau and every Jacobian (d×d) are optional outputs: J_qtau_* = ∂q(τ)/∂(·),
// J_vtau_* = ∂v(τ)/∂(·).
void lie_interpolate(const VecX& q_i, const VecX& v_i, const VecX& q_ip1, const VecX& v_ip1,
                     const GpInterpolator& interp, VecX* q_tau, VecX* v_tau = nullptr,
                     MatX* J_qtau_qi = nullptr, MatX* J_qtau_vi = nullptr,
                     MatX* J_qtau_qip1 = nullptr, MatX* J_qtau_vip1 = nullptr,
                     MatX* J_vtau_qi = nullptr, MatX* J_vtau_vi = nullptr,
                     MatX* J_vtau_qip1 = nullptr, MatX* J_vtau_vip1 = nullptr);

}  // namespace rhap::gp
