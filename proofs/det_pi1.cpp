// Proof check for proofs/det_pi1.md: det Π₁ = k₁³(m−1)/m³ × [m²k₃k₄ − k₂²(m³k₃/(m−1) + (2m−1)²k₁²)], the leading
// minors of Π₁ and Π, and the relation between the exact condition and the inequality printed after (41). Π, Π₁,
// the condition and the printed inequality are the templates of uuvsmc/verify/formulas.hpp at symbolic gains: the
// expressions verify evaluates (at doubles and in intervals) and tune differentiates.
#include <ginac/ginac.h>

#include "proof_util.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;

int main() {
  Ledger ledger;
  const possymbol m("m"), k1("k1"), k2("k2"), k3("k3"), k4("k4");
  // Π₁, Π and the condition are the library's templates (verify/formulas.hpp) at symbolic gains.
  namespace formulas = uuvsmc::verify::formulas;
  const formulas::ControllerGains<ex> gains{m, k1, k2, k3, k4};
  const matrix pi1 = uuvsmc_proofs::ToGinac(formulas::Pi1(gains));  // docs/equations.md §7.4
  const matrix pi = uuvsmc_proofs::ToGinac(formulas::Pi(gains));    // [Paper, Eq. (45)]
  // The bracket a and b = m²k₃k₄ of the condition, written out here.
  const ex a = m * m * m / (m - 1) * k3 + (2 * m - 1) * (2 * m - 1) * k1 * k1;
  const ex b = m * m * k3 * k4;
  const ex condition = formulas::GainCondition(gains);  // boxed, docs/equations.md §7.4
  const formulas::GainConditionSides<ex> sides = formulas::GainConditionTerms(gains);
  ledger.ExpectZero("code gain condition = b - k2^2 a", condition - (b - k2 * k2 * a));
  ledger.ExpectZero("code gain condition sides: lhs = b", sides.lhs - b);
  ledger.ExpectZero("code gain condition sides: rhs = k2^2 a", sides.rhs - k2 * k2 * a);

  // Π₁: Δ₁ = Π₁₁₁ > 0 and Δ₂ = Π₁₁₁ Π₁₂₂ > 0 for positive gains and m > 1 (every factor is a sum of positive
  // terms); so Π₁ ≻ 0 ⇔ det Π₁ > 0 ⇔ condition > 0, because det Π₁ = k₁³(m−1)/m³ × condition.
  ledger.ExpectZero("det Pi1 = k1^3 (m-1)/m^3 * condition", pi1.determinant() - k1 * k1 * k1 * (m - 1) / (m * m * m) * condition);
  ledger.ExpectZero("Pi1 minor 2 = Pi1_11 * Pi1_22 (Pi1_12 = 0)",
                    pi1(0, 0) * pi1(1, 1) - pi1(0, 1) * pi1(1, 0) - pi1(0, 0) * pi1(1, 1));
  ledger.ExpectZero("Pi1 has a zero (1,2) entry", pi1(0, 1));

  // Π: Δ₂ = ½[m/(m−1) k₃(2k₄ + k₂²) + k₁²k₄] and det Π = (k₁²k₄(m−1) + k₂²k₃m + 4k₃k₄m)/(4(m−1)), both positive
  // for positive gains and m > 1.
  ledger.ExpectZero("Pi minor 2 = (m/(m-1) k3 (2k4 + k2^2) + k1^2 k4)/2",
                    pi(0, 0) * pi(1, 1) - pi(0, 1) * pi(1, 0) - (m / (m - 1) * k3 * (2 * k4 + k2 * k2) + k1 * k1 * k4) / 2);
  ledger.ExpectZero("det Pi = (k1^2 k4 (m-1) + k2^2 k3 m + 4 k3 k4 m)/(4(m-1))",
                    pi.determinant() - (k1 * k1 * k4 * (m - 1) + k2 * k2 * k3 * m + 4 * k3 * k4 * m) / (4 * (m - 1)));

  // The printed inequality: −[m³K₃/(m−1) + (4m²−4m+1)K₁²] + m²K₃K₄K₂² = −a + b·k₂², i.e. the factor k₂² sits on b
  // instead of on a.
  const ex printed = formulas::PaperInequality(gains);
  ledger.ExpectZero("4m^2 - 4m + 1 = (2m-1)^2", (4 * m * m - 4 * m + 1) - pow(2 * m - 1, 2));
  ledger.ExpectZero("code printed inequality = -[m^3 k3/(m-1) + (4m^2-4m+1) k1^2] + m^2 k3 k4 k2^2",
                    printed - (-(m * m * m * k3 / (m - 1) + (4 * m * m - 4 * m + 1) * k1 * k1) + m * m * k3 * k4 * k2 * k2));
  ledger.ExpectZero("printed = -a + b k2^2", printed - (-a + b * k2 * k2));
  ledger.ExpectZero("code Lemma 4 exponent = (2m-3)/(2m-2)", formulas::Lemma4Exponent(ex(m)) - (2 * m - 3) / (2 * m - 2));
  ledger.ExpectNonZero("printed differs from the condition b - k2^2 a", printed - condition);

  // The paper's gains (m = 3, K₁ = ½, K₃ = K₄ = 10⁻³): condition −6.1735e−4 (K₂ = 0.01) and −62635 (K₂ = 100);
  // printed −6.2635 and −6.1735 (docs/equations.md §7.5), exactly in rationals.
  const numeric third(1, 1000);
  for (const auto& [k2v, cond_v, printed_v] :
       {std::tuple<numeric, numeric, numeric>{numeric(1, 100), numeric(-61735, 100000000), numeric(-62635, 10000) + numeric(9, 10000000000LL)},
        std::tuple<numeric, numeric, numeric>{numeric(100), numeric(-62635) + numeric(9, 1000000), numeric(-61735, 10000)}}) {
    const exmap at = {{m, 3}, {k1, numeric(1, 2)}, {k2, k2v}, {k3, third}, {k4, third}};
    ledger.ExpectZero(std::string("paper gains, K2 = ") + std::to_string(k2v.to_double()) + ": condition value",
                      condition.subs(at) - cond_v);
    ledger.ExpectZero(std::string("paper gains, K2 = ") + std::to_string(k2v.to_double()) + ": printed value",
                      printed.subs(at) - printed_v);
  }

  // Library agreement at sample gains.
  const double samples[][5] = {{3.0, 0.5, 0.01, 0.001, 0.001}, {3.0, 0.5, 100.0, 0.001, 0.001},
                               {3.0, 0.75, 1.0, 1.5625, 2.5}, {4.5, 2.0, 0.25, 0.5, 16.0}};
  for (const auto& s : samples) {
    const uuvsmc::verify::DofGains g{s[0], s[1], s[2], s[3], s[4], 1.0};
    const exmap at = {{m, s[0]}, {k1, s[1]}, {k2, s[2]}, {k3, s[3]}, {k4, s[4]}};
    const std::string tag = std::string(" at m=") + std::to_string(s[0]) + ", k2=" + std::to_string(s[2]);
    const double scale = uuvsmc_proofs::AsDouble((b + k2 * k2 * a).subs(at));
    ledger.ExpectClose("code GainCondition" + tag, uuvsmc::verify::GainCondition(g) / scale,
                       uuvsmc_proofs::AsDouble(condition.subs(at)) / scale, 1e-14);
    ledger.ExpectClose("code PaperInequality" + tag, uuvsmc::verify::PaperInequality(g),
                       uuvsmc_proofs::AsDouble(printed.subs(at)), 1e-13);
    ledger.ExpectClose("code Lemma4Exponent" + tag, uuvsmc::verify::Lemma4Exponent(s[0]),
                       uuvsmc_proofs::AsDouble(formulas::Lemma4Exponent(ex(m)).subs(at)), 1e-15);
  }
  return ledger.ExitCode();
}
