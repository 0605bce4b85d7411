/// @file
/// The one source of every closed-form formula of the stability proofs (Theorem 1's P, Ā, μ, A′, P′₁, P′₂, M′;
/// Theorem 2's Π, Π₁, Π₂, ζ, the gain condition, the printed inequality and Lemma 4's exponent), as function
/// templates on the scalar. The library instantiates them for
///   - double in src/verify/matrices.cpp (the checks of `verify` and the bounds),
///   - outward-rounded intervals in src/verify/interval.cpp (the certificate of every verdict),
///   - Eigen AutoDiff dual numbers in src/tune/analytic.cpp (the exact Jacobians of `tune`),
/// and the proof programs instantiate them for GiNaC::ex (proofs/*.cpp), so the identities of proofs/*.md are
/// checked on the very expressions `verify` and `tune` evaluate.
///
/// Scalar needs +, −, ×, ÷ and unary − with itself and with the constant type of FormulaTraits (double by default:
/// AutoDiff and Boost.Interval combine doubles with their scalars directly), and a constructor from that constant.
/// Every constant is a rational num/den, exact in double (halves and small integers). A symbolic scalar whose
/// doubles are inexact (GiNaC turns a double into a float) specialises FormulaTraits (proofs/proof_util.hpp).
///
/// The operation order of each formula is the one the double code has always used, so the double results are
/// unchanged to the last bit. Matrices are row-major std::array (GiNaC::ex has no Eigen NumTraits).
#pragma once

#include <array>
#include <cstddef>

