/// @file
/// The FSTSMC control law (41) at one sample as a template over the scalar type S (double, or core/dual.hpp's Dual
/// for the tracking objective's exact gradient, where the gains are variables too): control::Fstsmc::Compute is
/// this template at double, the tracking gradient (src/tune/tracking_gradient.cpp) instantiates it for Dual.
/// Formulas and reading: control/fstsmc.hpp, docs/equations.md §6.
#pragma once

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics_kernels.hpp"
#include "uuvsmc/model/vehicle.hpp"

namespace uuvsmc::control::kernels {

/// The gains of (41) for a scalar type S, with −1/m (q = |s|^(−1/m) gives both exponents).
template <class S>
struct FstsmcGainsOf {
  Vec6<S> c, k1, k2, k3, k4;
  S neg_inv_m;
};

/// What one evaluation of (41) gives: τ_cmd, the sliding variable s, the error e and ζ̇ for the Euler step of ζ.
template <class S>
struct FstsmcStepOf {
  Vec6<S> tau, s, e, zeta_dot;
};

/// The boundary-layer pair of SignedPowsOfMOf for the tuner's smooth surrogate (docs/tuning.md "Smooth
/// surrogate"): ⌈x⌋^a_ε = x (x² + ε²)^((a−1)/2) for a = (m−1)/m and (m−2)/m, both from q = (x² + ε²)^(−1/(2m)):
/// x q and x q². Smooth in x (slope ε^(a−1) at 0 instead of unbounded), → ⌈x⌋^a as ε → 0. @pre ε > 0.
template <class S>
[[nodiscard]] SignedPowPairOf<S> SmoothSignedPowsOfMOf(const S& x, const S& neg_inv_m, double epsilon) noexcept {
  using Ops = ScalarOps<S>;
  const S r = Ops::Sqrt(S(x * x + epsilon * epsilon));  // √(x² + ε²) > 0
  const S q = Ops::Pow(r, neg_inv_m);                    // (x² + ε²)^(−1/(2m))
  const S first = x * q;
  const S second = first * q;
  return SignedPowPairOf<S>{first, second};
}

/// a v for a = blockdiag(a₁₁, a₂₂) of 3×3 blocks, as J, J⁻¹ and J̇ are [docs/equations.md §2]: two 3×3 products.
template <class S>
[[nodiscard]] Vec6<S> BlockDiagonalTimes(const Mat6<S>& a, const Vec6<S>& v) noexcept {
  Vec6<S> out;
  out.template head<3>().noalias() = a.template topLeftCorner<3, 3>() * v.template head<3>();
  out.template tail<3>().noalias() = a.template bottomRightCorner<3, 3>() * v.template tail<3>();
  return out;
}

/// (41) at the sample (η, v_r) with the reference `ref`, the estimates v̂_f, τ̂_MD, the v̂̇_f feed `vf_dot` (after
/// its mode) and ζ_k. Returns kEulerSingularity / kNonFinite as Fstsmc::Compute does (then *out is unspecified).
/// `epsilon` (the tuner's smooth surrogate only; nullptr, the default, or a DOF with ε_i = 0 takes the exact
/// ⌈s⌋^a of the controller, bit for bit): per-DOF boundary layers of SmoothSignedPowsOfMOf.
template <class S>
[[nodiscard]] StepStatus FstsmcLaw(const model::Vehicle& vehicle, const FstsmcGainsOf<S>& g, const Vec6<S>& eta,
                                   const Vec6<S>& v_r, const signals::Reference& ref, const Vec6<S>& v_f_hat,
                                   const Vec6<S>& tau_md_hat, const Vec6<S>& vf_dot, const Vec6<S>& zeta,
                                   FstsmcStepOf<S>* out, const Vector6* epsilon = nullptr) noexcept {
  // J(η), J(η)⁻¹ (closed form), J̇(η, v_r) at the measured η [docs/equations.md §2]
  model::KinematicsTermsOf<S> kin;
  const StepStatus kinematics_status = model::kernels::ComputeKinematicsOf<S>(eta, v_r, &kin);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const Vec6<S> e = PoseErrorOf<S>(eta, ref.eta_d);  // [Paper, Eq. (34)]
  const Vec6<S> e_dot_hat =
      BlockDiagonalTimes(kin.j, v_r) + v_f_hat - ref.eta_d_dot.template cast<S>();  // [Paper, Eq. (35)]
  const Vec6<S> s = e_dot_hat + g.c.cwiseProduct(e);                               // [Paper, Eqs. (36)–(37)]

  // ⌈s⌋^((m−1)/m) and ⌈s⌋^((m−2)/m) per DOF from one pow (core/math.hpp SignedPowsOfM) [Paper, Eqs. (40)–(41)].
  Vec6<S> pow1;
  Vec6<S> pow2;
  for (int i = 0; i < 6; ++i) {
    const SignedPowPairOf<S> p = epsilon != nullptr && (*epsilon)[i] > 0.0
                                     ? SmoothSignedPowsOfMOf<S>(s[i], g.neg_inv_m, (*epsilon)[i])
                                     : SignedPowsOfMOf<S>(s[i], g.neg_inv_m);
    pow1[i] = p.first;
    pow2[i] = p.second;
  }
  // K₁⌈s⌋^((m−1)/m) + K₂ s, the proportional part of the reaching law [Paper, Eq. (40)].
  const Vec6<S> reaching = g.k1.cwiseProduct(pow1) + g.k2.cwiseProduct(s);
  // J̇v_r + v̂̇_f − η̈_d + C ė̂ + K₁⌈s⌋^((m−1)/m) + K₂s + ζ: everything (41) multiplies by −M₀J⁻¹.
  const Vec6<S> bracket = BlockDiagonalTimes(kin.j_dot, v_r) + vf_dot - ref.eta_d_ddot.template cast<S>() +
                          g.c.cwiseProduct(e_dot_hat) + reaching + zeta;  // [Paper, Eq. (41)]
  // τ = f(v_r, η) − M₀ (τ̂_MD + J⁻¹ bracket), one M₀ product; g(η) from J's third row (Rᵀe_z), no trigonometry.
  const Matrix6& m0 = vehicle.mass_matrix();
  const Vec3<S> down = kin.j.template block<1, 3>(2, 0).transpose();
  const Vec6<S> tau = vehicle.FWithDownOf<S>(v_r, down) -
                      m0 * (tau_md_hat + BlockDiagonalTimes(kin.j_inv, bracket));  // [Paper, Eq. (41)]
  if (!AllFiniteOf(tau)) return StepStatus::kNonFinite;

  // ζ̇ = K₃⌈s⌋^((m−2)/m) + K₄ s, integrated by explicit Euler over the control period [Paper, Eq. (41)].
  out->zeta_dot = g.k3.cwiseProduct(pow2) + g.k4.cwiseProduct(s);
  out->tau = tau;
  out->s = s;
  out->e = e;
  return StepStatus::kOk;
}

}  // namespace uuvsmc::control::kernels
