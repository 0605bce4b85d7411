// Exact verdicts of the rational checks (exact_checks.hpp): the formula templates of verify/formulas.hpp for
// exact::Rational, evaluated on the exact dyadic values of the gains.
#include "exact_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify::detail {

namespace {

using exact::Rational;

bool AllFinite(std::initializer_list<double> xs) {
  return std::all_of(xs.begin(), xs.end(), [](double x) { return std::isfinite(x); });
}

Rational Q(double x) { return exact::FromDouble(x); }

Rational Abs(const Rational& x) { return x < 0 ? Rational(-x) : x; }

/// (lhs − rhs)/(|lhs| + |rhs|) in exact arithmetic, rounded once (0 when both are 0): in [−1, 1], unchanged when
/// both sides are multiplied by the same positive factor (a change of units).
double Relative(const Rational& lhs, const Rational& rhs) {
  const Rational scale = Abs(lhs) + Abs(rhs);
  if (scale == 0) return 0.0;
  return exact::ToDouble(Rational((lhs - rhs) / scale));
}

ExactVerdict Inequality(const Rational& lhs, const Rational& rhs) {
  return {true, lhs > rhs, Relative(lhs, rhs)};
}

template <std::size_t N>
ExactVerdict Pd(const formulas::SquareArray<Rational, N>& a) {
  return {true, exact::DecidePositiveDefinite(a).positive_definite,
          std::numeric_limits<double>::quiet_NaN()};  // the margin is exact::ScaledMinEigenvalue (caller)
}

template <std::size_t N>
Rational MaxAbs(const formulas::SquareArray<Rational, N>& a) {
  Rational m(0);
  for (const auto& row : a) {
    for (const Rational& x : row) m = std::max(m, Abs(x));
  }
  return m;
}

/// An identity R = 0: holds iff every entry is exactly 0; margin −max|R|/scale (0 when it holds).
template <std::size_t N>
ExactVerdict Identity(const formulas::SquareArray<Rational, N>& r, const Rational& scale) {
  const Rational worst = MaxAbs(r);
  const double margin = worst == 0 ? 0.0 : (scale > 0 ? -exact::ToDouble(Rational(worst / scale)) : -1.0);
  return {true, worst == 0, margin};
}

template <std::size_t N>
formulas::SquareArray<Rational, N> Transpose(const formulas::SquareArray<Rational, N>& a) {
  formulas::SquareArray<Rational, N> t;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) t[i][j] = a[j][i];
  }
  return t;
}

template <std::size_t N>
formulas::SquareArray<Rational, N> Multiply(const formulas::SquareArray<Rational, N>& a,
                                            const formulas::SquareArray<Rational, N>& b) {
  formulas::SquareArray<Rational, N> c;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) {
      Rational s(0);
      for (std::size_t k = 0; k < N; ++k) s += a[i][k] * b[k][j];
      c[i][j] = s;
    }
  }
  return c;
}

/// AᵀP + PA + Q.
formulas::Array2<Rational> LyapunovResidual(const formulas::Array2<Rational>& a, const formulas::Array2<Rational>& p,
                                            const formulas::Array2<Rational>& q) {
  const formulas::Array2<Rational> atp = Multiply(Transpose(a), p), pa = Multiply(p, a);
  formulas::Array2<Rational> r;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) r[i][j] = atp[i][j] + pa[i][j] + q[i][j];
  }
  return r;
}

}  // namespace

ExactControllerDof ExactController(const DofGains& g) {
  ExactControllerDof out;
  if (!AllFinite({g.m, g.k1, g.k2, g.k3, g.k4, g.c})) return out;  // every verdict not defined
  const formulas::ControllerGains<Rational> q{Q(g.m), Q(g.k1), Q(g.k2), Q(g.k3), Q(g.k4)};
  {
    const Rational mn = std::min({Q(g.c), q.k1, q.k2, q.k3, q.k4});
    out.gains_positive = {true, mn > 0, std::numeric_limits<double>::quiet_NaN()};
  }
  // Π and the condition divide by m − 1, Π₁ and Π₂ by m.
  if (q.m != 1) {
    out.pi_pd = Pd(formulas::Pi(q));
    const formulas::GainConditionSides<Rational> s = formulas::GainConditionTerms(q);
    out.gain_condition = Inequality(s.lhs, s.rhs);
    const Rational printed = formulas::PaperInequality(q);
    const Rational lhs = q.m * q.m * q.k3 * q.k4 * q.k2 * q.k2;
    out.paper_inequality = Inequality(lhs, Rational(lhs - printed));
  }
  if (q.m != 0) {
    out.pi1_pd = Pd(formulas::Pi1(q));
    out.pi2_pd = Pd(formulas::Pi2(q));
  }
  return out;
}

