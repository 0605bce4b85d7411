/// @file
/// Exact rational arithmetic for the verdicts of `verify` (docs/verification.md "Exact verdicts"). Every finite
/// double is a dyadic rational, so a gain set read from a file is a vector of exact rationals, and every matrix of
/// the proofs whose entries are rational functions of the gains (Π, Π₁, Π₂ of eqs. (45)–(46), P of (15), P′₁, P′₂
/// of (32)–(33)) is an exact rational matrix: its positive definiteness is decided exactly by an LDLᵀ
/// factorisation in rationals, with no rounding and no scaling dependence.
///
/// Rational is Boost.Multiprecision's mpq_rational (GMP's arbitrary-precision rationals). The formula templates of
/// verify/formulas.hpp instantiate for it through the FormulaTraits specialisation below.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/multiprecision/gmp.hpp>

#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify::exact {

using Rational = boost::multiprecision::mpq_rational;

/// The exact value of a finite double (its dyadic rational). @pre std::isfinite(x); a non-finite x gives 0.
[[nodiscard]] Rational FromDouble(double x);

/// A double within one ulp of q (Boost.Multiprecision's conversion), for printing and margins only.
[[nodiscard]] double ToDouble(const Rational& q);

/// "p/q" in lowest terms, or "p" for an integer; what certificates store.
[[nodiscard]] std::string ToString(const Rational& q);

/// Parses "p", "-p" or "p/q" (q > 0, decimal digits only) as written by ToString. nullopt for anything else.
[[nodiscard]] std::optional<Rational> Parse(std::string_view text);

/// Outcome of the exact positive-definiteness test of a symmetric matrix.
struct PdDecision {
  bool positive_definite{false};
  /// The pivots d₁, d₂, … of A = LDLᵀ (no pivoting), up to and including the first that is ≤ 0; all n when A ≻ 0.
  /// d_k = Δ_k/Δ_{k−1} (Δ the leading principal minors), so A ≻ 0 ⇔ every d_k > 0 (Sylvester).
  std::vector<Rational> pivots;
  /// 0-based index of the first pivot ≤ 0; −1 when positive definite.
  int first_non_positive{-1};
};

/// Exact LDLᵀ of the symmetric n×n matrix given row-major (only the lower triangle is read).
/// @pre a.size() == n·n.
[[nodiscard]] PdDecision DecidePositiveDefinite(const std::vector<Rational>& a, std::size_t n);

template <std::size_t N>
[[nodiscard]] PdDecision DecidePositiveDefinite(const formulas::SquareArray<Rational, N>& a) {
  std::vector<Rational> flat;
  flat.reserve(N * N);
  for (const auto& row : a) flat.insert(flat.end(), row.begin(), row.end());
  return DecidePositiveDefinite(flat, N);
}

/// A margin of positive definiteness that does not depend on the scaling of the matrix: the smallest eigenvalue
/// of D^(−½) A D^(−½) with D = diag(A) (invariant under A → SAS for positive diagonal S; in (−∞, 1], 1 for a
/// diagonal matrix). Floating point, for reporting only (the verdict is DecidePositiveDefinite's). When some
/// diagonal entry is ≤ 0, the matrix is not positive definite and the margin is min_i a_ii / max_i |a_ii| (≤ 0;
/// −1 if every diagonal entry is 0 and A ≠ 0; 0 for the zero matrix).
[[nodiscard]] double ScaledMinEigenvalue(const std::vector<double>& a, std::size_t n);

template <std::size_t N>
[[nodiscard]] double ScaledMinEigenvalue(const formulas::SquareArray<double, N>& a) {
  std::vector<double> flat;
  flat.reserve(N * N);
  for (const auto& row : a) flat.insert(flat.end(), row.begin(), row.end());
  return ScaledMinEigenvalue(flat, N);
}

}  // namespace uuvsmc::verify::exact

/// The exact constants of the formulas for Rational.
template <>
struct uuvsmc::verify::formulas::FormulaTraits<uuvsmc::verify::exact::Rational> {
  static uuvsmc::verify::exact::Rational Rational(int num, int den = 1) {
    return uuvsmc::verify::exact::Rational(num, den);
  }
};

/// |·| for Rational; a formula that needs √, a power or log1p has no exact instantiation (a compile error).
template <>
struct uuvsmc::verify::formulas::ScalarFunctions<uuvsmc::verify::exact::Rational> {
  static uuvsmc::verify::exact::Rational Abs(const uuvsmc::verify::exact::Rational& x) {
    return x < 0 ? uuvsmc::verify::exact::Rational(-x) : x;
  }
};
