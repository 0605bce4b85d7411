// Proof check for proofs/observer_sliding.md: the reduced system (S) from (13) on e₁ ≡ 0; the energy identity behind
// |g| ≤ 1 and the Cauchy–Schwarz bound sup|ġ| ≤ √(μ₁² + μ₂); the closed forms of g, F = ∫g, their zeros and the
// norms ‖g‖₁, ‖ġ‖₁ in the three root cases (symbolically against the ODE, numerically against adaptive quadrature,
// and the library's rigorous enclosure, verify::ComputeSlidingNorms, against the closed form at 40 digits); the
// transfer to ė₂ of §5; E5's sharp constant (§6: the identity for p₁₁ + p₂₂ − λ₂ and the form with ‖e₁‖ kept), with P
// the template of uuvsmc/verify/formulas.hpp.
#include <ginac/ginac.h>

#include <cmath>
#include <functional>
#include <string>

#include "proof_util.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/observer_bounds.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;

namespace {

/// Adaptive Simpson on [a, b] to absolute tolerance tol (double precision).
double Simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
               double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::fabs(left + right - whole) <= 15.0 * tol) return left + right + (left + right - whole) / 15.0;
  return Simpson(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         Simpson(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

double Integrate(const std::function<double(double)>& f, double a, double b, double tol) {
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return Simpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tol, 50);
}

/// ∫₀^T |h| with the integrand split at the given zeros (smooth between them).
double AbsQuadrature(const std::function<double(double)>& h, double t_end, double first_zero, double period) {
  double sum = 0.0;
  double a = 0.0;
  double b = first_zero;
  while (a < t_end) {
    sum += Integrate([&](double t) { return std::fabs(h(t)); }, a, std::min(b, t_end), 1e-14);
    a = b;
    b = period > 0.0 ? b + period : t_end;
  }
  return sum;
}

double ToDouble(const ex& e) { return ex_to<numeric>(evalf(e)).to_double(); }

}  // namespace

