// Proof check for proofs/lyapunov_p.md: P of eq. (15) solves ĀᵀP + PĀ = −Λ, for one channel and for the
// 24×24 block form, and P ≻ 0 for all positive gains and weights. Ā and P are the templates of
// uuvsmc/verify/formulas.hpp instantiated for GiNaC::ex (the source verify runs at doubles and in intervals). Also
// checks that the library's double closed form (uuvsmc::verify::PChannel, PClosedForm) equals the symbolic P at
// sample gains.
#include <ginac/ginac.h>

#include "proof_util.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;

int main() {
  Ledger ledger;
  const possymbol l1("l1"), l2("l2"), lam1("lambda1"), lam2("lambda2");

  // [Paper, Eq. (14)] one channel, and (15): the library's templates (verify/formulas.hpp) at symbolic gains.
  namespace formulas = uuvsmc::verify::formulas;
  const matrix a = uuvsmc_proofs::ToGinac(formulas::AbarChannel<ex>(l1, l2));
  const matrix p = uuvsmc_proofs::ToGinac(formulas::PChannel<ex>(l1, l2, lam1, lam2));
  const ex p11 = p(0, 0), p12 = p(0, 1), p22 = p(1, 1);
  ledger.ExpectZero("code Abar = [-l1, 1; -l2, 0]", pow(a(0, 0) + l1, 2) + pow(a(0, 1) - 1, 2) + pow(a(1, 0) + l2, 2) +
                                                        pow(a(1, 1), 2));
  ledger.ExpectZero("code P is symmetric", p(1, 0) - p(0, 1));
  ledger.ExpectZero("code p12 = -lambda2/2", p12 + lam2 / 2);
  const matrix lam = {{lam1, 0}, {0, lam2}};
  const matrix r = a.transpose().mul(p).add(p.mul(a)).add(lam);
  for (unsigned i = 0; i < 2; ++i) {
    for (unsigned j = 0; j < 2; ++j) {
      ledger.ExpectZero(std::string("channel (A^T P + P A + Lambda)(") + std::to_string(i) + "," + std::to_string(j) + ") = 0",
                        r(i, j));
    }
  }

  // The 24×24 form: Ā = [−l₁I, I; −l₂I, 0], P = [p₁₁I, p₁₂I; p₁₂I, p₂₂I], Λ = blockdiag(λ₁I, λ₂I), I = I₁₂.
  const unsigned n = 12;
  matrix abig(2 * n, 2 * n), pbig(2 * n, 2 * n), lbig(2 * n, 2 * n);
  for (unsigned i = 0; i < n; ++i) {
    abig(i, i) = -l1;
    abig(i, n + i) = 1;
    abig(n + i, i) = -l2;
    pbig(i, i) = p11;
    pbig(i, n + i) = p12;
    pbig(n + i, i) = p12;
    pbig(n + i, n + i) = p22;
    lbig(i, i) = lam1;
    lbig(n + i, n + i) = lam2;
  }
  const matrix rbig = abig.transpose().mul(pbig).add(pbig.mul(abig)).add(lbig);
  ex worst = 0;
  bool all_zero = true;
  for (unsigned i = 0; i < 2 * n; ++i) {
    for (unsigned j = 0; j < 2 * n; ++j) {
      const ex e = normal(expand(rbig(i, j)));
      if (!e.is_zero()) {
        all_zero = false;
        worst = e;
      }
    }
  }
  ledger.ExpectZero("24x24: every entry of A^T P + P A + Lambda is 0", all_zero ? ex(0) : worst);

  // P ≻ 0: p₁₁ > 0 is a sum of positive terms; 4 l₁² l₂ det P = (λ₁ + l₂λ₂)² + l₁²λ₁λ₂ > 0.
  ledger.ExpectZero("4 l1^2 l2 det P = (lambda1 + l2 lambda2)^2 + l1^2 lambda1 lambda2",
                    4 * l1 * l1 * l2 * p.determinant() - (pow(lam1 + l2 * lam2, 2) + l1 * l1 * lam1 * lam2));
  ledger.ExpectZero("p11 = (lambda1 + l2 lambda2)/(2 l1)", p11 - (lam1 + l2 * lam2) / (2 * l1));

  // The library's closed form against the symbolic P at sample gains (exact dyadic inputs).
  const double samples[][4] = {{10.0, 1.0, 1.0, 1.0}, {3.5, 0.25, 2.0, 0.5}, {0.125, 8.0, 0.75, 4.0}};
  for (const auto& s : samples) {
    uuvsmc::observer::EshsmoGains g;
    g.l1 = s[0];
    g.l2 = s[1];
    const uuvsmc::verify::LyapunovWeights w{s[2], s[3]};
    const uuvsmc::verify::Matrix2 pc = uuvsmc::verify::PChannel(g, w);
    const uuvsmc::verify::Matrix24 pf = uuvsmc::verify::PClosedForm(g, w);
    const exmap at = {{l1, s[0]}, {l2, s[1]}, {lam1, s[2]}, {lam2, s[3]}};
    const std::string tag = std::string(" at l1=") + std::to_string(s[0]) + ", l2=" + std::to_string(s[1]);
    ledger.ExpectClose("PChannel p11" + tag, pc(0, 0), uuvsmc_proofs::AsDouble(p11.subs(at)), 1e-15);
    ledger.ExpectClose("PChannel p12" + tag, pc(0, 1), uuvsmc_proofs::AsDouble(p12.subs(at)), 1e-15);
    ledger.ExpectClose("PChannel p22" + tag, pc(1, 1), uuvsmc_proofs::AsDouble(p22.subs(at)), 1e-15);
    ledger.ExpectClose("PClosedForm block (3, 12+3)" + tag, pf(3, n + 3), pc(0, 1), 0.0);
    ledger.ExpectClose("PClosedForm off-channel (3, 12+4) = 0" + tag, pf(3, n + 4), 0.0, 0.0);
  }
  return ledger.ExitCode();
}
