// Interval re-check of the verdicts (see interval.hpp for the rounding policy).
#include "interval.hpp"

#include <cmath>
#include <limits>

#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify::detail {

namespace {

using boost::numeric::sqrt;
using boost::numeric::square;

Interval I(double x) noexcept { return Point(x); }

/// The gains of one DOF as point intervals, for the formulas of verify/formulas.hpp.
formulas::ControllerGains<Interval> Scalars(const DofGains& g) noexcept {
  return {I(g.m), I(g.k1), I(g.k2), I(g.k3), I(g.k4)};
}

/// μ₁, μ₂ of eq. (31) from the point gains.
Interval IntervalMu1(const observer::EshsmoGains& g) noexcept { return formulas::Mu1(I(g.beta1), I(g.beta2)); }
Interval IntervalMu2(const observer::EshsmoGains& g) noexcept { return formulas::Mu2(I(g.beta1), I(g.beta3)); }

}  // namespace

Interval Point(double x) noexcept {
  if (!std::isfinite(x)) {
    return Interval(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }
  return Interval(x, x);
}

Tri Positive(const Interval& x) noexcept {
  if (x.lower() > 0.0) return Tri::kTrue;
  if (x.upper() <= 0.0) return Tri::kFalse;
  return Tri::kUnknown;
}

Tri WithinTolerance(const Interval& x, double tol) noexcept {
  if (x.lower() >= -tol && x.upper() <= tol) return Tri::kTrue;
  if (x.lower() > tol || x.upper() < -tol) return Tri::kFalse;
  return Tri::kUnknown;
}

Tri And(Tri a, Tri b) noexcept {
  if (a == Tri::kFalse || b == Tri::kFalse) return Tri::kFalse;
  if (a == Tri::kTrue && b == Tri::kTrue) return Tri::kTrue;
  return Tri::kUnknown;
}

std::array<Interval, 2> LeadingMinors(const IntervalMatrix<2>& a) noexcept {
  return {a[0][0], a[0][0] * a[1][1] - a[0][1] * a[1][0]};
}

std::array<Interval, 3> LeadingMinors(const IntervalMatrix<3>& a) noexcept {
  const Interval d2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  const Interval d3 = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                      a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                      a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return {a[0][0], d2, d3};
}

namespace {

template <std::size_t N>
Tri Sylvester(const std::array<Interval, N>& minors) noexcept {
  bool all_positive = true;
  for (const Interval& d : minors) {
    const Tri t = Positive(d);
    if (t == Tri::kFalse) return Tri::kFalse;  // some leading minor is certainly ≤ 0
    if (t != Tri::kTrue) all_positive = false;
  }
  return all_positive ? Tri::kTrue : Tri::kUnknown;
}

}  // namespace

Tri PositiveDefinite(const IntervalMatrix<2>& a) noexcept { return Sylvester(LeadingMinors(a)); }
Tri PositiveDefinite(const IntervalMatrix<3>& a) noexcept { return Sylvester(LeadingMinors(a)); }

Certificate Compare(bool float_verdict, Tri interval_verdict) noexcept {
  if (interval_verdict == Tri::kUnknown) return Certificate::kUndecided;
  const bool interval_true = interval_verdict == Tri::kTrue;
  return interval_true == float_verdict ? Certificate::kAgreed : Certificate::kDisagree;
}

IntervalMatrix<2> IntervalPChannel(const observer::EshsmoGains& g, const LyapunovWeights& w) noexcept {
  return formulas::PChannel(I(g.l1), I(g.l2), I(w.lambda1), I(w.lambda2));  // [Paper, Eq. (15)]
}

IntervalMatrix<2> IntervalLyapunovResidual(const observer::EshsmoGains& g, const LyapunovWeights& w) noexcept {
  const IntervalMatrix<2> p = IntervalPChannel(g, w);
  const IntervalMatrix<2> a = formulas::AbarChannel(I(g.l1), I(g.l2));  // [Paper, Eq. (14)]
  IntervalMatrix<2> r{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      Interval sum = I(0.0);
      for (int k = 0; k < 2; ++k) sum += a[k][i] * p[k][j] + p[i][k] * a[k][j];
      r[i][j] = sum;
    }
  }
  r[0][0] += I(w.lambda1);
  r[1][1] += I(w.lambda2);
  return r;
}

IntervalMatrix<2> IntervalP1Prime(const observer::EshsmoGains& g) noexcept {
  return formulas::P1Prime(IntervalMu1(g), IntervalMu2(g));  // [Paper, Eq. (32)]
}

IntervalMatrix<2> IntervalP2Prime(const observer::EshsmoGains& g) noexcept {
  return formulas::P2Prime(IntervalMu1(g), IntervalMu2(g));  // [Paper, Eq. (33)]
}

IntervalMatrix<2> IntervalP2PrimeResidual(const observer::EshsmoGains& g) noexcept {
  const IntervalMatrix<2> a = formulas::APrime(IntervalMu1(g), IntervalMu2(g));  // [Paper, Eq. (31)]
  const IntervalMatrix<2> p1 = IntervalP1Prime(g);
  const IntervalMatrix<2> p2 = IntervalP2Prime(g);
  IntervalMatrix<2> r{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      Interval sum = p2[i][j];
      for (int k = 0; k < 2; ++k) sum += a[k][i] * p1[k][j] + p1[i][k] * a[k][j];
      r[i][j] = sum;
    }
  }
  return r;
}

std::array<Interval, 2> Eigenvalues2(const IntervalMatrix<2>& a) noexcept {
  const Interval half_trace = (a[0][0] + a[1][1]) / I(2.0);
  // √(((a−d)/2)² + b²) ≥ 0 by construction, so no enclosure of a negative discriminant arises.
  const Interval radius = sqrt(square((a[0][0] - a[1][1]) / I(2.0)) + square(a[0][1]));
  return {half_trace - radius, half_trace + radius};
}

IntervalMatrix<3> IntervalPi(const DofGains& g) noexcept {
  return formulas::Pi(Scalars(g));  // [Paper, Eq. (45)]
}

IntervalMatrix<3> IntervalPi1(const DofGains& g) noexcept {
  return formulas::Pi1(Scalars(g));  // [Paper, Eq. (46)], docs/equations.md §7.4
}

IntervalMatrix<3> IntervalPi2(const DofGains& g) noexcept {
  return formulas::Pi2(Scalars(g));  // [Paper, Eq. (46)], docs/equations.md §7.4
}

Interval IntervalGainCondition(const DofGains& g) noexcept {
  return formulas::GainCondition(Scalars(g));  // docs/equations.md §7.4 (boxed)
}

Interval IntervalPaperInequality(const DofGains& g) noexcept {
  return formulas::PaperInequality(Scalars(g));  // [Paper, after Eq. (41)], as printed
}

Interval IntervalLemma4Exponent(double m) noexcept {
  return formulas::Lemma4Exponent(I(m));  // [Paper, after Eq. (53)]
}

}  // namespace uuvsmc::verify::detail
