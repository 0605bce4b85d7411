// Internal: the exact verdicts of the checks whose quantities are rational in the gains (docs/verification.md
// "Conventions"): the formula templates of uuvsmc/verify/formulas.hpp instantiated for exact::Rational (GMP) on the
// gains' exact dyadic values, positive definiteness by exact LDLᵀ (exact::DecidePositiveDefinite), signs and
// identities exactly. Not installed; used by observer_checks.cpp and controller_checks.cpp.
#pragma once

#include <limits>

#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify::detail {

/// One exact verdict: `defined` is false when a denominator of the quantity is exactly 0 or an input is not
/// finite (then the check is not defined and fails); `margin` is the scale-free margin, for the inequalities and
/// identities computed exactly and rounded once (its sign is the verdict's), NaN where it is computed elsewhere.
struct ExactVerdict {
  bool defined{false};
  bool holds{false};
  double margin{std::numeric_limits<double>::quiet_NaN()};
};

/// The exact verdicts of one DOF of Theorem 2 (controller.*, lemma4.* per DOF).
struct ExactControllerDof {
  ExactVerdict gains_positive;  ///< min(C, K₁, …, K₄) > 0
  ExactVerdict pi_pd;           ///< Π ≻ 0 of (45)
  ExactVerdict pi1_pd;          ///< Π₁ ≻ 0 of (46)
  ExactVerdict pi2_pd;          ///< Π₂ ≻ 0 of (46)
  ExactVerdict gain_condition;  ///< m²k₃k₄ > k₂²[…], margin (lhs − rhs)/(|lhs| + |rhs|)
  ExactVerdict paper_inequality;  ///< as printed after (41), margin relative as gain_condition's
};
[[nodiscard]] ExactControllerDof ExactController(const DofGains& g);

/// m > 2, margin m − 2 (dimensionless).
[[nodiscard]] ExactVerdict ExactMGreaterThan2(double m);
/// Lemma 4's exponent a₃ = (2m−3)/(2m−2) against (lo, hi) = (0, ½) (as printed) or (½, 1) (corrected): margin
/// min(a₃ − lo, hi − a₃) (dimensionless).
[[nodiscard]] ExactVerdict ExactExponentRange(double m, int lo_num, int lo_den, int hi_num, int hi_den);

/// The exact verdicts of Theorem 1's rational checks (observer.*).
struct ExactObserver {
  ExactVerdict hurwitz;         ///< Routh–Hurwitz of s² + l₁s + l₂: l₁ > 0 ∧ l₂ > 0
  ExactVerdict lambda_pd;       ///< min(λ₁, λ₂) > 0
  ExactVerdict p_lyapunov;      ///< ĀᵀP + PĀ + Λ = 0 exactly for P of (15); margin −max|R|/max|Λ|
  ExactVerdict p_pd;            ///< P_ch ≻ 0
  ExactVerdict b1_pos;          ///< l₁ > L_k (b₁ = 2(l₁ − L_k)); margin (l₁ − L_k)/(l₁ + L_k)
  ExactVerdict c1_assumed;      ///< β₁ > ē_assumed; margin (β₁ − ē)/(β₁ + ē)
  ExactVerdict p1prime_pd;      ///< P′₁ ≻ 0 of (32)
  ExactVerdict p2prime_pd;      ///< P′₂ ≻ 0 of (33)
  ExactVerdict p2prime_identity;  ///< A′ᵀP′₁ + P′₁A′ + P′₂ = 0 exactly; margin −max|R|/max|P′₂|
  ExactVerdict mprime_printed;  ///< printed M′₁₁ = derived M′₁₁ exactly; margin −|p − d|/(|p| + |d|)
  ExactVerdict c2_pos;          ///< M_D > 0
};
[[nodiscard]] ExactObserver ExactObserverChecks(const observer::EshsmoGains& g, const LyapunovWeights& w,
                                                double lipschitz, double e2_bound_assumed, double xdot2_bound);

/// Y > 0 exactly (d₃ > 0 given Π ≻ 0: ‖ζ‖ ≥ 2).
[[nodiscard]] ExactVerdict ExactPositive(double x);

}  // namespace uuvsmc::verify::detail
