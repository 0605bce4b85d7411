/// @file
/// The one source of every closed-form formula of the stability proofs (Theorem 1's P, Ā, μ, A′, P′₁, P′₂, M′;
/// Theorem 2's Π, Π₁, Π₂, ζ, the gain condition, the printed inequality and Lemma 4's exponent; the bound constants
/// b₀, c₀, ‖B̄₁‖, κ, ē of eqs. (24)–(26), b₃, c₃, d₃ of eq. (53), V = ξᵀΠξ of eq. (45) and Lemma 4's time), as
/// function templates on the scalar. The library instantiates them for
///   - double in src/verify/matrices.cpp (the checks of `verify` and the bounds),
///   - outward-rounded intervals in src/verify/interval.cpp (the certificate of every verdict),
///   - Eigen AutoDiff dual numbers in src/tune/analytic.cpp (the exact Jacobians of `tune`; with
///     verify/formulas_autodiff.hpp, which every such translation unit includes),
/// and the proof programs instantiate them for GiNaC::ex (proofs/*.cpp), so the identities of proofs/*.md are
/// checked on the very expressions `verify` and `tune` evaluate.
///
/// Scalar needs +, −, ×, ÷ and unary − with itself and with the constant type of FormulaTraits (double by default:
/// AutoDiff and Boost.Interval combine doubles with their scalars directly), and a constructor from that constant.
/// Every constant is a rational num/den, exact in double (halves and small integers). A symbolic scalar whose
/// doubles are inexact (GiNaC turns a double into a float) specialises FormulaTraits (proofs/proof_util.hpp).
/// The few formulas with a square root, |·|, a power or log1p take them from ScalarFunctions<Scalar>: √ and |·|
/// are found by argument-dependent lookup by default; x^y and log(1 + x) exist for double (std::pow, std::log1p),
/// AutoDiff (verify/formulas_autodiff.hpp: the value by the double function, so it equals the double result bit
/// for bit) and GiNaC (proofs/proof_util.hpp). The interval policy has no rigorous exp or log
/// (src/verify/interval.hpp), so b₃, V and Lemma 4's time have no interval instantiation.
///
/// The operation order of each formula is the one the double code has always used, so the double results are
/// unchanged to the last bit. Matrices are row-major std::array (GiNaC::ex has no Eigen NumTraits).
#pragma once

#include <array>
#include <cmath>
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

/// The elementary functions of the formulas for a scalar type. The default has √ and |·| by argument-dependent
/// lookup (Boost.Interval, Eigen AutoDiff, GiNaC) and no power or log1p: a scalar that needs them specialises this.
template <class Scalar, class Enable = void>
struct ScalarFunctions {
  static Scalar Sqrt(const Scalar& x) {
    using std::sqrt;
    return sqrt(x);
  }
  static Scalar Abs(const Scalar& x) {
    using std::abs;
    return abs(x);
  }
};

