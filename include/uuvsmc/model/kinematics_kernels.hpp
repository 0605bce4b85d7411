/// @file
/// The arithmetic of model/kinematics.hpp as templates over the scalar type S (double, or core/dual.hpp's Dual for
/// the tracking objective's exact gradient): src/model/kinematics.cpp instantiates them for double (the library's
/// J, J⁻¹, J̇), the tracking gradient for Dual. Formulas: docs/equations.md §2.
#pragma once

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::model::kernels {

// Sines and cosines of Θ = (φ, θ, ψ), computed once per evaluation and shared by R, T, T⁻¹ and Ṫ; 1/cos θ and
// tan θ are filled in by WithSecant once the singularity check has passed.
template <class S>
struct Trig {
  S sphi, cphi, sth, cth, spsi, cpsi;
  S inv_cth{0.0};
  S tth{0.0};
};

template <class S>
[[nodiscard]] Trig<S> WithSecant(Trig<S> t) noexcept {
  t.inv_cth = 1.0 / t.cth;
  t.tth = t.sth * t.inv_cth;
  return t;
}

/// The trigonometry of the angles φ, θ, ψ = v[first], v[first + 1], v[first + 2].
template <class S, class V>
[[nodiscard]] Trig<S> ComputeTrig(const V& v, int first) noexcept {
  using Ops = ScalarOps<S>;
  return {Ops::Sin(v[first]),     Ops::Cos(v[first]),     Ops::Sin(v[first + 1]),
          Ops::Cos(v[first + 1]), Ops::Sin(v[first + 2]), Ops::Cos(v[first + 2])};
}

template <class S>
[[nodiscard]] bool IsSingular(const Trig<S>& t) noexcept {
  return ScalarOps<double>::Abs(ScalarOps<S>::Value(t.cth)) <= kEulerCosThreshold;
}

// R(Θ) = R_z(ψ) R_y(θ) R_x(φ)   [Paper, Eq. (5)], docs/equations.md §2
template <class S, class M>
void FillRotation(const Trig<S>& t, M&& r) noexcept {
  r(0, 0) = t.cpsi * t.cth;
  r(0, 1) = -t.spsi * t.cphi + t.cpsi * t.sth * t.sphi;
  r(0, 2) = t.spsi * t.sphi + t.cpsi * t.cphi * t.sth;
  r(1, 0) = t.spsi * t.cth;
  r(1, 1) = t.cpsi * t.cphi + t.sphi * t.sth * t.spsi;
  r(1, 2) = -t.cpsi * t.sphi + t.sth * t.spsi * t.cphi;
  r(2, 0) = -t.sth;
  r(2, 1) = t.cth * t.sphi;
  r(2, 2) = t.cth * t.cphi;
}

// T(Θ), Θ̇ = T ω   docs/equations.md §2. Precondition: t from WithSecant (cos θ ≠ 0).
template <class S, class M>
void FillEulerRate(const Trig<S>& t, M&& m) noexcept {
  const S inv_cth = t.inv_cth;
  const S tth = t.tth;
  m(0, 0) = S(1.0);
  m(0, 1) = t.sphi * tth;
  m(0, 2) = t.cphi * tth;
  m(1, 0) = S(0.0);
  m(1, 1) = t.cphi;
  m(1, 2) = -t.sphi;
  m(2, 0) = S(0.0);
  m(2, 1) = t.sphi * inv_cth;
  m(2, 2) = t.cphi * inv_cth;
}

// T⁻¹(Θ), ω = T⁻¹ Θ̇   docs/equations.md §2 (closed form, regular everywhere)
template <class S, class M>
void FillEulerRateInverse(const Trig<S>& t, M&& m) noexcept {
  m(0, 0) = S(1.0);
  m(0, 1) = S(0.0);
  m(0, 2) = -t.sth;
  m(1, 0) = S(0.0);
  m(1, 1) = t.cphi;
  m(1, 2) = t.cth * t.sphi;
  m(2, 0) = S(0.0);
  m(2, 1) = -t.sphi;
  m(2, 2) = t.cth * t.cphi;
}

// Ṫ = ∂T/∂φ φ̇ + ∂T/∂θ θ̇ with Θ̇ = T(Θ) ω   docs/equations.md §2. Precondition: t from WithSecant.
template <class S, class M>
void FillEulerRateDerivative(const Trig<S>& t, const Vec3<S>& omega, M&& m) noexcept {
  const S inv_cth = t.inv_cth;
  const S tth = t.tth;
  const S inv_cth2 = inv_cth * inv_cth;
  const S q = omega[1];
  const S r = omega[2];
  const S phi_dot = omega[0] + (t.sphi * q + t.cphi * r) * tth;  // Θ̇ = T ω, row 1
  const S theta_dot = t.cphi * q - t.sphi * r;                   // Θ̇ = T ω, row 2
  m(0, 0) = S(0.0);
  m(0, 1) = t.cphi * tth * phi_dot + t.sphi * theta_dot * inv_cth2;
  m(0, 2) = -t.sphi * tth * phi_dot + t.cphi * theta_dot * inv_cth2;
  m(1, 0) = S(0.0);
  m(1, 1) = -t.sphi * phi_dot;
  m(1, 2) = -t.cphi * phi_dot;
  m(2, 0) = S(0.0);
  m(2, 1) = (t.cphi * t.cth * phi_dot + t.sphi * t.sth * theta_dot) * inv_cth2;
  m(2, 2) = (-t.sphi * t.cth * phi_dot + t.cphi * t.sth * theta_dot) * inv_cth2;
}

template <class S>
void FillJacobian(const Trig<S>& t, Mat6<S>* j) noexcept {
  j->template topRightCorner<3, 3>().setZero();
  j->template bottomLeftCorner<3, 3>().setZero();
  FillRotation(t, j->template topLeftCorner<3, 3>());
  FillEulerRate(t, j->template bottomRightCorner<3, 3>());
}

// J̇ = blockdiag(R S(ω), Ṫ)   docs/equations.md §2 (no angular current)
template <class S>
void FillJacobianDerivative(const Trig<S>& t, const Mat3<S>& r, const Vec3<S>& omega, Mat6<S>* j_dot) noexcept {
  j_dot->template topLeftCorner<3, 3>().noalias() = r * SkewOf<S>(omega);  // Ṙ = R S(ω)
  j_dot->template topRightCorner<3, 3>().setZero();
  j_dot->template bottomLeftCorner<3, 3>().setZero();
  FillEulerRateDerivative(t, omega, j_dot->template bottomRightCorner<3, 3>());
}

/// model::Jacobian for a scalar type S.
template <class S>
[[nodiscard]] StepStatus JacobianOf(const Vec6<S>& eta, Mat6<S>* j_out) noexcept {
  if (!AllFiniteOf(eta)) return StepStatus::kNonFinite;
  const Trig<S> raw = ComputeTrig<S>(eta, 3);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig<S> t = WithSecant(raw);
  FillJacobian(t, j_out);  // J(η) = blockdiag(R, T)   [Paper, Eq. (6)]
  return StepStatus::kOk;
}

/// model::ComputeKinematics for a scalar type S.
template <class S>
[[nodiscard]] StepStatus ComputeKinematicsOf(const Vec6<S>& eta, const Vec6<S>& nu,
                                             KinematicsTermsOf<S>* out) noexcept {
  if (!AllFiniteOf(eta) || !AllFiniteOf(nu)) return StepStatus::kNonFinite;
  const Trig<S> raw = ComputeTrig<S>(eta, 3);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig<S> t = WithSecant(raw);
  Mat3<S> r;
  FillRotation(t, r);
  // J = blockdiag(R, T)   [Paper, Eq. (6)]
  out->j.template topLeftCorner<3, 3>() = r;
  out->j.template topRightCorner<3, 3>().setZero();
  out->j.template bottomLeftCorner<3, 3>().setZero();
  FillEulerRate(t, out->j.template bottomRightCorner<3, 3>());
  // J⁻¹ = blockdiag(Rᵀ, T⁻¹)   docs/equations.md §2
  out->j_inv.template topLeftCorner<3, 3>() = r.transpose();
  out->j_inv.template topRightCorner<3, 3>().setZero();
  out->j_inv.template bottomLeftCorner<3, 3>().setZero();
  FillEulerRateInverse(t, out->j_inv.template bottomRightCorner<3, 3>());
  // J̇ = blockdiag(R S(ω), Ṫ)   docs/equations.md §2
  FillJacobianDerivative(t, r, Vec3<S>(nu.template tail<3>()), &out->j_dot);
  return StepStatus::kOk;
}

}  // namespace uuvsmc::model::kernels
