// Proof check for proofs/vdot_decomposition.md: along the reduced loop (44),
//   ṡ = −k₁⌈s⌋^((m−1)/m) − k₂ s + z,   ż = −k₃⌈s⌋^((m−2)/m) − k₄ s + Γ̇,
// the Lyapunov function V = ξᵀΠξ of (45), ξ = [⌈s⌋^((m−1)/m), s, z], has
//   V̇ = −Ω ξᵀΠ₁ξ − ξᵀΠ₂ξ + Γ̇ ζξ,   Ω = |s|^(−1/m),  ζ = [−k₁, −k₂, 2]
// with Π₁, Π₂ of docs/equations.md §7.4, for symbolic m and both signs of s ≠ 0. Π, Π₁, Π₂ and ζ are the templates of
// uuvsmc/verify/formulas.hpp instantiated for GiNaC::ex, so the identity is checked on the library's own formulas.
// Also: Π₂ ≻ 0 for positive gains, the m = 2 case equals Moreno & Osorio's Q₁, Q₂, and the library's double Pi,
// Pi1, Pi2, Zeta match the symbolic ones at sample gains.
#include <ginac/ginac.h>

#include <array>

#include "proof_util.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;
using uuvsmc_proofs::QuadraticForm;
using uuvsmc_proofs::SplitExponent;

namespace {

struct Symbols {
  possymbol m{"m"}, k1{"k1"}, k2{"k2"}, k3{"k3"}, k4{"k4"};
};

/// The library's gains of one DOF (verify/formulas.hpp) at the symbols.
uuvsmc::verify::formulas::ControllerGains<ex> GainsOf(const Symbols& y) { return {y.m, y.k1, y.k2, y.k3, y.k4}; }

}  // namespace