int main() {
  Ledger ledger;
  Digits = 40;
  const possymbol beta1("beta1"), beta2("beta2"), beta3("beta3"), mu1("mu1"), mu2("mu2"), t("t");
  const realsymbol e2("e2"), q("q"), u("u"), xdot2("xdot2");
  namespace formulas = uuvsmc::verify::formulas;

  // §1: on e₁ ≡ 0 the equivalent sign is e₂/β₁ (ė₁ = e₂ − β₁u = 0); with w = q/β₁ (ẇ = u = q̇/β₁),
  // ė₂ = −β₂u − β₃w + ẋ₂ = −μ₁e₂ − μ₂q + ẋ₂, and e₃ = −β₃w = −μ₂q.
  const ex u_eq = lsolve(e2 - beta1 * u == 0, u);
  const ex m1 = formulas::Mu1<ex>(beta1, beta2), m2 = formulas::Mu2<ex>(beta1, beta3);
  ledger.ExpectZero("sgn_eq(e1) = e2/beta1", u_eq - e2 / beta1);
  ledger.ExpectZero("(S): de2/dt = -mu1 e2 - mu2 q + xdot2 with w = q/beta1",
                    (-beta2 * u_eq - beta3 * (q / beta1) + xdot2) - (-m1 * e2 - m2 * q + xdot2));
  ledger.ExpectZero("e3 = -beta3 w = -mu2 q", -beta3 * (q / beta1) + m2 * q);

  // §4: E = e₂² + μ₂q², along (S) with ẋ₂ = 0: Ė = −2μ₁e₂²; and (μ₁e₂ + μ₂q)² ≤ (μ₁² + μ₂)E.
  const ex de2 = -mu1 * e2 - mu2 * q, dq = e2;
  ledger.ExpectZero("dE/dt = -2 mu1 e2^2", 2 * e2 * de2 + 2 * mu2 * q * dq + 2 * mu1 * e2 * e2);
  ledger.ExpectZero("(mu1^2 + mu2) E - (mu1 e2 + mu2 q)^2 = mu2 (mu1 q - e2)^2",
                    (mu1 * mu1 + mu2) * (e2 * e2 + mu2 * q * q) - pow(mu1 * e2 + mu2 * q, 2) -
                        mu2 * pow(mu1 * q - e2, 2));

  // §3: g solves g'' + μ₁g' + μ₂g = 0, g(0) = 1, g'(0) = −μ₁ (the free response of (S) from (1, 0)); F' = g, F(0) = 0.
  const possymbol a("a"), b("b"), sigma("sigma"), omega("omega");
  struct Form {
    std::string name;
    ex mu1, mu2, g, f;
  };
  const Form forms[] = {
      {"real distinct", a + b, a * b, (b * exp(-b * t) - a * exp(-a * t)) / (b - a),
       (exp(-a * t) - exp(-b * t)) / (b - a)},
      {"repeated", 2 * a, a * a, (1 - a * t) * exp(-a * t), t * exp(-a * t)},
      {"complex", 2 * sigma, sigma * sigma + omega * omega,
       exp(-sigma * t) * (cos(omega * t) - sigma / omega * sin(omega * t)), exp(-sigma * t) * sin(omega * t) / omega},
  };
  for (const Form& fm : forms) {
    const ex ode = fm.g.diff(t, 2) + fm.mu1 * fm.g.diff(t) + fm.mu2 * fm.g;
    ledger.ExpectZero(fm.name + ": g'' + mu1 g' + mu2 g = 0", ode);
    ledger.ExpectZero(fm.name + ": g(0) = 1", fm.g.subs(t == 0) - 1);
    ledger.ExpectZero(fm.name + ": g'(0) = -mu1", fm.g.diff(t).subs(t == 0) + fm.mu1);
    ledger.ExpectZero(fm.name + ": F' = g", fm.f.diff(t) - fm.g);
    ledger.ExpectZero(fm.name + ": F(0) = 0", fm.f.subs(t == 0));
  }
  // The first zero t* of g: real, e^((b−a)t*) = b/a; repeated t* = 1/a; complex, ωt* = atan(ω/σ) (cos(ωt*+φ) = 0,
  // tan φ = σ/ω): g(t*) = 0, checked through tan(ωt*) = ω/σ ⇔ cos ωt* − (σ/ω) sin ωt* = 0.
  ledger.ExpectZero("real: b e^(-b t*) = a e^(-a t*) at t* = ln(b/a)/(b-a)",
                    b / a - exp((b - a) * (log(b / a) / (b - a))));
  ledger.ExpectZero("repeated: g(1/a) = 0", forms[1].g.subs(t == 1 / a));
  const ex g_at_zero =
      forms[2].g.subs(t == atan(omega / sigma) / omega).subs(lst{sigma == numeric(1, 2), omega == numeric(7, 3)});
  ledger.ExpectClose("complex: g(atan(omega/sigma)/omega) = 0 (sigma = 1/2, omega = 7/3, 40 digits)",
                     ToDouble(g_at_zero), 0.0, 1e-30);
  // Real: ‖g‖₁ = 2F(t*) = (2/b)e^(−at*) (using b e^(−bt*) = a e^(−at*)); repeated ‖g‖₁ = 2F(1/a) = 2/(ae).
  const possymbol x("x");  // x = e^(−a t*), e^(−b t*) = (a/b) x
  ledger.ExpectZero("real: 2F(t*) = (2/b) e^(-a t*)", 2 * (x - a / b * x) / (b - a) - 2 / b * x);
  ledger.ExpectZero("repeated: 2F(1/a) = 2/(a e)", 2 * forms[1].f.subs(t == 1 / a) - 2 / (a * exp(1)));
  // Transfers of §5: s²/(s² + μ₁s + μ₂) = 1 − (μ₁s + μ₂)/(s² + μ₁s + μ₂) and L{ġ} = sG − g(0) = −(μ₁s + μ₂)/(…).
  const realsymbol s("s");
  const ex den = s * s + mu1 * s + mu2;
  ledger.ExpectZero("s^2/den = 1 - (mu1 s + mu2)/den", s * s / den - (1 - (mu1 * s + mu2) / den));
  ledger.ExpectZero("s G(s) - 1 = -(mu1 s + mu2)/den", s * (s / den) - 1 + (mu1 * s + mu2) / den);

  // Numerics: closed forms against adaptive quadrature of |g| and |ġ|, and the library's enclosure against the
  // closed form at 40 digits, for the three cases (β = (2, 20, 10), (1, 4, 4), (1, 1, 4)).
  struct Sample {
    std::string name;
    double beta1, beta2, beta3;
  };
  const Sample samples[] = {{"real distinct", 2.0, 20.0, 10.0}, {"repeated", 1.0, 4.0, 4.0}, {"complex", 1.0, 1.0, 4.0},
                            {"complex (lightly damped)", 1.0, 0.2, 9.0}};
  for (const Sample& sm : samples) {
    const numeric nm1 = numeric(sm.beta2) / numeric(sm.beta1), nm2 = numeric(sm.beta3) / numeric(sm.beta1);
    const numeric disc = nm1 * nm1 - 4 * nm2;
    ex l1_closed, tv_closed;
    double t0 = 0.0, period = 0.0, decay = 0.0;
    std::function<double(double)> g, gdot;
    if (disc > 0) {
      const ex rd = sqrt(ex(disc));
      const ex bb = (nm1 + rd) / 2, aa = (nm1 - rd) / 2;
      const ex ts = log(bb / aa) / (bb - aa);
      l1_closed = 2 / bb * exp(-aa * ts);
      tv_closed = 1 + 2 * exp(-nm1 * ts);
      const double ad = ToDouble(aa), bd = ToDouble(bb);
      g = [=](double tt) { return (bd * std::exp(-bd * tt) - ad * std::exp(-ad * tt)) / (bd - ad); };
      gdot = [=](double tt) { return (-bd * bd * std::exp(-bd * tt) + ad * ad * std::exp(-ad * tt)) / (bd - ad); };
      t0 = ToDouble(ts);
      decay = ad;
    } else if (disc == 0) {
      const ex aa = nm1 / 2;
      l1_closed = 2 / (aa * exp(1));
      tv_closed = 1 + 2 * exp(ex(-2));
      const double ad = ToDouble(aa);
      g = [=](double tt) { return (1.0 - ad * tt) * std::exp(-ad * tt); };
      gdot = [=](double tt) { return ad * (ad * tt - 2.0) * std::exp(-ad * tt); };
      t0 = 1.0 / ad;
      decay = ad;
    } else {
      const ex sg = nm1 / 2, om = sqrt(ex(-disc)) / 2;
      const ex ts = atan(om / sg) / om;
      const ex rho = exp(-sg * Pi / om);
      l1_closed = 2 / sqrt(ex(nm2)) * exp(-sg * ts) / (1 - rho);
      tv_closed = 1 + 2 * exp(-2 * sg * ts) / (1 - rho);
      const double sd = ToDouble(sg), od = ToDouble(om);
      g = [=](double tt) { return std::exp(-sd * tt) * (std::cos(od * tt) - sd / od * std::sin(od * tt)); };
      gdot = [=](double tt) {
        return std::exp(-sd * tt) * (-2.0 * sd * std::cos(od * tt) + (sd * sd / od - od) * std::sin(od * tt));
      };
      t0 = ToDouble(ts);
      period = M_PI / od;
      decay = sd;
    }
    const double t_end = 60.0 / decay;
    const double l1_quad = AbsQuadrature(g, t_end, t0, period);
    // ġ changes sign at 2t* (real, repeated) and at 2t* + kπ/ω (complex).
    const double tv_quad = AbsQuadrature(gdot, t_end, 2.0 * t0, period);
    const double l1_d = ToDouble(l1_closed), tv_d = ToDouble(tv_closed);
    // The split bound's pieces (§2): F(t*) = ∫₀^t* g against quadrature, and m = |g(2t*)| against sup over [t*, ∞)
    // on a grid.
    const double lobe_quad = Integrate(g, 0.0, t0, 1e-15);
    double tail_grid = 0.0;
    for (int k = 0; k <= 200000; ++k) tail_grid = std::max(tail_grid, std::fabs(g(t0 + (t_end - t0) * k / 200000.0)));
    ledger.ExpectClose(sm.name + ": ||g||_1 closed form vs quadrature", l1_d, l1_quad, 1e-9);
    ledger.ExpectClose(sm.name + ": ||g'||_1 closed form vs quadrature", tv_d, tv_quad, 1e-6);
    uuvsmc::observer::EshsmoGains gains;
    gains.beta1 = sm.beta1;
    gains.beta2 = sm.beta2;
    gains.beta3 = sm.beta3;
    const uuvsmc::verify::SlidingNorms n = uuvsmc::verify::ComputeSlidingNorms(gains);
    ledger.ExpectClose(sm.name + ": F(t*) enclosure vs quadrature", 0.5 * (n.lobe_lo + n.lobe_hi), lobe_quad, 1e-10);
    ledger.ExpectClose(sm.name + ": sup_{t>=t*}|g| enclosure vs grid (grid below it)",
                       n.tail_hi >= tail_grid ? 1.0 : 0.0, 1.0, 0.0);
    ledger.ExpectClose(sm.name + ": sup_{t>=t*}|g| enclosure vs grid", 0.5 * (n.tail_lo + n.tail_hi), tail_grid, 1e-6);
    const numeric l1_n = ex_to<numeric>(evalf(l1_closed)), tv_n = ex_to<numeric>(evalf(tv_closed));
    const bool l1_in = n.enclosed && numeric(n.l1_lo) <= l1_n && l1_n <= numeric(n.l1_hi);
    const bool tv_in = n.enclosed && numeric(n.tv_lo) <= tv_n && tv_n <= numeric(n.tv_hi);
    ledger.ExpectClose(sm.name + ": library enclosure of ||g||_1 contains the 40-digit closed form (1 = yes)",
                       l1_in ? 1.0 : 0.0, 1.0, 0.0);
    ledger.ExpectClose(sm.name + ": library enclosure of ||g'||_1 contains the 40-digit closed form (1 = yes)",
                       tv_in ? 1.0 : 0.0, 1.0, 0.0);
    ledger.ExpectClose(sm.name + ": enclosure width of ||g||_1 below 1e-13 relative (1 = yes)",
                       (n.l1_hi - n.l1_lo) <= 1e-13 * n.l1_hi ? 1.0 : 0.0, 1.0, 0.0);
  }

  // §6: P of (15) (the library's template), p₁₁ + p₂₂ − λ₂ as a sum of positive terms, and 2(p₁₁e₁ + p₁₂e₂)(L e₁)
  // = 2Lp₁₁e₁² − Lλ₂e₁e₂ (the Lipschitz term with ‖e₁‖ kept).
  const possymbol l1("l1"), l2("l2"), lam1("lambda1"), lam2("lambda2"), lk("L");
  const realsymbol e1("e1");
  const matrix p = uuvsmc_proofs::ToGinac(formulas::PChannel<ex>(l1, l2, lam1, lam2));
  ledger.ExpectZero("p11 + p22 - lambda2 = (lam1 + lam2)/(2 l1) + lam1/(2 l1 l2) + lam2 (l1 - l2)^2/(2 l1 l2)",
                    p(0, 0) + p(1, 1) - lam2 -
                        ((lam1 + lam2) / (2 * l1) + lam1 / (2 * l1 * l2) + lam2 * pow(l1 - l2, 2) / (2 * l1 * l2)));
  ledger.ExpectZero("|p12| = lambda2/2", p(0, 1) + lam2 / 2);
  ledger.ExpectZero("2 (p11 e1 + p12 e2) L e1 = 2 L p11 e1^2 - L lambda2 e1 e2",
                    2 * (p(0, 0) * e1 + p(0, 1) * e2) * lk * e1 - (2 * lk * p(0, 0) * e1 * e1 - lk * lam2 * e1 * e2));
  // The example: l₁ = 10, l₂ = 1, L = 6.0946, λ₂ = 1; the form [λ₁ − 2Lp₁₁, −L/2; −L/2, 1] ≻ 0 iff
  // λ₁ − 2Lp₁₁ > L²/4, i.e. λ₁(1 − L/10) > L²/4 + L/10: λ₁ > 25.3… .
  const ex margin =
      (lam1 - 2 * lk * p(0, 0) - lk * lk / 4).subs(lst{l1 == 10, l2 == 1, lam2 == 1, lk == numeric(60946, 10000)});
  const double threshold = ToDouble(lsolve(margin == 0, lam1));
  ledger.ExpectClose("threshold on lambda1 for the paper's l1, l2 and L_k = 6.0946", threshold, 25.3, 2e-3);
  return ledger.ExitCode();
}