namespace uuvsmc::verify::formulas {

/// The constants of the formulas for a scalar type: Rational(num, den) is the exact constant num/den, in a type
/// that combines with Scalar by the arithmetic operators and converts to Scalar.
template <class Scalar>
struct FormulaTraits {
  static constexpr double Rational(int num, int den = 1) noexcept {
    return static_cast<double>(num) / static_cast<double>(den);
  }
};

template <class Scalar, std::size_t N>
using SquareArray = std::array<std::array<Scalar, N>, N>;
template <class Scalar>
using Array2 = SquareArray<Scalar, 2>;
template <class Scalar>
using Array3 = SquareArray<Scalar, 3>;

namespace internal {
/// The exact constant num/den for Scalar.
template <class Scalar>
constexpr auto K(int num, int den = 1) {
  return FormulaTraits<Scalar>::Rational(num, den);
}
/// The constant num/den as a Scalar (a matrix entry that is a constant).
template <class Scalar>
Scalar KS(int num, int den = 1) {
  return Scalar(FormulaTraits<Scalar>::Rational(num, den));
}
}  // namespace internal

// ----------------------------------------------------------------------------------------------------------------
// Observer (Theorem 1), one channel

/// Ā = [−l₁ 1; −l₂ 0] of one channel [Paper, Eq. (14)].
template <class Scalar>
Array2<Scalar> AbarChannel(const Scalar& l1, const Scalar& l2) {
  using internal::KS;
  return {{{-l1, KS<Scalar>(1)}, {-l2, KS<Scalar>(0)}}};
}

/// P of one channel as printed in eq. (15), weights Λ = diag(λ₁, λ₂) [Paper, Eq. (15)]:
///   p₁₁ = (λ₁ + l₂λ₂)/(2l₁),  p₁₂ = −λ₂/2,  p₂₂ = λ₁/(2l₁l₂) + λ₂/(2l₁) + l₁λ₂/(2l₂)
/// (proofs/lyapunov_p.md: ĀᵀP + PĀ = −Λ).
template <class Scalar>
Array2<Scalar> PChannel(const Scalar& l1, const Scalar& l2, const Scalar& lambda1, const Scalar& lambda2) {
  using internal::K;
  const Scalar p11 = K<Scalar>(1, 2) / l1 * lambda1 + K<Scalar>(1, 2) / l1 * l2 * lambda2;
  const Scalar p12 = K<Scalar>(-1, 2) * lambda2;
  const Scalar p22 = K<Scalar>(1, 2) / (l1 * l2) * lambda1 + (K<Scalar>(1, 2) / l1 + K<Scalar>(1, 2) * l1 / l2) * lambda2;
  return {{{p11, p12}, {p12, p22}}};
}

/// μ₁ = β₂/β₁ [Paper, Eq. (31)].
template <class Scalar>
Scalar Mu1(const Scalar& beta1, const Scalar& beta2) {
  return beta2 / beta1;
}
/// μ₂ = β₃/β₁ [Paper, Eq. (31)].
template <class Scalar>
Scalar Mu2(const Scalar& beta1, const Scalar& beta3) {
  return beta3 / beta1;
}

/// A′ = [−μ₁ 1; −μ₂ 0] of the reduced error system [Paper, Eq. (31)].
template <class Scalar>
Array2<Scalar> APrime(const Scalar& mu1, const Scalar& mu2) {
  using internal::KS;
  return {{{-mu1, KS<Scalar>(1)}, {-mu2, KS<Scalar>(0)}}};
}

/// P′₁ = [μ₁²/2 + μ₂, −μ₁/2; −μ₁/2, 1] [Paper, Eq. (32)].
template <class Scalar>
Array2<Scalar> P1Prime(const Scalar& mu1, const Scalar& mu2) {
  using internal::K;
  const Scalar p11 = K<Scalar>(1, 2) * mu1 * mu1 + mu2;
  const Scalar p12 = K<Scalar>(-1, 2) * mu1;
  return {{{p11, p12}, {p12, internal::KS<Scalar>(1)}}};
}

/// P′₂ = [μ₁³ + μ₁μ₂, −μ₁²; −μ₁², μ₁] as printed [Paper, Eq. (33)] (proofs/observer_reduced.md:
/// A′ᵀP′₁ + P′₁A′ = −P′₂).
template <class Scalar>
Array2<Scalar> P2Prime(const Scalar& mu1, const Scalar& mu2) {
  const Scalar p11 = mu1 * mu2 + mu1 * mu1 * mu1;
  const Scalar p12 = -mu1 * mu1;
  return {{{p11, p12}, {p12, mu1}}};
}

/// M′ = [μ₁² + 2μ₂, −μ₁] as derived from (31)–(32): V̇₂ = −e′ᵀP′₂e′ + ẋ₂M′e′ (docs/equations.md §7.3).
template <class Scalar>
std::array<Scalar, 2> MPrimeDerived(const Scalar& mu1, const Scalar& mu2) {
  return {mu1 * mu1 + internal::K<Scalar>(2) * mu2, -mu1};
}

/// M′ = [2μ₂ + μ₂², −μ₁] as printed in eq. (33) (a typo, docs/equations.md §7.3) [Paper, Eq. (33)].
template <class Scalar>
std::array<Scalar, 2> MPrimePrinted(const Scalar& mu1, const Scalar& mu2) {
  return {internal::K<Scalar>(2) * mu2 + mu2 * mu2, -mu1};
}

// ----------------------------------------------------------------------------------------------------------------
// Controller (Theorem 2), one DOF

/// The gains of one DOF of FSTSMC that the matrices depend on (K_j → k_j of [Paper, Eq. (41)]).
template <class Scalar>
struct ControllerGains {
  Scalar m, k1, k2, k3, k4;
};

/// Π = ½ [2m/(m−1) k₃ + k₁², k₁k₂, −k₁; k₁k₂, 2k₄ + k₂², −k₂; −k₁, −k₂, 2] of V = ξᵀΠξ [Paper, Eq. (45)].
template <class Scalar>
Array3<Scalar> Pi(const ControllerGains<Scalar>& g) {
  using internal::K;
  const Scalar& m = g.m;
  const Scalar a11 = K<Scalar>(1, 2) * (K<Scalar>(2) * m / (m - K<Scalar>(1)) * g.k3 + g.k1 * g.k1);
  const Scalar a12 = K<Scalar>(1, 2) * (g.k1 * g.k2);
  const Scalar a13 = K<Scalar>(1, 2) * (-g.k1);
  const Scalar a22 = K<Scalar>(1, 2) * (K<Scalar>(2) * g.k4 + g.k2 * g.k2);
  const Scalar a23 = K<Scalar>(1, 2) * (-g.k2);
  const Scalar a33 = internal::KS<Scalar>(1);
  return {{{a11, a12, a13}, {a12, a22, a23}, {a13, a23, a33}}};
}

/// Π₁ of V̇ = −Ω ξᵀΠ₁ξ − ξᵀΠ₂ξ + Γ̇ ζξ [Paper, Eq. (46)], as reconstructed in docs/equations.md §7.4:
///   Π₁ = (1/m) [k₁(mk₃ + (m−1)k₁²), 0, −(m−1)k₁²; 0, k₁((3m−1)k₂² + mk₄), −(2m−1)k₁k₂;
///               −(m−1)k₁², −(2m−1)k₁k₂, (m−1)k₁]   (proofs/vdot_decomposition.md, proofs/det_pi1.md).
template <class Scalar>
Array3<Scalar> Pi1(const ControllerGains<Scalar>& g) {
  using internal::K;
  const Scalar& m = g.m;
  const Scalar a11 = g.k1 * (m * g.k3 + (m - K<Scalar>(1)) * g.k1 * g.k1) / m;
  const Scalar a13 = -(m - K<Scalar>(1)) * g.k1 * g.k1 / m;
  const Scalar a22 = g.k1 * ((K<Scalar>(3) * m - K<Scalar>(1)) * g.k2 * g.k2 + m * g.k4) / m;
  const Scalar a23 = -(K<Scalar>(2) * m - K<Scalar>(1)) * g.k1 * g.k2 / m;
  const Scalar a33 = (m - K<Scalar>(1)) * g.k1 / m;
  const Scalar zero = internal::KS<Scalar>(0);
  return {{{a11, zero, a13}, {zero, a22, a23}, {a13, a23, a33}}};
}

/// Π₂ of [Paper, Eq. (46)], as reconstructed in docs/equations.md §7.4:
///   Π₂ = [k₂(k₃ + (3m−2)/m k₁²), 0, 0; 0, k₂(k₂² + k₄), −k₂²; 0, −k₂², k₂].
template <class Scalar>
Array3<Scalar> Pi2(const ControllerGains<Scalar>& g) {
  using internal::K;
  const Scalar& m = g.m;
  const Scalar a11 = g.k2 * (g.k3 + (K<Scalar>(3) * m - K<Scalar>(2)) / m * g.k1 * g.k1);
  const Scalar a22 = g.k2 * (g.k2 * g.k2 + g.k4);
  const Scalar a23 = -g.k2 * g.k2;
  const Scalar zero = internal::KS<Scalar>(0);
  return {{{a11, zero, zero}, {zero, a22, a23}, {zero, a23, g.k2}}};
}

/// ζ = [−k₁, −k₂, 2]: the Γ̇ term of V̇ is Γ̇ ζξ [Paper, Eq. (46)].
template <class Scalar>
std::array<Scalar, 3> Zeta(const ControllerGains<Scalar>& g) {
  return {-g.k1, -g.k2, internal::KS<Scalar>(2)};
}

/// The two sides of the exact condition for Π₁ ≻ 0 (docs/equations.md §7.4, boxed):
///   lhs = m²k₃k₄ > rhs = k₂²[m³/(m−1) k₃ + (2m−1)² k₁²].
template <class Scalar>
struct GainConditionSides {
  Scalar lhs, rhs;
};

template <class Scalar>
GainConditionSides<Scalar> GainConditionTerms(const ControllerGains<Scalar>& g) {
  using internal::K;
  const Scalar& m = g.m;
  const Scalar lhs = m * m * g.k3 * g.k4;
  const Scalar rhs = g.k2 * g.k2 *
                     (m * m * m / (m - K<Scalar>(1)) * g.k3 +
                      (K<Scalar>(2) * m - K<Scalar>(1)) * (K<Scalar>(2) * m - K<Scalar>(1)) * g.k1 * g.k1);
  return {lhs, rhs};
}

/// The gain condition as lhs − rhs: m²k₃k₄ − k₂²[m³/(m−1) k₃ + (2m−1)² k₁²] (docs/equations.md §7.4, boxed);
/// det Π₁ = k₁³(m−1)/m³ × this (proofs/det_pi1.md).
template <class Scalar>
Scalar GainCondition(const ControllerGains<Scalar>& g) {
  const GainConditionSides<Scalar> s = GainConditionTerms(g);
  return s.lhs - s.rhs;
}

/// The inequality printed after eq. (41), left side: −[m³k₃/(m−1) + (4m²−4m+1)k₁²] + m²k₃k₄k₂²
/// [Paper, after Eq. (41)], as printed.
template <class Scalar>
Scalar PaperInequality(const ControllerGains<Scalar>& g) {
  using internal::K;
  const Scalar& m = g.m;
  return -(m * m * m * g.k3 / (m - K<Scalar>(1)) + (K<Scalar>(4) * m * m - K<Scalar>(4) * m + K<Scalar>(1)) * g.k1 * g.k1) +
         m * m * g.k3 * g.k4 * g.k2 * g.k2;
}

/// a₃ = (2m−3)/(2m−2), the exponent of eq. (53) [Paper, after Eq. (53)].
template <class Scalar>
Scalar Lemma4Exponent(const Scalar& m) {
  using internal::K;
  return (K<Scalar>(2) * m - K<Scalar>(3)) / (K<Scalar>(2) * m - K<Scalar>(2));
}

}  // namespace uuvsmc::verify::formulas