int main() {
  Ledger ledger;
  const Symbols y;
  const possymbol r("r"), big_p("P"), z_sym("z"), gd("Gammadot");
  const realsymbol z("z");
  // Π, Π₁, Π₂ and ζ are the library's templates (verify/formulas.hpp) at symbolic gains: the expressions verify
  // evaluates and tune differentiates.
  namespace formulas = uuvsmc::verify::formulas;
  const formulas::ControllerGains<ex> gains = GainsOf(y);
  const matrix pi = uuvsmc_proofs::ToGinac(formulas::Pi(gains));    // [Paper, Eq. (45)]
  const matrix pi1 = uuvsmc_proofs::ToGinac(formulas::Pi1(gains));  // docs/equations.md §7.4
  const matrix pi2 = uuvsmc_proofs::ToGinac(formulas::Pi2(gains));  // docs/equations.md §7.4
  const std::array<ex, 3> zeta = formulas::Zeta(gains);             // [Paper, Eq. (46)]
  ledger.ExpectZero("code zeta = [-k1, -k2, 2]",
                    pow(zeta[0] + y.k1, 2) + pow(zeta[1] + y.k2, 2) + pow(zeta[2] - 2, 2));

  for (const int sigma : {1, -1}) {
    // s = σ r^m with r = |s|^(1/m) > 0: ⌈s⌋^((m−1)/m) = σ r^(m−1), ⌈s⌋^((m−2)/m) = σ r^(m−2), Ω = r^(−1).
    const ex s = sigma * pow(r, y.m);
    const ex xi1 = sigma * pow(r, y.m - 1);
    const ex sig_m2 = sigma * pow(r, y.m - 2);
    const ex sdot = -y.k1 * xi1 - y.k2 * s + z;        // [Paper, Eq. (44)]
    const ex zdot = -y.k3 * sig_m2 - y.k4 * s + gd;    // [Paper, Eq. (44)]
    const ex v = QuadraticForm(pi, xi1, s, z);         // [Paper, Eq. (45)]
    // V̇ = ∂V/∂r · ṙ + ∂V/∂z · ż with ṙ = ṡ / (ds/dr): the chain rule through r = |s|^(1/m).
    const ex vdot = v.diff(r) * sdot / s.diff(r) + v.diff(z) * zdot;
    const ex omega = pow(r, -1);
    const ex claimed = -omega * QuadraticForm(pi1, xi1, s, z) - QuadraticForm(pi2, xi1, s, z) +
                       gd * (zeta[0] * xi1 + zeta[1] * s + zeta[2] * z);  // [Paper, Eq. (46)]
    SplitExponent split(r, y.m, big_p);
    const ex diff = split(expand(vdot - claimed));
    ledger.ExpectZero(std::string("Vdot = -Omega xi^T Pi1 xi - xi^T Pi2 xi + Gammadot zeta xi, general m, s ") +
                          (sigma > 0 ? "> 0" : "< 0"),
                      diff);
    // The Γ̇ term alone: 2 Γ̇ (Πξ)₃ = Γ̇ ζ ξ.
    const ex pert = v.diff(z) * gd;
    ledger.ExpectZero(std::string("Gammadot term = Gammadot zeta xi, s ") + (sigma > 0 ? "> 0" : "< 0"),
                      split(expand(pert - gd * (zeta[0] * xi1 + zeta[1] * s + zeta[2] * z))));
  }

  // Π₂ ≻ 0 for positive gains (m > 0): leading minors Π₂₁₁, Π₂₁₁·k₂(k₂² + k₄), Π₂₁₁·k₂²k₄.
  const ex d1 = pi2(0, 0);
  ledger.ExpectZero("Pi2 minor 2 = Pi2_11 k2 (k2^2 + k4)",
                    pi2(0, 0) * pi2(1, 1) - pi2(0, 1) * pi2(1, 0) - d1 * y.k2 * (y.k2 * y.k2 + y.k4));
  ledger.ExpectZero("det Pi2 = Pi2_11 k2^2 k4", pi2.determinant() - d1 * y.k2 * y.k2 * y.k4);

  // m = 2: Moreno & Osorio (CDC 2008), STA with linear terms: Q₁ = (k₁/2)[2k₃ + k₁², 0, −k₁; 0, 2k₄ + 5k₂², −3k₂;
  // −k₁, −3k₂, 1], Q₂ = k₂[k₃ + 2k₁², 0, 0; 0, k₄ + k₂², −k₂; 0, −k₂, 1].
  const ex k1 = y.k1, k2 = y.k2, k3 = y.k3, k4 = y.k4;
  const matrix q1 = matrix{{2 * k3 + k1 * k1, 0, -k1}, {0, 2 * k4 + 5 * k2 * k2, -3 * k2}, {-k1, -3 * k2, 1}}.mul_scalar(k1 / 2);
  const matrix q2 = matrix{{k3 + 2 * k1 * k1, 0, 0}, {0, k4 + k2 * k2, -k2}, {0, -k2, 1}}.mul_scalar(k2);
  const exmap m2 = {{y.m, 2}};
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) {
      ledger.ExpectZero(std::string("m = 2: Pi1(") + std::to_string(i) + "," + std::to_string(j) + ") = Moreno-Osorio Q1",
                        pi1(i, j).subs(m2) - q1(i, j));
      ledger.ExpectZero(std::string("m = 2: Pi2(") + std::to_string(i) + "," + std::to_string(j) + ") = Moreno-Osorio Q2",
                        pi2(i, j).subs(m2) - q2(i, j));
    }
  }

  // The library's matrices at sample gains (dyadic, so the inputs are exact).
  const double samples[][5] = {{3.0, 0.5, 0.01, 0.001, 0.001}, {3.0, 0.5, 100.0, 0.001, 0.001},
                               {2.5, 1.25, 0.75, 2.0, 4.5}, {5.0, 0.25, 3.0, 0.125, 8.0}};
  for (const auto& smp : samples) {
    const uuvsmc::verify::DofGains g{smp[0], smp[1], smp[2], smp[3], smp[4], 1.0};
    const exmap at = {{y.m, smp[0]}, {y.k1, smp[1]}, {y.k2, smp[2]}, {y.k3, smp[3]}, {y.k4, smp[4]}};
    const uuvsmc::Matrix3 cpi = uuvsmc::verify::Pi(g), cpi1 = uuvsmc::verify::Pi1(g), cpi2 = uuvsmc::verify::Pi2(g);
    const uuvsmc::verify::RowVector3 czeta = uuvsmc::verify::Zeta(g);
    const std::string tag = std::string(" at m=") + std::to_string(smp[0]) + ", k2=" + std::to_string(smp[2]);
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned j = 0; j < 3; ++j) {
        const std::string ij = std::string("(") + std::to_string(i) + "," + std::to_string(j) + ")";
        ledger.ExpectClose("code Pi" + ij + tag, cpi(i, j), uuvsmc_proofs::AsDouble(pi(i, j).subs(at)), 1e-14);
        ledger.ExpectClose("code Pi1" + ij + tag, cpi1(i, j), uuvsmc_proofs::AsDouble(pi1(i, j).subs(at)), 1e-14);
        ledger.ExpectClose("code Pi2" + ij + tag, cpi2(i, j), uuvsmc_proofs::AsDouble(pi2(i, j).subs(at)), 1e-14);
      }
    }
    ledger.ExpectClose("code zeta" + tag, czeta[0] + czeta[1] + czeta[2], -smp[1] - smp[2] + 2.0, 1e-15);
  }
  (void)z_sym;
  return ledger.ExitCode();
}
