/// @file
/// Scalar and element-wise helpers of the paper's notation: sgn with sgn(0) = 0, the signed power ⌈x⌋^a, and the
/// smallest signed angle ssa(·) ∈ (−π, π]. All are noexcept, allocation-free and finite for finite input.
#pragma once

#include <cmath>
#include <numbers>

#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc {

/// sgn(x) with sgn(0) = 0 [Paper, notation after Eq. (11)]. NaN maps to 0 so that a bad sample cannot flip a sign
/// term; callers check finiteness separately.
[[nodiscard]] constexpr double Sgn(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/// Signed power ⌈x⌋^a = |x|^a sgn(x) [Paper, notation of Eq. (40)]. For a > 0 it is odd, continuous, 0 at 0, and
/// finite for every finite x (overflow of |x|^a for huge |x| and a > 1 gives ±inf, as the mathematics does).
/// For a = 0 it is sgn(x).
[[nodiscard]] inline double SignedPow(double x, double a) noexcept {
  if (x == 0.0) return 0.0;
  const double magnitude = std::pow(std::fabs(x), a);
  return x > 0.0 ? magnitude : -magnitude;
}

/// Element-wise sgn of a fixed-size vector.
template <int N>
[[nodiscard]] inline Eigen::Matrix<double, N, 1> Sgn(const Eigen::Matrix<double, N, 1>& v) noexcept {
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = Sgn(v[i]);
  return out;
}

/// Element-wise signed power ⌈v⌋^a of a fixed-size vector.
template <int N>
[[nodiscard]] inline Eigen::Matrix<double, N, 1> SignedPow(const Eigen::Matrix<double, N, 1>& v, double a) noexcept {
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = SignedPow(v[i], a);
  return out;
}

/// ⌈x⌋^(1 − 1/m) and ⌈x⌋^(1 − 2/m), the two signed powers of FSTSMC's reaching law and integral term
/// [Paper, Eqs. (40)–(41)], from one pow: with q = |x|^(−1/m), |x|^((m−1)/m) = |x|·q and |x|^((m−2)/m) = |x|·q·q
/// (multiplied in that order, so q² is never formed and cannot overflow for m > 2). x = 0 gives 0 for both.
/// Within a few ulp of SignedPow(x, (m − 1)/m) and SignedPow(x, (m − 2)/m), plus the effect of rounding the
/// exponents, ≈ |ln|x||·ε (tests/core/math_test.cpp).
template <class S>
struct SignedPowPairOf {
  S first;   ///< ⌈x⌋^((m−1)/m)
  S second;  ///< ⌈x⌋^((m−2)/m)
};
using SignedPowPair = SignedPowPairOf<double>;
/// For a scalar type S (double or core/dual.hpp's Dual, whose m may be a variable too); at x = 0 both powers and
/// their derivatives are 0 (the one-sided choice of docs/tuning.md "Non-smooth points": the true derivative of
/// ⌈x⌋^a, a < 1, is unbounded there).
/// @param neg_inv_m −1/m.
template <class S>
[[nodiscard]] inline SignedPowPairOf<S> SignedPowsOfMOf(const S& x, const S& neg_inv_m) noexcept {
  using Ops = ScalarOps<S>;
  if (x == 0.0) return {Ops::Constant(0.0), Ops::Constant(0.0)};
  const S magnitude = Ops::Abs(x);
  const S q = Ops::Pow(magnitude, neg_inv_m);  // |x|^(−1/m)
  const S first = magnitude * q;               // |x|^((m−1)/m)
  const S second = first * q;                  // |x|^((m−2)/m)
  return x > 0.0 ? SignedPowPairOf<S>{first, second} : SignedPowPairOf<S>{S(-first), S(-second)};
}
/// @param neg_inv_m −1/m.
[[nodiscard]] inline SignedPowPair SignedPowsOfM(double x, double neg_inv_m) noexcept {
  return SignedPowsOfMOf<double>(x, neg_inv_m);
}

/// Smallest signed angle: maps an angle (rad) to (−π, π]. [Fossen 2011, ssa]
/// An angle already in (−π, π] is returned unchanged, which is what remainder(x, 2π) returns there (|x/2π| ≤ ½,
/// rounded half to even: n = 0), so the result is bit-identical to the remainder form; the shortcut skips glibc's
/// remainder, which costs 13 ns at best and hundreds of ns for some ordinary arguments (benchmarks/README.md).
[[nodiscard]] inline double WrapAngle(double angle) noexcept {
  constexpr double kPi = std::numbers::pi;
  if (angle > -kPi && angle <= kPi) return angle;     // NaN fails both comparisons and takes the remainder path
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

/// WrapAngle of a scalar type S: the wrapped value with the derivatives of the angle (a shift by 2πn).
template <class S>
[[nodiscard]] inline S WrapAngleOf(const S& angle) noexcept {
  return ScalarOps<S>::WithValue(angle, WrapAngle(ScalarOps<S>::Value(angle)));
}

/// Pose error η − η_d with the three angle components wrapped by WrapAngle [docs/equations.md §3.3 item 4], for a
/// scalar type S of η (double or Dual; η_d is the reference, double).
template <class S>
[[nodiscard]] inline Vec6<S> PoseErrorOf(const Vec6<S>& eta, const Vector6& eta_d) noexcept {
  Vec6<S> e = eta - eta_d.template cast<S>();
  for (int i = 3; i < 6; ++i) e[i] = WrapAngleOf(e[i]);
  return e;
}

/// Pose error η − η_d with the three angle components wrapped by WrapAngle [docs/equations.md §3.3 item 4].
[[nodiscard]] inline Vector6 PoseError(const Vector6& eta, const Vector6& eta_d) noexcept {
  return PoseErrorOf<double>(eta, eta_d);
}

/// Skew-symmetric matrix S(a) with S(a) b = a × b, for a scalar type S (double or Dual).
template <class S>
[[nodiscard]] inline Mat3<S> SkewOf(const Vec3<S>& a) noexcept {
  Mat3<S> s;
  s << S(0.0), -a.z(), a.y(), a.z(), S(0.0), -a.x(), -a.y(), a.x(), S(0.0);
  return s;
}
/// Skew-symmetric matrix S(a) with S(a) b = a × b.
[[nodiscard]] inline Matrix3 Skew(const Vector3& a) noexcept { return SkewOf<double>(a); }

[[nodiscard]] constexpr double DegToRad(double deg) noexcept { return deg * std::numbers::pi / 180.0; }
[[nodiscard]] constexpr double RadToDeg(double rad) noexcept { return rad * 180.0 / std::numbers::pi; }

/// True when every component is finite.
template <typename Derived>
[[nodiscard]] inline bool AllFinite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.allFinite();
}

}  // namespace uuvsmc
