// Proof check for proofs/observer_reduced.md: the reduced error system (31) follows from (30) on e₁ ≡ 0; with
// P′₁ of (32), A′ᵀP′₁ + P′₁A′ = −P′₂ (the printed P′₂ of (33)) and V̇₂ = −e′ᵀP′₂e′ + ẋ₂ M′e′ with
// M′ = [μ₁² + 2μ₂, −μ₁] (not the printed [2μ₂ + μ₂², −μ₁]); det P′₁ = μ₁²/4 + μ₂ and det P′₂ = μ₁²μ₂. μ, A′, P′₁,
// P′₂ and M′ are the templates of uuvsmc/verify/formulas.hpp instantiated for GiNaC::ex (the source verify runs).
#include <ginac/ginac.h>

#include "proof_util.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;

int main() {
  Ledger ledger;
  const possymbol beta1("beta1"), beta2("beta2"), beta3("beta3");
  const realsymbol e2("e2"), w("w"), xdot2("xdot2"), u("u");
  // μ, A′, P′₁, P′₂ and M′ are the library's templates (verify/formulas.hpp) at symbolic gains.
  namespace formulas = uuvsmc::verify::formulas;
  const ex mu1 = formulas::Mu1<ex>(beta1, beta2), mu2 = formulas::Mu2<ex>(beta1, beta3);  // [Paper, Eq. (31)]
  ledger.ExpectZero("code mu1 = beta2/beta1", mu1 - beta2 / beta1);
  ledger.ExpectZero("code mu2 = beta3/beta1", mu2 - beta3 / beta1);

  // (30) → (31): on e₁ ≡ 0, ė₁ = −l₁·0 + e₂ − β₁u = 0 gives the equivalent value u = sgn_eq(e₁) = e₂/β₁; with
  // w = ∫sgn(e₁) (ẇ = u) and e₃ := −β₃w: ė₂ = −l₂·0 − β₂u − β₃w + ẋ₂ = −μ₁e₂ + e₃ + ẋ₂ and ė₃ = −β₃u = −μ₂e₂.
  const ex u_eq = lsolve(e2 - beta1 * u == 0, u);
  const ex e3 = -beta3 * w;
  ledger.ExpectZero("sgn_eq(e1) = e2/beta1", u_eq - e2 / beta1);
  ledger.ExpectZero("(31) first row: de2/dt = -mu1 e2 + e3 + xdot2",
                    (-beta2 * u_eq - beta3 * w + xdot2) - (-mu1 * e2 + e3 + xdot2));
  ledger.ExpectZero("(31) second row: de3/dt = -mu2 e2", (-beta3 * u_eq) - (-mu2 * e2));

  const matrix a = uuvsmc_proofs::ToGinac(formulas::APrime(mu1, mu2));    // A′ of (31)
  const matrix p1 = uuvsmc_proofs::ToGinac(formulas::P1Prime(mu1, mu2));  // [Paper, Eq. (32)]
  const matrix p2 = uuvsmc_proofs::ToGinac(formulas::P2Prime(mu1, mu2));  // [Paper, Eq. (33)]
  // A′ against (31) as derived above (ė₂ = −μ₁e₂ + e₃ + ẋ₂, ė₃ = −μ₂e₂), and the symmetry of P′₁, P′₂.
  ledger.ExpectZero("code A' = [-mu1, 1; -mu2, 0]",
                    pow(a(0, 0) + mu1, 2) + pow(a(0, 1) - 1, 2) + pow(a(1, 0) + mu2, 2) + pow(a(1, 1), 2));
  ledger.ExpectZero("code P1', P2' are symmetric", pow(p1(0, 1) - p1(1, 0), 2) + pow(p2(0, 1) - p2(1, 0), 2));
  ledger.ExpectZero("code P2' = [mu1^3 + mu1 mu2, -mu1^2; -mu1^2, mu1] as printed",
                    pow(p2(0, 0) - pow(mu1, 3) - mu1 * mu2, 2) + pow(p2(0, 1) + mu1 * mu1, 2) + pow(p2(1, 1) - mu1, 2));
  const matrix lyap = a.transpose().mul(p1).add(p1.mul(a)).add(p2);
  for (unsigned i = 0; i < 2; ++i) {
    for (unsigned j = 0; j < 2; ++j) {
      ledger.ExpectZero(std::string("A'^T P1' + P1' A' + P2' (") + std::to_string(i) + "," + std::to_string(j) + ") = 0", lyap(i, j));
    }
  }
  // V̇₂ = 2e′ᵀP′₁(A′e′ + [ẋ₂; 0]) against −e′ᵀP′₂e′ + ẋ₂M′e′.
  const realsymbol e3s("e3");
  const matrix ep{{e2}, {e3s}};
  const matrix f = a.mul(ep).add(matrix{{xdot2}, {0}});
  const ex vdot = 2 * ep.transpose().mul(p1).mul(f)(0, 0);
  const matrix m_derived = uuvsmc_proofs::ToGinacRow(formulas::MPrimeDerived(mu1, mu2));
  const matrix m_printed = uuvsmc_proofs::ToGinacRow(formulas::MPrimePrinted(mu1, mu2));
  ledger.ExpectZero("code printed M' = [2 mu2 + mu2^2, -mu1]",
                    pow(m_printed(0, 0) - 2 * mu2 - mu2 * mu2, 2) + pow(m_printed(0, 1) + mu1, 2));
  const ex claimed = -ep.transpose().mul(p2).mul(ep)(0, 0) + xdot2 * m_derived.mul(ep)(0, 0);
  ledger.ExpectZero("Vdot2 = -e'^T P2' e' + xdot2 M' e' with M' = [mu1^2 + 2 mu2, -mu1]", vdot - claimed);
  ledger.ExpectZero("M' = 2 x first row of P1'", m_derived(0, 0) - 2 * p1(0, 0));
  ledger.ExpectNonZero("printed M'_11 = 2 mu2 + mu2^2 differs from the derived mu1^2 + 2 mu2",
                       m_printed(0, 0) - m_derived(0, 0));
  ledger.ExpectZero("printed - derived M'_11 = mu2^2 - mu1^2", m_printed(0, 0) - m_derived(0, 0) - (mu2 * mu2 - mu1 * mu1));
  // Positive definiteness for positive β: P′₁₁₁ > 0, det P′₁ = μ₁²/4 + μ₂; P′₂₁₁ > 0, det P′₂ = μ₁²μ₂.
  ledger.ExpectZero("det P1' = mu1^2/4 + mu2", p1.determinant() - (mu1 * mu1 / 4 + mu2));
  ledger.ExpectZero("det P2' = mu1^2 mu2", p2.determinant() - mu1 * mu1 * mu2);

  // Library agreement at sample gains.
  const double samples[][3] = {{2.0, 20.0, 10.0}, {0.5, 3.0, 7.25}, {4.0, 1.0, 0.125}};
  for (const auto& s : samples) {
    uuvsmc::observer::EshsmoGains g;
    g.beta1 = s[0];
    g.beta2 = s[1];
    g.beta3 = s[2];
    const double m1 = uuvsmc::verify::Mu1(g), m2 = uuvsmc::verify::Mu2(g);
    const exmap at = {{beta1, s[0]}, {beta2, s[1]}, {beta3, s[2]}};
    const std::string tag = std::string(" at beta=(") + std::to_string(s[0]) + "," + std::to_string(s[1]) + "," + std::to_string(s[2]) + ")";
    const uuvsmc::verify::Matrix2 c1 = uuvsmc::verify::P1Prime(m1, m2), c2 = uuvsmc::verify::P2Prime(m1, m2);
    const uuvsmc::verify::Matrix2 ca = uuvsmc::verify::APrime(m1, m2);
    const uuvsmc::verify::RowVector2 cm = uuvsmc::verify::MPrimeDerived(m1, m2), cmp = uuvsmc::verify::MPrimePrinted(m1, m2);
    for (unsigned i = 0; i < 2; ++i) {
      for (unsigned j = 0; j < 2; ++j) {
        const std::string ij = std::string("(") + std::to_string(i) + "," + std::to_string(j) + ")";
        ledger.ExpectClose("code P1'" + ij + tag, c1(i, j), uuvsmc_proofs::AsDouble(p1(i, j).subs(at)), 1e-14);
        ledger.ExpectClose("code P2'" + ij + tag, c2(i, j), uuvsmc_proofs::AsDouble(p2(i, j).subs(at)), 1e-14);
        ledger.ExpectClose("code A'" + ij + tag, ca(i, j), uuvsmc_proofs::AsDouble(a(i, j).subs(at)), 1e-15);
      }
      ledger.ExpectClose(std::string("code M' derived ") + std::to_string(i) + tag, cm[i], uuvsmc_proofs::AsDouble(m_derived(0, i).subs(at)), 1e-14);
      ledger.ExpectClose(std::string("code M' printed ") + std::to_string(i) + tag, cmp[i], uuvsmc_proofs::AsDouble(m_printed(0, i).subs(at)), 1e-14);
    }
  }
  return ledger.ExitCode();
}
