// Proof check for proofs/time_bounds.md: the comparison ODEs of Lemmas 2–4, their closed-form solutions, and the
// hitting times that the convergence-time bounds T₀…T₃ are (corrected forms of docs/equations.md §7.2 and §7.6). T₃'s
// Lemma 4 time, its printed form, the exponent 1 − a₃ and V(0) = ξᵀΠξ are the templates of uuvsmc/verify/formulas.hpp
// at symbolic arguments (the expressions verify evaluates and tune differentiates). Also checks
// uuvsmc::verify::Lemma2Time, Lemma3Time and Lemma4Time against these formulas at sample arguments.
#include <ginac/ginac.h>

#include "proof_util.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/formulas.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;
using uuvsmc_proofs::SplitExponent;
using uuvsmc_proofs::AsDouble;

int main() {
  Ledger ledger;
  const possymbol b("b"), c("c"), kappa("kappa"), w0("W0"), t("t"), w("W");

  // ---- Lemma 2, a = ½: V̇ = −bV + cV^½. With W = V^½ > 0 (V = W²): V̇ = 2WẆ, so Ẇ = −(b/2)W + c/2.
  ledger.ExpectZero("Lemma 2: 2W(-(b/2)W + c/2) = -bW^2 + cW", 2 * w * (-b / 2 * w + c / 2) - (-b * w * w + c * w));
  const ex wt = c / b + (w0 - c / b) * exp(-b * t / 2);
  ledger.ExpectZero("Lemma 2: W(t) = c/b + (W0 - c/b)e^(-bt/2) solves dW/dt = -(b/2)W + c/2",
                    wt.diff(t) - (-b / 2 * wt + c / 2));
  ledger.ExpectZero("Lemma 2: W(0) = W0", wt.subs(t == 0) - w0);
  // T = (2/b) ln[(bW₀ − c)/(bc/κ − c)] means e^(−bT/2) = (bc/κ − c)/(bW₀ − c) =: E.
  const ex e2 = (b * c / kappa - c) / (b * w0 - c);
  ledger.ExpectZero("Lemma 2: W(T) = c/kappa at T = (2/b) ln[(b W0 - c)/(b c/kappa - c)]",
                    c / b + (w0 - c / b) * e2 - c / kappa);
  // The printed T₀ puts V₀ = W₀² where W₀ belongs; W at that time is not c/κ.
  const ex e2_printed = (b * c / kappa - c) / (b * w0 * w0 - c);
  ledger.ExpectNonZero("Lemma 2: the printed T0 (with V0 = W0^2) does not give W(T) = c/kappa",
                       c / b + (w0 - c / b) * e2_printed - c / kappa);

  // ---- Lemma 3: V̇ = −bV − cV^a, 0 < a < 1. With q = 1/(1−a) and Z = V^(1−a) (V = Z^q, V^a = Z^(q−1)):
  // V̇ = qZ^(q−1)Ż, so Ż = −(1/q)(bZ + c) = −(1−a)(bZ + c).
  const possymbol q("q"), zz("Z"), big("P"), z0("Z0"), a("a");
  {
    SplitExponent split(zz, q, big);
    const ex zdot = -(1 / q) * (b * zz + c);
    const ex lhs = q * pow(zz, q - 1) * zdot;
    const ex rhs = -b * pow(zz, q) - c * pow(zz, q - 1);
    ledger.ExpectZero("Lemma 3: q Z^(q-1) (-(1/q)(bZ + c)) = -b Z^q - c Z^(q-1)", split(expand(lhs - rhs)));
  }
  const ex zt = (z0 + c / b) * exp(-(1 - a) * b * t) - c / b;
  ledger.ExpectZero("Lemma 3: Z(t) = (Z0 + c/b)e^(-(1-a)bt) - c/b solves dZ/dt = -(1-a)(bZ + c)",
                    zt.diff(t) + (1 - a) * (b * zt + c));
  ledger.ExpectZero("Lemma 3: Z(0) = Z0", zt.subs(t == 0) - z0);
  // T = ln(1 + (b/c)Z₀)/(b(1−a)) means e^(−(1−a)bT) = 1/(1 + (b/c)Z₀).
  ledger.ExpectZero("Lemma 3: Z(T) = 0 at T = ln(1 + (b/c) Z0)/(b(1-a))", (z0 + c / b) / (1 + b / c * z0) - c / b);

  // ---- Lemma 4: V̇ ≤ −bV^a − cV + dV^½. With X = V^½ and p = 2a (V^a = X^p, V^(a−½) = X^(p−1)):
  // −bV^a − cV + dV^½ = −(b−κ₁)V^a − (c−κ₂)V − V^½(κ₁V^(a−½) + κ₂V^½ − d), so outside
  // Q = {κ₁V^(a−½) + κ₂V^½ < d} the right side is ≤ −(b−κ₁)V^a − (c−κ₂)V: Lemma 3 with (c−κ₂, b−κ₁).
  const possymbol x("X"), p("p"), d("d"), kappa1("kappa1"), kappa2("kappa2"), y0("Y0");
  {
    SplitExponent split(x, p, big);
    const ex lhs = -b * pow(x, p) - c * x * x + d * x;
    const ex rhs = -(b - kappa1) * pow(x, p) - (c - kappa2) * x * x - x * (kappa1 * pow(x, p - 1) + kappa2 * x - d);
    ledger.ExpectZero("Lemma 4: -bV^a - cV + dV^1/2 = -(b-k1)V^a - (c-k2)V - V^1/2 (k1 V^(a-1/2) + k2 V^1/2 - d)",
                      split(expand(lhs - rhs)));
  }
  // Lemma 3's time with b → c − κ₂, c → b − κ₁ and Y₀ = V₀^(1−a) is the corrected Lemma 4 time:
  // ln(1 + (c−κ₂)Y₀/(b−κ₁)) = ln(((c−κ₂)Y₀ + b − κ₁)/(b − κ₁)), with prefactor 1/((c−κ₂)(1−a)).
  ledger.ExpectZero("Lemma 4: log argument 1 + ((c-k2)/(b-k1)) Y0 = ((c-k2) Y0 + b - k1)/(b - k1)",
                    (1 + (c - kappa2) / (b - kappa1) * y0) - ((c - kappa2) * y0 + b - kappa1) / (b - kappa1));
  // The prefactor printed in Lemma 4, 1/(c−κ₂)^(1−a), is not 1/((c−κ₂)(1−a)): e.g. c − κ₂ = ½, a = ¾.
  ledger.ExpectNonZero("Lemma 4: printed prefactor (c-k2)^-(1-a) differs from 1/((c-k2)(1-a)) at c-k2 = 1/2, a = 3/4",
                       pow(numeric(1, 2), -numeric(1, 4)) - 1 / (numeric(1, 2) * numeric(1, 4)));

  // ---- T₃ as the library computes it (verify/formulas.hpp at symbolic arguments).
  namespace formulas = uuvsmc::verify::formulas;
  const possymbol v0("V0"), m("m");
  const ex lemma4_derived = log(((c - kappa2) * pow(v0, 1 - a) + b - kappa1) / (b - kappa1)) / ((c - kappa2) * (1 - a));
  ledger.ExpectZero("code Lemma4Time = ln[((c-k2)V0^(1-a) + b - k1)/(b - k1)]/((c-k2)(1-a))",
                    formulas::Lemma4Time<ex>(b, c, a, kappa1, kappa2, v0) - lemma4_derived);
  ledger.ExpectZero("code Lemma4TimePrinted = ln[((c-k2)V0^(1-a) + b - k1)/(b - k1)]/(c-k2)^(1-a)",
                    formulas::Lemma4TimePrinted<ex>(b, c, a, kappa1, kappa2, v0) -
                        log(((c - kappa2) * pow(v0, 1 - a) + b - kappa1) / (b - kappa1)) / pow(c - kappa2, 1 - a));
  // 1 − a₃ = 1/(2m−2): the exponent of V₀ in T₃ is the one of λ_min(Π) in b₃.
  ledger.ExpectZero("code 1 - Lemma4Exponent(m) = 1/(2m - 2)", 1 - formulas::Lemma4Exponent<ex>(m) - 1 / (2 * m - 2));
  {
    const possymbol pi_min("pi_min"), pi1_min("pi1_min"), pi_max("pi_max");
    ledger.ExpectZero("code B3 = lambda_min(Pi)^(1/(2m-2)) lambda_min(Pi1)/lambda_max(Pi)",
                      formulas::B3<ex>(pi_min, pi1_min, pi_max, m) - pow(pi_min, 1 / (2 * m - 2)) * pi1_min / pi_max);
  }
  {
    // V(0) of T₃: the library's fixed-order sum is the quadratic form ξᵀΠξ [Paper, Eq. (45)].
    const possymbol k1("k1"), k2("k2"), k3("k3"), k4("k4"), xi0("xi0"), xi1("xi1"), xi2("xi2");
    const formulas::ControllerGains<ex> gains{m, k1, k2, k3, k4};
    const formulas::Array3<ex> pi = formulas::Pi(gains);
    ledger.ExpectZero("code LyapunovV = xi^T Pi xi",
                      formulas::LyapunovV(pi, std::array<ex, 3>{xi0, xi1, xi2}) -
                          uuvsmc_proofs::QuadraticForm(uuvsmc_proofs::ToGinac(pi), xi0, xi1, xi2));
  }

  // ---- The library's bounds against the closed forms.
  const double l2s[][4] = {{0.5, 0.2, 0.25, 9.0}, {2.0, 1.5, 0.5, 100.0}, {0.01, 3.0, 0.005, 1e6}};
  for (const auto& s : l2s) {
    const uuvsmc::verify::TimeBound tb = uuvsmc::verify::Lemma2Time(s[0], s[1], s[2], s[3]);
    const ex formula = 2 / b * log((b * w0 - c) / (b * c / kappa - c));
    const double expected = AsDouble(formula.subs(exmap{{b, s[0]}, {c, s[1]}, {kappa, s[2]}, {w0, std::sqrt(s[3])}}));
    ledger.ExpectClose(std::string("code Lemma2Time at b=") + std::to_string(s[0]) + ", V0=" + std::to_string(s[3]),
                       tb.value.value_or(-1.0), expected, 1e-13);
  }
  const double l3s[][4] = {{0.5, 0.2, 0.5, 9.0}, {2.0, 1.5, 0.75, 100.0}, {0.01, 3.0, 0.25, 1e6}};
  for (const auto& s : l3s) {
    const uuvsmc::verify::TimeBound tb = uuvsmc::verify::Lemma3Time(s[0], s[1], s[2], s[3]);
    const ex formula = log(1 + b / c * z0) / (b * (1 - a));
    const double expected =
        AsDouble(formula.subs(exmap{{b, s[0]}, {c, s[1]}, {a, s[2]}, {z0, std::pow(s[3], 1.0 - s[2])}}));
    ledger.ExpectClose(std::string("code Lemma3Time at b=") + std::to_string(s[0]) + ", a=" + std::to_string(s[2]),
                       tb.value.value_or(-1.0), expected, 1e-13);
  }
  const double l4s[][7] = {{0.5, 0.2, 0.01, 0.75, 0.25, 0.1, 50.0}, {2.0, 1.5, 0.1, 0.6, 1.0, 0.5, 100.0}};
  for (const auto& s : l4s) {
    const uuvsmc::verify::TimeBound tb = uuvsmc::verify::Lemma4Time(s[0], s[1], s[2], s[3], s[4], s[5], s[6]);
    const ex formula = log(((c - kappa2) * y0 + b - kappa1) / (b - kappa1)) / ((c - kappa2) * (1 - a));
    const double expected = AsDouble(formula.subs(exmap{{b, s[0]}, {c, s[1]}, {a, s[3]}, {kappa1, s[4]}, {kappa2, s[5]},
                                                        {y0, std::pow(s[6], 1.0 - s[3])}}));
    ledger.ExpectClose(std::string("code Lemma4Time at a=") + std::to_string(s[3]) + ", V0=" + std::to_string(s[6]),
                       tb.value.value_or(-1.0), expected, 1e-13);
  }
  (void)w;
  return ledger.ExitCode();
}
