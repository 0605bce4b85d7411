// Interval re-check of the verdicts (see interval.hpp for the rounding policy).
#include "interval.hpp"

#include <cmath>
#include <limits>

namespace uuvsmc::verify::detail {

namespace {

using boost::numeric::sqrt;
using boost::numeric::square;

Interval I(double x) noexcept { return Point(x); }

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
  const Interval l1 = I(g.l1), l2 = I(g.l2), lam1 = I(w.lambda1), lam2 = I(w.lambda2);
  const Interval two = I(2.0);
  // [Paper, Eq. (15)]
  const Interval p11 = lam1 / (two * l1) + l2 * lam2 / (two * l1);
  const Interval p12 = -lam2 / two;
  const Interval p22 = lam1 / (two * l1 * l2) + lam2 / (two * l1) + l1 * lam2 / (two * l2);
  return {{{p11, p12}, {p12, p22}}};
}

IntervalMatrix<2> IntervalLyapunovResidual(const observer::EshsmoGains& g, const LyapunovWeights& w) noexcept {
  const IntervalMatrix<2> p = IntervalPChannel(g, w);
  // Ā = [−l₁ 1; −l₂ 0]  [Paper, Eq. (14)]
  const IntervalMatrix<2> a{{{-I(g.l1), I(1.0)}, {-I(g.l2), I(0.0)}}};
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
  const Interval mu1 = I(g.beta2) / I(g.beta1), mu2 = I(g.beta3) / I(g.beta1);
  // [Paper, Eq. (32)]
  const Interval p11 = square(mu1) / I(2.0) + mu2;
  const Interval p12 = -mu1 / I(2.0);
  return {{{p11, p12}, {p12, I(1.0)}}};
}

IntervalMatrix<2> IntervalP2Prime(const observer::EshsmoGains& g) noexcept {
  const Interval mu1 = I(g.beta2) / I(g.beta1), mu2 = I(g.beta3) / I(g.beta1);
  // [Paper, Eq. (33)]
  const Interval p11 = mu1 * mu2 + mu1 * square(mu1);
  const Interval p12 = -square(mu1);
  return {{{p11, p12}, {p12, mu1}}};
}

IntervalMatrix<2> IntervalP2PrimeResidual(const observer::EshsmoGains& g) noexcept {
  const Interval mu1 = I(g.beta2) / I(g.beta1), mu2 = I(g.beta3) / I(g.beta1);
  const IntervalMatrix<2> a{{{-mu1, I(1.0)}, {-mu2, I(0.0)}}};  // A′ of (31)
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
  const Interval m = I(g.m), k1 = I(g.k1), k2 = I(g.k2), k3 = I(g.k3), k4 = I(g.k4), half = I(0.5);
  // [Paper, Eq. (45)]
  const Interval a11 = half * (I(2.0) * m / (m - I(1.0)) * k3 + square(k1));
  const Interval a12 = half * k1 * k2;
  const Interval a13 = -half * k1;
  const Interval a22 = half * (I(2.0) * k4 + square(k2));
  const Interval a23 = -half * k2;
  const Interval a33 = I(1.0);
  return {{{a11, a12, a13}, {a12, a22, a23}, {a13, a23, a33}}};
}

IntervalMatrix<3> IntervalPi1(const DofGains& g) noexcept {
  const Interval m = I(g.m), k1 = I(g.k1), k2 = I(g.k2), k3 = I(g.k3), k4 = I(g.k4), one = I(1.0);
  // [Paper, Eq. (46)], docs/equations.md §7.4
  const Interval a11 = k1 * (m * k3 + (m - one) * square(k1)) / m;
  const Interval a13 = -(m - one) * square(k1) / m;
  const Interval a22 = k1 * ((I(3.0) * m - one) * square(k2) + m * k4) / m;
  const Interval a23 = -(I(2.0) * m - one) * k1 * k2 / m;
  const Interval a33 = (m - one) * k1 / m;
  const Interval zero = I(0.0);
  return {{{a11, zero, a13}, {zero, a22, a23}, {a13, a23, a33}}};
}

IntervalMatrix<3> IntervalPi2(const DofGains& g) noexcept {
  const Interval m = I(g.m), k1 = I(g.k1), k2 = I(g.k2), k3 = I(g.k3), k4 = I(g.k4);
  // [Paper, Eq. (46)], docs/equations.md §7.4
  const Interval a11 = k2 * (k3 + (I(3.0) * m - I(2.0)) / m * square(k1));
  const Interval a22 = k2 * (square(k2) + k4);
  const Interval a23 = -square(k2);
  const Interval zero = I(0.0);
  return {{{a11, zero, zero}, {zero, a22, a23}, {zero, a23, k2}}};
}

Interval IntervalGainCondition(const DofGains& g) noexcept {
  const Interval m = I(g.m), k1 = I(g.k1), k2 = I(g.k2), k3 = I(g.k3), k4 = I(g.k4), one = I(1.0);
  // docs/equations.md §7.4 (boxed)
  return square(m) * k3 * k4 -
         square(k2) * (m * square(m) / (m - one) * k3 + square(I(2.0) * m - one) * square(k1));
}

Interval IntervalPaperInequality(const DofGains& g) noexcept {
  const Interval m = I(g.m), k1 = I(g.k1), k2 = I(g.k2), k3 = I(g.k3), k4 = I(g.k4), one = I(1.0);
  // [Paper, after Eq. (41)], as printed
  return -(m * square(m) * k3 / (m - one) + (I(4.0) * square(m) - I(4.0) * m + one) * square(k1)) +
         square(m) * k3 * k4 * square(k2);
}

Interval IntervalLemma4Exponent(double m_value) noexcept {
  const Interval m = I(m_value);
  return (I(2.0) * m - I(3.0)) / (I(2.0) * m - I(2.0));  // [Paper, after Eq. (53)]
}

}  // namespace uuvsmc::verify::detail
