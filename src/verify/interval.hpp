// Internal: outward-rounded interval arithmetic (Boost.Interval) for the independent re-check of the verdicts of
// src/verify/observer_checks.cpp and controller_checks.cpp. Not installed; tests include it through the src/
// include path.
//
// Rounding policy. Boost's rounded_arith_std switches the FPU rounding mode around each operation. That is only
// sound if the compiler does not move floating-point operations across the mode switches, which GCC guarantees
// only under -frounding-math (not a flag of this library). OutwardRounding instead keeps round-to-nearest, in
// which every +, −, ×, ÷ and √ is correctly rounded (IEEE 754: error ≤ ½ ulp), and widens each result by one ulp
// with std::nextafter. The enclosure is therefore rigorous at any optimisation level, as long as the build does
// not use -ffast-math or x87 excess precision (x86-64 uses SSE2). Only those five operations are used here.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <boost/numeric/interval.hpp>

#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/check.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify::detail {

/// Boost.Interval rounding policy: round to nearest, then one ulp outward.
struct OutwardRounding {
  static double Down(double x) noexcept { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
  static double Up(double x) noexcept { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

  void init() noexcept {}
  template <class U>
  double conv_down(const U& v) noexcept {
    if constexpr (std::is_same_v<U, double>) {
      return v;  // exact
    } else {
      return Down(static_cast<double>(v));
    }
  }
  template <class U>
  double conv_up(const U& v) noexcept {
    if constexpr (std::is_same_v<U, double>) {
      return v;
    } else {
      return Up(static_cast<double>(v));
    }
  }
  double add_down(double x, double y) noexcept { return Down(x + y); }
  double add_up(double x, double y) noexcept { return Up(x + y); }
  double sub_down(double x, double y) noexcept { return Down(x - y); }
  double sub_up(double x, double y) noexcept { return Up(x - y); }
  double mul_down(double x, double y) noexcept { return Down(x * y); }
  double mul_up(double x, double y) noexcept { return Up(x * y); }
  double div_down(double x, double y) noexcept { return Down(x / y); }
  double div_up(double x, double y) noexcept { return Up(x / y); }
  double median(double x, double y) noexcept { return 0.5 * (x + y); }
  double sqrt_down(double x) noexcept { return x <= 0.0 ? 0.0 : Down(std::sqrt(x)); }
  double sqrt_up(double x) noexcept { return Up(std::sqrt(x)); }
  double int_down(double x) noexcept { return std::floor(x); }
  double int_up(double x) noexcept { return std::ceil(x); }
};

using Interval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<OutwardRounding,
                                                   boost::numeric::interval_lib::checking_base<double>>>;

template <int N>
using IntervalMatrix = std::array<std::array<Interval, N>, N>;

/// A verdict settled by interval arithmetic, or left open.
enum class Tri { kTrue, kFalse, kUnknown };

/// x > 0 for every point of the enclosure (kTrue), for none (kFalse), or undecided.
[[nodiscard]] Tri Positive(const Interval& x) noexcept;
/// |x| ≤ tol for every point (kTrue), for none (kFalse), or undecided.
[[nodiscard]] Tri WithinTolerance(const Interval& x, double tol) noexcept;
[[nodiscard]] Tri And(Tri a, Tri b) noexcept;

/// Leading principal minors Δ₁ … Δ_N of a symmetric interval matrix, by cofactor expansion.
[[nodiscard]] std::array<Interval, 2> LeadingMinors(const IntervalMatrix<2>& a) noexcept;
[[nodiscard]] std::array<Interval, 3> LeadingMinors(const IntervalMatrix<3>& a) noexcept;
/// Sylvester's criterion on the enclosures: kTrue if every Δ_k > 0 is certain, kFalse if some Δ_k ≤ 0 is
/// certain, kUnknown otherwise.
[[nodiscard]] Tri PositiveDefinite(const IntervalMatrix<2>& a) noexcept;
[[nodiscard]] Tri PositiveDefinite(const IntervalMatrix<3>& a) noexcept;

/// Compares a floating-point verdict with the interval verdict.
[[nodiscard]] Certificate Compare(bool float_verdict, Tri interval_verdict) noexcept;

/// The enclosure of the exact value of a double (a point interval), or the whole line for NaN/inf.
[[nodiscard]] Interval Point(double x) noexcept;

// Closed forms of matrices.hpp, evaluated in interval arithmetic from the (exact) double gains: the templates of
// uuvsmc/verify/formulas.hpp instantiated for Interval.
[[nodiscard]] IntervalMatrix<2> IntervalPChannel(const observer::EshsmoGains& g, const LyapunovWeights& w) noexcept;
/// ĀᵀP + PĀ + Λ of one channel with P from IntervalPChannel (the exact residual of eq. (15) is 0).
[[nodiscard]] IntervalMatrix<2> IntervalLyapunovResidual(const observer::EshsmoGains& g,
                                                         const LyapunovWeights& w) noexcept;
[[nodiscard]] IntervalMatrix<2> IntervalP1Prime(const observer::EshsmoGains& g) noexcept;
[[nodiscard]] IntervalMatrix<2> IntervalP2Prime(const observer::EshsmoGains& g) noexcept;
/// A′ᵀP′₁ + P′₁A′ + P′₂ (printed P′₂) of one channel.
[[nodiscard]] IntervalMatrix<2> IntervalP2PrimeResidual(const observer::EshsmoGains& g) noexcept;
/// λ_min and λ_max of a symmetric 2×2 interval matrix: (tr ∓ √((a−d)² + 4b²))/2.
[[nodiscard]] std::array<Interval, 2> Eigenvalues2(const IntervalMatrix<2>& a) noexcept;
[[nodiscard]] IntervalMatrix<3> IntervalPi(const DofGains& g) noexcept;
[[nodiscard]] IntervalMatrix<3> IntervalPi1(const DofGains& g) noexcept;
[[nodiscard]] IntervalMatrix<3> IntervalPi2(const DofGains& g) noexcept;
[[nodiscard]] Interval IntervalGainCondition(const DofGains& g) noexcept;
[[nodiscard]] Interval IntervalPaperInequality(const DofGains& g) noexcept;
[[nodiscard]] Interval IntervalLemma4Exponent(double m) noexcept;

}  // namespace uuvsmc::verify::detail
