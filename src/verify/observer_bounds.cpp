// Rigorous enclosures of the norms of g and Y under the observer (include/uuvsmc/verify/observer_bounds.hpp,
// proofs/observer_sliding.md).
#include "uuvsmc/verify/observer_bounds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "interval.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/verify/exact.hpp"

namespace uuvsmc::verify {
namespace {

using detail::Interval;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------------------------
// Rigorous elementary functions on intervals (the rounding policy of src/verify/interval.hpp).

double Down(double x, int ulps) noexcept {
  for (int k = 0; k < ulps; ++k) x = std::nextafter(x, -kInf);
  return x;
}
double Up(double x, int ulps) noexcept {
  for (int k = 0; k < ulps; ++k) x = std::nextafter(x, kInf);
  return x;
}

/// The one trusted non-exact step: libm's exp, widened by 2 ulp outward (glibc documents < 1 ulp for exp).
double ExpDown(double x) noexcept { return std::max(0.0, Down(std::exp(x), 2)); }
double ExpUp(double x) noexcept { return Up(std::exp(x), 2); }

Interval Exp(const Interval& x) noexcept { return {ExpDown(x.lower()), ExpUp(x.upper())}; }

/// ln x for x > 0: a libm candidate, moved outward until the trusted exp confirms it (e^lo ≤ x_lo, e^hi ≥ x_hi).
Interval Log(const Interval& x) noexcept {
  if (!(x.lower() > 0.0) || !std::isfinite(x.upper())) return {-kInf, kInf};
  double lo = std::log(x.lower());
  for (int k = 0; k < 64 && ExpUp(lo) > x.lower(); ++k) lo = std::nextafter(lo, -kInf);
  double hi = std::log(x.upper());
  for (int k = 0; k < 64 && ExpDown(hi) < x.upper(); ++k) hi = std::nextafter(hi, kInf);
  return {lo, hi};
}

/// π between the double below it (std::numbers::pi = 3.141592653589793116 < π) and the next one.
Interval Pi() noexcept { return {std::numbers::pi, std::nextafter(std::numbers::pi, 4.0)}; }

/// atan on [0, 1] at a point: three halvings atan(x) = 2 atan(x/(1 + √(1 + x²))) bring x below tan(π/16) < 0.2,
/// then the alternating series Σ (−1)ᵏx^(2k+1)/(2k+1) with its first omitted term as the remainder bound.
Interval AtanUnit(double v) noexcept {
  Interval x(v, v);
  for (int k = 0; k < 3; ++k) x = x / (1.0 + boost::numeric::sqrt(1.0 + boost::numeric::square(x)));
  const Interval x2 = boost::numeric::square(x);
  Interval sum(0.0, 0.0);
  Interval power = x;  // x^(2k+1)
  constexpr int kTerms = 14;
  for (int k = 0; k < kTerms; ++k) {
    const Interval term = power / static_cast<double>(2 * k + 1);
    sum = (k % 2 == 0) ? sum + term : sum - term;
    power = power * x2;
  }
  const double rest = (power / static_cast<double>(2 * kTerms + 1)).upper();  // ≥ |remainder|
  sum = Interval(Down(sum.lower() - rest, 1), Up(sum.upper() + rest, 1));
  return 8.0 * sum;
}

/// atan of a positive interval (monotone: the hull of the enclosures of its end points).
Interval Atan(const Interval& x) noexcept {
  const auto point = [](double v) -> Interval {
    if (v <= 1.0) return AtanUnit(v);
    const Interval inv = Interval(1.0, 1.0) / Interval(v, v);  // atan(v) = π/2 − atan(1/v)
    return Pi() / 2.0 - Interval(AtanUnit(inv.lower()).lower(), AtanUnit(inv.upper()).upper());
  };
  return {point(x.lower()).lower(), point(x.upper()).upper()};
}

/// cos and sin on [0, 1.5] at a point: Σ (−1)ᵏx^(2k)/(2k)! and Σ (−1)ᵏx^(2k+1)/(2k+1)!, alternating with
/// decreasing terms from k = 1 on (x² < 6), each with its first omitted term as the remainder bound.
Interval Cos(double v) noexcept {
  const Interval x(v, v);
  const Interval x2 = boost::numeric::square(x);
  Interval sum(0.0, 0.0);
  Interval term(1.0, 1.0);
  constexpr int kTerms = 16;
  for (int k = 0; k < kTerms; ++k) {
    sum = (k % 2 == 0) ? sum + term : sum - term;
    term = term * x2 / static_cast<double>((2 * k + 1) * (2 * k + 2));
  }
  const double rest = term.upper();
  return {Down(sum.lower() - rest, 1), Up(sum.upper() + rest, 1)};
}

Interval Sin(double v) noexcept {
  const Interval x(v, v);
  const Interval x2 = boost::numeric::square(x);
  Interval sum(0.0, 0.0);
  Interval term = x;
  constexpr int kTerms = 16;
  for (int k = 0; k < kTerms; ++k) {
    sum = (k % 2 == 0) ? sum + term : sum - term;
    term = term * x2 / static_cast<double>((2 * k + 2) * (2 * k + 3));
  }
  const double rest = term.upper();
  return {Down(sum.lower() - rest, 1), Up(sum.upper() + rest, 1)};
}

bool Finite(const Interval& x) noexcept { return std::isfinite(x.lower()) && std::isfinite(x.upper()); }

// ---------------------------------------------------------------------------------------------------------------

struct ExactMu {
  exact::Rational mu1, mu2, disc;
};

ExactMu ExactMus(const observer::EshsmoGains& g) {
  const exact::Rational b1 = exact::FromDouble(g.beta1);
  const exact::Rational mu1 = exact::FromDouble(g.beta2) / b1;
  const exact::Rational mu2 = exact::FromDouble(g.beta3) / b1;
  return {mu1, mu2, mu1 * mu1 - 4 * mu2};
}

/// The interval norms, kept as intervals for the callers in this file.
struct NormIntervals {
  SlidingNorms report;
  Interval l1{0.0, kInf};
  Interval tv{0.0, kInf};
  Interval dot_peak{0.0, kInf};
};

NormIntervals Norms(const observer::EshsmoGains& g) {
  NormIntervals out;
  SlidingNorms& r = out.report;
  const ExactMu ex = ExactMus(g);
  r.mu1 = exact::ToString(ex.mu1);
  r.mu2 = exact::ToString(ex.mu2);
  r.discriminant = exact::ToString(ex.disc);
  r.root_case = ex.disc > 0 ? RootCase::kRealDistinct : (ex.disc == 0 ? RootCase::kRepeated : RootCase::kComplex);

  const Interval b1 = detail::Point(g.beta1);
  const Interval mu1 = detail::Point(g.beta2) / b1;
  const Interval mu2 = detail::Point(g.beta3) / b1;
  // (μ₁² − 4μ₂) = (β₂² − 4β₁β₃)/β₁², one rounding chain from the gains.
  const Interval disc = (boost::numeric::square(detail::Point(g.beta2)) -
                         4.0 * detail::Point(g.beta1) * detail::Point(g.beta3)) /
                        boost::numeric::square(b1);
  Interval l1(0.0, kInf);
  Interval tv(0.0, kInf);
  Interval t_star(0.0, kInf);
  Interval lobe(0.0, kInf);
  Interval tail(0.0, kInf);
  double decay = 0.0;
  switch (r.root_case) {
    case RootCase::kRealDistinct: {
      if (disc.lower() <= 0.0) break;  // too close to a repeated root for this enclosure
      const Interval root_d = boost::numeric::sqrt(disc);
      const Interval b = (mu1 + root_d) / 2.0;
      const Interval a = mu2 / b;  // = (μ₁ − √D)/2 without the cancellation
      t_star = Log(b / a) / root_d;
      l1 = 2.0 / b * Exp(-(a * t_star));
      tv = 1.0 + 2.0 * Exp(-(mu1 * t_star));
      lobe = Exp(-(a * t_star)) / b;
      tail = Exp(-(mu1 * t_star));
      decay = a.lower();
      break;
    }
    case RootCase::kRepeated: {
      const Interval a = mu1 / 2.0;
      t_star = 1.0 / a;
      l1 = 2.0 / a * Exp(Interval(-1.0, -1.0));
      tv = 1.0 + 2.0 * Exp(Interval(-2.0, -2.0));
      lobe = Exp(Interval(-1.0, -1.0)) / a;
      tail = Exp(Interval(-2.0, -2.0));
      decay = a.lower();
      break;
    }
    case RootCase::kComplex: {
      if (disc.upper() >= 0.0) break;
      const Interval sigma = mu1 / 2.0;
      const Interval omega = boost::numeric::sqrt(-disc) / 2.0;
      t_star = Atan(omega / sigma) / omega;  // first zero of g: ωt* = π/2 − atan(σ/ω)
      const Interval rho = Exp(-(sigma * Pi() / omega));
      if (!(rho.upper() < 1.0)) break;
      l1 = 2.0 / boost::numeric::sqrt(mu2) * Exp(-(sigma * t_star)) / (1.0 - rho);
      tv = 1.0 + 2.0 * Exp(-(2.0 * sigma * t_star)) / (1.0 - rho);
      lobe = Exp(-(sigma * t_star)) / boost::numeric::sqrt(mu2);  // F(t*) = e^(−σt*) sin(ωt*)/ω, sin(ωt*) = ω/√μ₂
      tail = Exp(-(2.0 * sigma * t_star));
      decay = sigma.lower();
      break;
    }
  }
  out.dot_peak = boost::numeric::sqrt(boost::numeric::square(mu1) + mu2);
  r.dot_peak_hi = out.dot_peak.upper();
  r.enclosed = Finite(l1) && Finite(tv) && Finite(lobe) && Finite(tail) && l1.lower() > 0.0 && decay > 0.0;
  if (r.enclosed) {
    out.l1 = l1;
    out.tv = tv;
    r.l1_lo = l1.lower();
    r.l1_hi = l1.upper();
    r.tv_lo = tv.lower();
    r.tv_hi = tv.upper();
    r.lobe_lo = lobe.lower();
    r.lobe_hi = lobe.upper();
    r.tail_lo = tail.lower();
    r.tail_hi = std::min(1.0, tail.upper());
    r.first_zero = 0.5 * (t_star.lower() + t_star.upper());
    r.decay_rate = decay;
  } else {
    r.l1_lo = 0.0;
    r.l1_hi = kInf;
    r.tv_lo = 0.0;
    r.tv_hi = kInf;
    r.lobe_hi = kInf;
    r.tail_hi = 1.0;
  }
  return out;
}

}  // namespace

void ValidateObserverAssumptions(const CertifyAssumptions& a) {
  for (int i = 0; i < 12; ++i) {
    if (!(std::isfinite(a.xdot2_bound[i]) && a.xdot2_bound[i] >= 0.0)) {
      throw InputError(fmt::format("assumptions.xdot2_bound[{}]", i), FormatValue(a.xdot2_bound[i]),
                       "a finite rate bound >= 0");
    }
    if (!(std::isfinite(a.e2_initial[i]) && a.e2_initial[i] >= 0.0)) {
      throw InputError(fmt::format("assumptions.e2_initial[{}]", i), FormatValue(a.e2_initial[i]),
                       "a finite bound >= 0");
    }
  }
}

SlidingNorms ComputeSlidingNorms(const observer::EshsmoGains& gains) { return Norms(gains).report; }

std::array<double, 2> PeakBoundEnclosure(double e2_0, double delta, const SlidingNorms& norms) noexcept {
  if (delta == 0.0) return {e2_0, e2_0};  // no input: the bound is e2_0 exactly
  if (!norms.enclosed) return {0.0, kInf};
  const Interval x = detail::Point(e2_0) + detail::Point(delta) * Interval(norms.l1_lo, norms.l1_hi);
  return {x.lower(), x.upper()};
}

std::array<double, 2> SplitPeakBoundEnclosure(double e2_0, double delta, const SlidingNorms& norms) noexcept {
  if (delta == 0.0) return {e2_0, e2_0};
  if (!norms.enclosed) return {0.0, kInf};
  const Interval e0 = detail::Point(e2_0);
  const Interval d = detail::Point(delta);
  const Interval first = e0 + d * Interval(norms.lobe_lo, norms.lobe_hi);
  const Interval second = e0 * Interval(norms.tail_lo, norms.tail_hi) + d * Interval(norms.l1_lo, norms.l1_hi);
  return {std::max(first.lower(), second.lower()), std::max(first.upper(), second.upper())};
}

std::array<double, 2> UltimateBoundEnclosure(double delta, const SlidingNorms& norms) noexcept {
  if (delta == 0.0) return {0.0, 0.0};
  if (!norms.enclosed) return {0.0, kInf};
  const Interval x = detail::Point(delta) * Interval(norms.l1_lo, norms.l1_hi);
  return {x.lower(), x.upper()};
}

double B1NormSharp(double p12, double p22, double beta1, double beta2, double beta3, double sgn_integral_bound,
                   int channels) noexcept {
  double best = 0.0;
  for (const double sigma : {1.0, -1.0}) {
    const double y = beta2 + sigma * beta3 * sgn_integral_bound;
    best = std::max(best, std::hypot(-2.0 * p12 * y, -2.0 * p12 * beta1 - 2.0 * p22 * y));
  }
  return std::sqrt(static_cast<double>(channels)) * best;
}

void GammaDotOptions::Validate() const {
  if (!(std::isfinite(pitch_bound) && pitch_bound >= 0.0 && pitch_bound <= 1.5)) {
    throw InputError("gamma_dot.pitch_bound", FormatValue(pitch_bound), "a pitch bound in [0, 1.5] rad");
  }
}

Vector6 GammaDotBound(const observer::EshsmoGains& gains, const CertifyAssumptions& assumptions, const Matrix6& c_s,
                      const GammaDotOptions& options) {
  gains.Validate();
  options.Validate();
  ValidateObserverAssumptions(assumptions);
  if (!(std::isfinite(assumptions.angular_rate_bound) && assumptions.angular_rate_bound >= 0.0)) {
    throw InputError("assumptions.angular_rate_bound", FormatValue(assumptions.angular_rate_bound),
                     "a finite angular-rate bound >= 0 (rad/s)");
  }
  Vector6 out = Vector6::Constant(kInf);
  const NormIntervals norms = Norms(gains);
  if (!norms.report.enclosed || !c_s.allFinite()) return out;
  // Per channel: E = sup|e₂| and D = sup|ė₂| on the sliding set.
  std::array<Interval, 12> e{};
  std::array<Interval, 12> d{};
  for (int j = 0; j < 12; ++j) {
    const Interval e0 = detail::Point(assumptions.e2_initial[j]);
    const Interval delta = detail::Point(assumptions.xdot2_bound[j]);
    const std::array<double, 2> peak =
        SplitPeakBoundEnclosure(assumptions.e2_initial[j], assumptions.xdot2_bound[j], norms.report);
    e[j] = Interval(peak[0], peak[1]);
    if (!(peak[1] < gains.beta1)) return out;  // sliding not established: no bound
    d[j] = norms.dot_peak * e0 + delta * (1.0 + norms.tv);
  }
  const auto norm2 = [&](const std::array<Interval, 12>& v, int from, int count) {
    Interval s(0.0, 0.0);
    for (int k = from; k < from + count; ++k) s = s + boost::numeric::square(v[k]);
    return boost::numeric::sqrt(s);
  };
  const Interval omega = detail::Point(assumptions.angular_rate_bound);
  const Interval c = Cos(options.pitch_bound);  // cos θ_max > 0 for θ_max ≤ 1.5
  const Interval sec = 1.0 / c;
  const Interval tan = Sin(options.pitch_bound) / c;
  const Interval phi_dot = omega * sec;  // |φ̇| = |p + tθ(sφ q + cφ r)| ≤ √(1 + t²)‖ω‖
  const Interval theta_dot = omega;      // |θ̇| = |cφ q − sφ r| ≤ ‖ω‖
  const Interval e_lin = norm2(e, 6, 3);
  const Interval d_lin = norm2(d, 6, 3);
  const Interval e_yz = norm2(e, 10, 2);  // (e_τ,q, e_τ,r)
  const Interval d_yz = norm2(d, 10, 2);
  std::array<Interval, 6> jdot_e{};  // bound on |(J̇ e_τ)ᵢ|
  std::array<Interval, 6> j_d{};     // bound on |(J ė_τ)ᵢ|
  for (int i = 0; i < 3; ++i) {
    jdot_e[i] = omega * e_lin;  // (R S(ω) e)ᵢ = Rᵢ·(ω × e)
    j_d[i] = d_lin;
  }
  jdot_e[3] = (boost::numeric::square(sec) * theta_dot + tan * phi_dot) * e_yz;
  j_d[3] = d[9] + tan * d_yz;
  jdot_e[4] = phi_dot * e_yz;
  j_d[4] = d_yz;
  jdot_e[5] = (sec * phi_dot + tan * sec * theta_dot) * e_yz;
  j_d[5] = sec * d_yz;
  for (int i = 0; i < kDof; ++i) {
    Interval cs(0.0, 0.0);
    for (int j = 0; j < kDof; ++j) cs = cs + detail::Point(std::fabs(c_s(i, j))) * d[j];
    out[i] = (jdot_e[i] + j_d[i] + cs).upper();
  }
  return out;
}

}  // namespace uuvsmc::verify