/// double: the functions of <cmath>, as the double code has always called them.
template <>
struct ScalarFunctions<double> {
  static double Sqrt(double x) noexcept { return std::sqrt(x); }
  static double Abs(double x) noexcept { return std::abs(x); }
  static double Pow(double x, double y) noexcept { return std::pow(x, y); }
  static double Log1p(double x) noexcept { return std::log1p(x); }
};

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
template <class Scalar>
Scalar Sqrt(const Scalar& x) {
  return ScalarFunctions<Scalar>::Sqrt(x);
}
template <class Scalar>
Scalar Abs(const Scalar& x) {
  return ScalarFunctions<Scalar>::Abs(x);
}
template <class Scalar>
Scalar Pow(const Scalar& x, const Scalar& y) {
  return ScalarFunctions<Scalar>::Pow(x, y);
}
template <class Scalar>
Scalar Log1p(const Scalar& x) {
  return ScalarFunctions<Scalar>::Log1p(x);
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
// Observer bound constants (Theorem 1, eqs. (24)–(26)), from the spectrum of one channel's P

/// b₀ = (λ_min(Λ) − 2‖P‖L_k)/λ_max(P) with the best ε = ‖P‖/L_k and the corrected L_k² of (21):
/// (1/ε)‖P‖² + εL_k² = 2‖P‖L_k [Paper, Eq. (26)]; p_max = λ_max(P) = ‖P‖.
template <class Scalar>
Scalar B0(const Scalar& lambda_min, const Scalar& p_max, const Scalar& lipschitz) {
  return (lambda_min - internal::K<Scalar>(2) * p_max * lipschitz) / p_max;
}

/// b₀ as printed: L_k (not L_k²) in (21)–(22) and the Frobenius ‖P‖_F, best ε = ‖P‖_F/√L_k:
/// (λ_min(Λ) − 2‖P‖_F√L_k)/λ_max(P) [Paper, Eq. (26)], as printed.
template <class Scalar>
Scalar B0AsPrinted(const Scalar& lambda_min, const Scalar& p_frobenius, const Scalar& p_max, const Scalar& lipschitz) {
  return (lambda_min - internal::K<Scalar>(2) * p_frobenius * internal::Sqrt<Scalar>(lipschitz)) / p_max;
}

/// The bound on ‖B̄₁‖ of (24) over `channels` identical channels: per channel the two entries are at most
/// b₁ₐ = 2|p₁₂|(β₂ + β₃W) and b₁ᵦ = 2|p₁₂|β₁ + 2|p₂₂|(β₂ + β₃W) (|sgn| ≤ 1, |∫sgn(e₁)| ≤ W), so
/// ‖B̄₁‖ ≤ √(n(b₁ₐ² + b₁ᵦ²)) [Paper, Eq. (24)].
template <class Scalar>
Scalar B1NormBound(const Scalar& p12, const Scalar& p22, const Scalar& beta1, const Scalar& beta2,
                   const Scalar& beta3, const Scalar& sgn_integral_bound, const Scalar& channels) {
  using internal::Abs;
  using internal::K;
  const Scalar b1a = K<Scalar>(2) * Abs<Scalar>(p12) * (beta2 + beta3 * sgn_integral_bound);
  const Scalar b1b =
      K<Scalar>(2) * Abs<Scalar>(p12) * beta1 + K<Scalar>(2) * Abs<Scalar>(p22) * (beta2 + beta3 * sgn_integral_bound);
  return internal::Sqrt<Scalar>(channels * (b1a * b1a + b1b * b1b));
}

/// c₀ = (2M_D‖P‖ + ‖B̄₁‖)/√λ_min(P) [Paper, Eq. (26)].
template <class Scalar>
Scalar C0(const Scalar& xdot2_bound, const Scalar& p_max, const Scalar& b1_norm, const Scalar& p_min) {
  return (internal::K<Scalar>(2) * xdot2_bound * p_max + b1_norm) / internal::Sqrt<Scalar>(p_min);
}

/// κ = fraction × b, the κ ∈ (0, b) of Lemmas 2 and 4 (κ₀, κ₂, κ₃₁, κ₃₂).
template <class Scalar>
Scalar Kappa(const Scalar& fraction, const Scalar& b) {
  return fraction * b;
}

/// ē = (c₀/κ₀)/√λ_min(P): in Q₀ = {V₀^½ < c₀/κ₀}, ‖e‖ < ē [Paper, after Eq. (26)].
template <class Scalar>
Scalar EBar(const Scalar& c0, const Scalar& kappa0, const Scalar& p_min) {
  return (c0 / kappa0) / internal::Sqrt<Scalar>(p_min);
}

/// The printed M′₁₁ minus the derived one, (2μ₂ + μ₂²) − (μ₁² + 2μ₂) (= μ₂² − μ₁² in exact arithmetic)
/// [Paper, Eq. (33)], docs/equations.md §7.3.
template <class Scalar>
Scalar MPrimePrintedMinusDerived(const Scalar& mu1, const Scalar& mu2) {
  return MPrimePrinted(mu1, mu2)[0] - MPrimeDerived(mu1, mu2)[0];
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

/// The multipliers (a, b, c) of one split of V̇ (proofs/vdot_family.md): with r = |s|^(1/m) the monomials
/// Ωξ₁ξ₂ = ξ₁², Ωξ₂² = ξ₁ξ₂ and Ωξ₂ξ₃ = ξ₁ξ₃ coincide, so every valid pair (Π₁, Π₂) is
///   Π₁(a,b,c) = Π₁ + a S₁₂ + b S₂₂ + c S₂₃,   Π₂(a,b,c) = Π₂ − 2a S₁₁ − (b/2) S₁₂ − c S₁₃
/// (S_ii = e_ie_iᵀ, S_ij = e_ie_jᵀ + e_je_iᵀ); (0, 0, 0) is the split of eq. (46).
template <class Scalar>
struct SplitMultipliers {
  Scalar a, b, c;
};

/// Π₁(a,b,c) = Π₁ + a S₁₂ + b S₂₂ + c S₂₃ (proofs/vdot_family.md).
template <class Scalar>
Array3<Scalar> Pi1Family(const ControllerGains<Scalar>& g, const SplitMultipliers<Scalar>& x) {
  Array3<Scalar> p = Pi1(g);
  p[0][1] = p[0][1] + x.a;
  p[1][0] = p[0][1];
  p[1][1] = p[1][1] + x.b;
  p[1][2] = p[1][2] + x.c;
  p[2][1] = p[1][2];
  return p;
}

/// Π₂(a,b,c) = Π₂ − 2a S₁₁ − (b/2) S₁₂ − c S₁₃ (proofs/vdot_family.md).
template <class Scalar>
Array3<Scalar> Pi2Family(const ControllerGains<Scalar>& g, const SplitMultipliers<Scalar>& x) {
  using internal::K;
  Array3<Scalar> p = Pi2(g);
  p[0][0] = p[0][0] - K<Scalar>(2) * x.a;
  p[0][1] = p[0][1] - K<Scalar>(1, 2) * x.b;
  p[1][0] = p[0][1];
  p[0][2] = p[0][2] - x.c;
  p[2][0] = p[0][2];
  return p;
}

/// The closed-form member of the family, a = (m−1)/m k₁²k₂, b = −2k₁k₂², c = k₁k₂, for which, with
/// w = [k₁, k₂, −1] and D = diag(k₃, k₄, 0),
///   Π₁(a,b,c) = k₁((m−1)/m wwᵀ + D),   Π₂(a,b,c) = k₂(wwᵀ + D),
/// both positive definite for every k₁…k₄ > 0 and m > 1 (proofs/vdot_family.md).
template <class Scalar>
SplitMultipliers<Scalar> ClosedFormSplit(const ControllerGains<Scalar>& g) {
  using internal::K;
  return {(g.m - K<Scalar>(1)) / g.m * g.k1 * g.k1 * g.k2, -K<Scalar>(2) * g.k1 * g.k2 * g.k2, g.k1 * g.k2};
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

/// b₃ = λ_min(Π)^(1/(2m−2)) λ_min(Π₁)/λ_max(Π) of eq. (53), corrected: per DOF ‖ξ‖ ≥ |s|^((m−1)/m) = Ω^(−(m−1)),
/// so Ω ≥ (λ_min(Π)/V)^(1/(2m−2)) (the √6^(1/(m−1)) of the paper comes from the false bound (50))
/// [Paper, after Eq. (53)].
template <class Scalar>
Scalar B3(const Scalar& pi_min, const Scalar& pi1_min, const Scalar& pi_max, const Scalar& m) {
  using internal::K;
  return internal::Pow<Scalar>(pi_min, K<Scalar>(1) / (K<Scalar>(2) * m - K<Scalar>(2))) * pi1_min / pi_max;
}

/// c₃ = λ_min(Π₂)/λ_max(Π) [Paper, after Eq. (53)].
template <class Scalar>
Scalar C3(const Scalar& pi2_min, const Scalar& pi_max) {
  return pi2_min / pi_max;
}

/// d₃ = Y‖ζ‖/√λ_min(Π), Y ≥ |Γ̇| (docs/equations.md §7.7) [Paper, after Eq. (53)].
template <class Scalar>
Scalar D3(const Scalar& gamma_dot_bound, const Scalar& zeta_norm, const Scalar& pi_min) {
  return gamma_dot_bound * zeta_norm / internal::Sqrt<Scalar>(pi_min);
}

/// ⌈x⌋^a = sgn(x)|x|^a, 0 at x = 0 (the order of uuvsmc::SignedPow, core/math.hpp).
template <class Scalar>
Scalar SignedPow(const Scalar& x, const Scalar& a) {
  using internal::K;
  if (x == K<Scalar>(0)) return internal::KS<Scalar>(0);
  const Scalar magnitude = internal::Pow<Scalar>(internal::Abs<Scalar>(x), a);
  return x > K<Scalar>(0) ? magnitude : Scalar(-magnitude);
}

/// ξ = [⌈s⌋^((m−1)/m), s, z] [Paper, Eq. (45)].
template <class Scalar>
std::array<Scalar, 3> Xi(const Scalar& s, const Scalar& z, const Scalar& m) {
  return {SignedPow<Scalar>(s, (m - internal::K<Scalar>(1)) / m), s, z};
}

/// V = ξᵀΠξ [Paper, Eq. (45)], in the order in which Eigen (SSE2, x86-64) evaluates the fixed-size
/// xi.dot(Pi * xi) that the committed verification answers were computed with: rows 0 and 1 of Πξ as one packet,
/// (Πᵣ₀ξ₀ + Πᵣ₁ξ₁) + Πᵣ₂ξ₂, row 2 as a pairwise sum Π₂₀ξ₀ + (Π₂₁ξ₁ + Π₂₂ξ₂), then
/// (ξ₀(Πξ)₀ + ξ₁(Πξ)₁) + ξ₂(Πξ)₂. Fixing the order here makes V independent of Eigen's vectorisation.
template <class Scalar>
Scalar LyapunovV(const Array3<Scalar>& pi, const std::array<Scalar, 3>& xi) {
  const Scalar y0 = pi[0][0] * xi[0] + pi[0][1] * xi[1] + pi[0][2] * xi[2];
  const Scalar y1 = pi[1][0] * xi[0] + pi[1][1] * xi[1] + pi[1][2] * xi[2];
  const Scalar y2 = pi[2][0] * xi[0] + (pi[2][1] * xi[1] + pi[2][2] * xi[2]);
  return xi[0] * y0 + xi[1] * y1 + xi[2] * y2;
}

/// Lemma 4's time to Q (corrected, docs/equations.md §7.6): with ½ < a < 1, κ₁ ∈ (0, b), κ₂ ∈ (0, c),
///   T = ln[1 + (c−κ₂)V₀^(1−a)/(b−κ₁)] / ((c−κ₂)(1−a))   [Paper, Lemma 4], proofs/time_bounds.md.
/// The hypotheses and T = 0 inside Q are the caller's (verify::Lemma4Time).
template <class Scalar>
Scalar Lemma4Time(const Scalar& b, const Scalar& c, const Scalar& a, const Scalar& kappa1, const Scalar& kappa2,
                  const Scalar& v0) {
  using internal::K;
  const Scalar cc = c - kappa2, bb = b - kappa1;
  return internal::Log1p<Scalar>(cc * internal::Pow<Scalar>(v0, K<Scalar>(1) - a) / bb) / (cc * (K<Scalar>(1) - a));
}

/// Lemma 4's time as printed: 1/(c−κ₂)^(1−a) in place of 1/((c−κ₂)(1−a)) [Paper, Lemma 4], as printed.
template <class Scalar>
Scalar Lemma4TimePrinted(const Scalar& b, const Scalar& c, const Scalar& a, const Scalar& kappa1,
                         const Scalar& kappa2, const Scalar& v0) {
  using internal::K;
  const Scalar cc = c - kappa2, bb = b - kappa1;
  return internal::Log1p<Scalar>(cc * internal::Pow<Scalar>(v0, K<Scalar>(1) - a) / bb) /
         internal::Pow<Scalar>(cc, K<Scalar>(1) - a);
}

}  // namespace uuvsmc::verify::formulas