ExactVerdict ExactMGreaterThan2(double m) {
  if (!std::isfinite(m)) return {};
  return {true, Q(m) > 2, m - 2.0};
}

ExactVerdict ExactExponentRange(double m, int lo_num, int lo_den, int hi_num, int hi_den) {
  if (!std::isfinite(m) || Q(m) == 1) return {};
  const Rational a3 = formulas::Lemma4Exponent(Q(m));
  const Rational lo(lo_num, lo_den), hi(hi_num, hi_den);
  const double a = exact::ToDouble(a3);
  return {true, a3 > lo && a3 < hi, std::min(a - exact::ToDouble(lo), exact::ToDouble(hi) - a)};
}

ExactObserver ExactObserverChecks(const observer::EshsmoGains& g, const LyapunovWeights& w, double lipschitz,
                                  double e2_bound_assumed, double xdot2_bound) {
  ExactObserver out;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (AllFinite({g.l1, g.l2})) {
    out.hurwitz = {true, Q(g.l1) > 0 && Q(g.l2) > 0, kNaN};
  }
  if (AllFinite({w.lambda1, w.lambda2})) {
    out.lambda_pd = {true, std::min(Q(w.lambda1), Q(w.lambda2)) > 0, kNaN};
  }
  if (AllFinite({g.l1, g.l2, w.lambda1, w.lambda2}) && Q(g.l1) != 0 && Q(g.l2) != 0) {
    const Rational l1 = Q(g.l1), l2 = Q(g.l2), lam1 = Q(w.lambda1), lam2 = Q(w.lambda2);
    const formulas::Array2<Rational> p = formulas::PChannel(l1, l2, lam1, lam2);
    const formulas::Array2<Rational> lam{{{lam1, Rational(0)}, {Rational(0), lam2}}};
    out.p_lyapunov = Identity(LyapunovResidual(formulas::AbarChannel(l1, l2), p, lam), MaxAbs(lam));
    out.p_pd = Pd(p);
  }
  if (AllFinite({g.l1, lipschitz})) out.b1_pos = Inequality(Q(g.l1), Q(lipschitz));
  if (AllFinite({g.beta1, e2_bound_assumed})) out.c1_assumed = Inequality(Q(g.beta1), Q(e2_bound_assumed));
  if (AllFinite({g.beta1, g.beta2, g.beta3}) && Q(g.beta1) != 0) {
    const Rational b1 = Q(g.beta1);
    const Rational mu1 = formulas::Mu1(b1, Q(g.beta2)), mu2 = formulas::Mu2(b1, Q(g.beta3));
    const formulas::Array2<Rational> p1 = formulas::P1Prime(mu1, mu2), p2 = formulas::P2Prime(mu1, mu2);
    out.p1prime_pd = Pd(p1);
    out.p2prime_pd = Pd(p2);
    out.p2prime_identity = Identity(LyapunovResidual(formulas::APrime(mu1, mu2), p1, p2), MaxAbs(p2));
    const Rational printed = formulas::MPrimePrinted(mu1, mu2)[0], derived = formulas::MPrimeDerived(mu1, mu2)[0];
    const Rational scale = Abs(printed) + Abs(derived);
    const Rational diff = Abs(Rational(printed - derived));
    out.mprime_printed = {true, diff == 0, diff == 0 ? 0.0 : -exact::ToDouble(Rational(diff / scale))};
  }
  out.c2_pos = ExactPositive(xdot2_bound);
  return out;
}

ExactVerdict ExactPositive(double x) {
  if (!std::isfinite(x)) return {};
  return {true, Q(x) > 0, x};
}

}  // namespace uuvsmc::verify::detail
