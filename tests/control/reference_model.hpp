/// @file
/// Test-only reference model of the paper's platform, written out from docs/equations.md §2–3 independently of
/// src/model: diagonal M, f = C(v)v + D(v)v + g(η) in closed form, J(η) from the printed R and T, J⁻¹ by a
/// numerical LU inverse (not the closed form the library uses) and J̇v by a central finite difference of J along
/// Θ̇ = T(Θ)ω. The control and observer tests compare the library's laws against formulas built from these.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc_test {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;

/// M = M_RB + M_A, diagonal (docs/equations.md §3.2 [V]): kg, kg·m².
inline Vector6 RefMassDiagonal() {
  Vector6 m;
  m << 7448.85, 8851.81, 11659.25, 3702.00, 7705.17, 7295.41;
  return m;
}
inline Vector6 RefLinearDamping() {
  Vector6 d;
  d << 3610.00, 2462.99, 4566.59, 9810.00, 5220.90, 5841.54;
  return d;
}
inline Vector6 RefQuadraticDamping() {
  Vector6 d;
  d << 952.00, 2442.78, 530.46, 890.00, 1876.00, 2085.52;
  return d;
}
/// Buoyancy B = W = m g = 4187.5 · 9.81 N and the CB height 0.493 m above the CG (docs/equations.md §3.2).
inline constexpr double kRefBuoyancy = 4187.5 * 9.81;
inline constexpr double kRefCbHeight = 0.493;

/// R(Θ) exactly as printed in docs/equations.md §2.
inline Matrix3 RefRotation(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Matrix3 r;
  r << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  return r;
}

/// T(Θ) as printed in docs/equations.md §2.
inline Matrix3 RefEulerRate(double phi, double theta) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), tt = std::tan(theta);
  Matrix3 t;
  t << 1.0, sf * tt, cf * tt,  //
      0.0, cf, -sf,            //
      0.0, sf / ct, cf / ct;
  return t;
}

inline Matrix6 RefJ(const Vector6& eta) {
  Matrix6 j = Matrix6::Zero();
  j.topLeftCorner<3, 3>() = RefRotation(eta[3], eta[4], eta[5]);
  j.bottomRightCorner<3, 3>() = RefEulerRate(eta[3], eta[4]);
  return j;
}

/// J(η)⁻¹ by LU decomposition (deliberately not the closed form blockdiag(Rᵀ, T⁻¹)).
inline Matrix6 RefJInverse(const Vector6& eta) { return RefJ(eta).partialPivLu().inverse(); }

/// J̇(η, v) v by the central difference (J(η + hη̇) − J(η − hη̇)) v / 2h, with η̇ = J(η) v (J depends on Θ only).
/// Truncation O(h²‖η̇‖²) ≈ 1e-12, round-off ≈ 1e-16/h ≈ 1e-10 relative.
inline Vector6 RefJDotTimes(const Vector6& eta, const Vector6& v) {
  constexpr double kH = 1e-6;
  const Vector6 eta_dot = RefJ(eta) * v;
  return (RefJ(eta + kH * eta_dot) - RefJ(eta - kH * eta_dot)) * v / (2.0 * kH);
}

/// f(v, η) = C(v)v + D(v)v + g(η), docs/equations.md §3.2: C(v)v = [ω×(M₁₁ν₁); ν₁×(M₁₁ν₁) + ω×(M₂₂ω)],
/// D(v) = D_L + diag(d_N|v|), g = [0, 0, 0, 0.493 B cθ sφ, 0.493 B sθ, 0] (W = B).
inline Vector6 RefF(const Vector6& v, const Vector6& eta) {
  const Vector6 m = RefMassDiagonal();
  const Vector3 nu1 = v.head<3>();
  const Vector3 nu2 = v.tail<3>();
  const Vector3 p1 = m.head<3>().cwiseProduct(nu1);
  const Vector3 p2 = m.tail<3>().cwiseProduct(nu2);
  Vector6 coriolis;
  coriolis.head<3>() = nu2.cross(p1);
  coriolis.tail<3>() = nu1.cross(p1) + nu2.cross(p2);
  Vector6 damping;
  for (int i = 0; i < 6; ++i) {
    damping[i] = (RefLinearDamping()[i] + RefQuadraticDamping()[i] * std::fabs(v[i])) * v[i];
  }
  Vector6 restoring = Vector6::Zero();
  restoring[3] = kRefCbHeight * kRefBuoyancy * std::cos(eta[4]) * std::sin(eta[3]);
  restoring[4] = kRefCbHeight * kRefBuoyancy * std::sin(eta[4]);
  return coriolis + damping + restoring;
}

/// ⌈x⌋^a = |x|^a sgn(x), element-wise, written with copysign (not the library's SignedPow).
inline Vector6 RefSignedPow(const Vector6& x, double a) {
  Vector6 out;
  for (int i = 0; i < 6; ++i) out[i] = x[i] == 0.0 ? 0.0 : std::copysign(std::pow(std::fabs(x[i]), a), x[i]);
  return out;
}

inline Vector6 RefSgn(const Vector6& x) {
  Vector6 out;
  for (int i = 0; i < 6; ++i) out[i] = x[i] > 0.0 ? 1.0 : (x[i] < 0.0 ? -1.0 : 0.0);
  return out;
}

/// η − η_d with the angle differences brought into (−π, π] by subtracting the nearest multiple of 2π.
inline Vector6 RefPoseError(const Vector6& eta, const Vector6& eta_d) {
  Vector6 e = eta - eta_d;
  for (int i = 3; i < 6; ++i) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    e[i] -= kTwoPi * std::round(e[i] / kTwoPi);
  }
  return e;
}

/// Largest |component| of a, at least `floor`, as the scale of a relative tolerance.
inline double Scale(const Vector6& a, double floor = 1.0) { return std::max(floor, a.cwiseAbs().maxCoeff()); }

}  // namespace uuvsmc_test
