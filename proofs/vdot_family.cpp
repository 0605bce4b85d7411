// Proof check for proofs/vdot_family.md: every valid split of V̇ along the reduced loop (44),
//   V̇ = −Ω ξᵀΠ₁(a,b,c)ξ − ξᵀΠ₂(a,b,c)ξ + Γ̇ ζξ,
//   Π₁(a,b,c) = Π₁ + a S₁₂ + b S₂₂ + c S₂₃,   Π₂(a,b,c) = Π₂ − 2a S₁₁ − (b/2) S₁₂ − c S₁₃,
// (i) holds for symbolic (a, b, c), m and both signs of s; (ii) the 12 entries of a pair (A, B) of symmetric
// matrices map onto 9 distinct monomials of (r, z), a linear map of rank 9, so its kernel has dimension 3 and is
// spanned by the three directions of (a, b, c): the family is every valid split; (iii) the closed-form member
// a = (m−1)/m k₁²k₂, b = −2k₁k₂², c = k₁k₂ gives Π₁ = k₁(μ wwᵀ + D), Π₂ = k₂(wwᵀ + D), μ = (m−1)/m,
// w = [k₁, k₂, −1], D = diag(k₃, k₄, 0), whose leading minors (and Π's) are polynomials with positive
// coefficients in k₁…k₄ and μ ∈ (0, 1) (m > 1); (iv) Ω^(−(2m−2)) = ξ₁², the step to Ω ≥ (λ_min(Π)/V)^(1/(2m−2)).
// The matrices are the templates of uuvsmc/verify/formulas.hpp (Pi, Pi1Family, Pi2Family, ClosedFormSplit) at
// symbolic arguments: the expressions certify mode evaluates in exact rationals.
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "proof_util.hpp"
#include "uuvsmc/verify/formulas.hpp"

using namespace GiNaC;
using uuvsmc_proofs::Ledger;
using uuvsmc_proofs::QuadraticForm;
using uuvsmc_proofs::SplitExponent;

namespace {

/// True when the expanded polynomial e is non-zero and every term has a positive rational coefficient.
bool PositiveCoefficients(const ex& e, const std::vector<ex>& vars) {
  const ex p = expand(e);
  if (p.is_zero()) return false;
  const ex terms = is_a<add>(p) ? p : lst{p};
  for (const ex& t : terms) {
    ex c = t;
    for (const ex& v : vars) {
      const int d = c.degree(v);
      c = c.coeff(v, d);
    }
    if (!is_a<numeric>(c) || !(ex_to<numeric>(c) > 0)) return false;
  }
  return true;
}

/// The numerator of e after normal(), with the sign of a positive-coefficient denominator (checked).
bool PositiveRational(const ex& e, const std::vector<ex>& vars) {
  const ex n = normal(e);
  const ex num = numer(n), den = denom(n);
  return PositiveCoefficients(num, vars) && PositiveCoefficients(den, vars);
}

}  // namespace

int main() {
  Ledger ledger;
  const possymbol m("m"), k1("k1"), k2("k2"), k3("k3"), k4("k4"), r("r"), big_p("P"), mu("mu");
  const realsymbol z("z"), gd("Gammadot"), a("a"), b("b"), c("c");
  namespace formulas = uuvsmc::verify::formulas;
  const formulas::ControllerGains<ex> gains{m, k1, k2, k3, k4};
  const matrix pi = uuvsmc_proofs::ToGinac(formulas::Pi(gains));  // [Paper, Eq. (45)]
  const formulas::SplitMultipliers<ex> abc{a, b, c};
  const matrix pi1 = uuvsmc_proofs::ToGinac(formulas::Pi1Family(gains, abc));
  const matrix pi2 = uuvsmc_proofs::ToGinac(formulas::Pi2Family(gains, abc));
  const std::array<ex, 3> zeta = formulas::Zeta(gains);

  // Generic pair (A, B) of symmetric matrices for the kernel computation.
  std::vector<ex> unknowns;
  matrix ga(3, 3), gb(3, 3);
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = i; j < 3; ++j) {
      const std::string ij = std::to_string(i) + std::to_string(j);
      const symbol sa(std::string("A") += ij), sb(std::string("B") += ij);
      ga(i, j) = ga(j, i) = sa;
      gb(i, j) = gb(j, i) = sb;
      unknowns.push_back(sa);
      unknowns.push_back(sb);
    }
  }
  std::vector<std::vector<ex>> rows;  // one linear equation in the 12 unknowns per monomial

  for (const int sigma : {1, -1}) {
    const std::string tag = sigma > 0 ? "s > 0" : "s < 0";
    // s = σ r^m, r = |s|^(1/m): ⌈s⌋^((m−1)/m) = σ r^(m−1), ⌈s⌋^((m−2)/m) = σ r^(m−2), Ω = r⁻¹.
    const ex s = sigma * pow(r, m);
    const ex xi1 = sigma * pow(r, m - 1);
    const ex sdot = -k1 * xi1 - k2 * s + z;                          // [Paper, Eq. (44)]
    const ex zdot = -k3 * sigma * pow(r, m - 2) - k4 * s + gd;       // [Paper, Eq. (44)]
    const ex v = QuadraticForm(pi, xi1, s, z);
    const ex vdot = v.diff(r) * sdot / s.diff(r) + v.diff(z) * zdot;  // chain rule through r
    const ex omega = pow(r, -1);
    SplitExponent split(r, m, big_p);
    // (i) the family identity for symbolic (a, b, c).
    const ex claimed = -omega * QuadraticForm(pi1, xi1, s, z) - QuadraticForm(pi2, xi1, s, z) +
                       gd * (zeta[0] * xi1 + zeta[1] * s + zeta[2] * z);
    ledger.ExpectZero("Vdot = -Omega xi^T Pi1(a,b,c) xi - xi^T Pi2(a,b,c) xi + Gammadot zeta xi, " + tag,
                      split(expand(vdot - claimed)));
    // (ii) the map (A, B) ↦ −Ω ξᵀAξ − ξᵀBξ as a Laurent polynomial in (P, r, z); times r⁴ it is a polynomial.
    const ex form = expand(pow(r, 4) * split(expand(-omega * QuadraticForm(ga, xi1, s, z) - QuadraticForm(gb, xi1, s, z))));
    int monomials = 0;
    for (int dz = 0; dz <= 2; ++dz) {
      const ex cz = form.coeff(z, dz);
      for (int dp = 0; dp <= 2; ++dp) {
        const ex cp = expand(cz).coeff(big_p, dp);
        for (int dr = 0; dr <= 8; ++dr) {
          const ex coef = expand(cp).coeff(r, dr);
          if (coef.is_zero()) continue;
          ++monomials;
          std::vector<ex> row;
          for (const ex& u : unknowns) row.push_back(coef.coeff(u, 1));
          rows.push_back(row);
        }
      }
    }
    ledger.ExpectZero("the 12 entries map onto 9 distinct monomials of (r, z), " + tag, numeric(monomials - 9));
  }
  matrix lin(static_cast<unsigned>(rows.size()), static_cast<unsigned>(unknowns.size()));
  for (unsigned i = 0; i < rows.size(); ++i) {
    for (unsigned j = 0; j < unknowns.size(); ++j) lin(i, j) = rows[i][j];
  }
  ledger.ExpectZero("rank of (A, B) -> monomial coefficients is 9 (both signs of s): kernel of dimension 3",
                    numeric(static_cast<int>(lin.rank()) - 9));
  // The three directions of (a, b, c) are independent kernel elements (identity (i) holds for every a, b, c), so
  // they span the kernel: the family is every valid split. Independence: the 12-vectors of ∂/∂a, ∂/∂b, ∂/∂c.
  matrix dirs(3, static_cast<unsigned>(unknowns.size()));
  for (unsigned k = 0; k < 3; ++k) {
    const ex par = k == 0 ? ex(a) : (k == 1 ? ex(b) : ex(c));
    unsigned j = 0;
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned jj = i; jj < 3; ++jj) {
        dirs(k, j++) = pi1(i, jj).diff(ex_to<symbol>(par));
        dirs(k, j++) = pi2(i, jj).diff(ex_to<symbol>(par));
      }
    }
  }
  ledger.ExpectZero("the directions of a, b, c are linearly independent", numeric(static_cast<int>(dirs.rank()) - 3));
  {
    // And they lie in the kernel of the monomial map.
    ex residual = 0;
    for (unsigned i = 0; i < lin.rows(); ++i) {
      for (unsigned k = 0; k < 3; ++k) {
        ex dot = 0;
        for (unsigned j = 0; j < unknowns.size(); ++j) dot += lin(i, j) * dirs(k, j);
        residual += pow(expand(dot), 2);
      }
    }
    ledger.ExpectZero("the directions of a, b, c are in the kernel", residual);
  }

  // (iii) The closed-form member.
  const formulas::SplitMultipliers<ex> star = formulas::ClosedFormSplit(gains);
  ledger.ExpectZero("code closed form a = (m-1)/m k1^2 k2", star.a - (m - 1) / m * k1 * k1 * k2);
  ledger.ExpectZero("code closed form b = -2 k1 k2^2", star.b + 2 * k1 * k2 * k2);
  ledger.ExpectZero("code closed form c = k1 k2", star.c - k1 * k2);
  const matrix p1s = uuvsmc_proofs::ToGinac(formulas::Pi1Family(gains, star));
  const matrix p2s = uuvsmc_proofs::ToGinac(formulas::Pi2Family(gains, star));
  const ex w[3] = {k1, k2, -1};
  const ex d[3] = {k3, k4, 0};
  const ex pd[3] = {m / (m - 1) * k3, k4, numeric(1, 2)};
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) {
      std::string ij = "(";
      ij += std::to_string(i);
      ij += ",";
      ij += std::to_string(j);
      ij += ")";
      const ex dij = i == j ? d[i] : ex(0);
      ledger.ExpectZero(std::string("Pi1* ") += ij + " = k1((m-1)/m w w^T + D)", p1s(i, j) - k1 * ((m - 1) / m * w[i] * w[j] + dij));
      ledger.ExpectZero(std::string("Pi2* ") += ij + " = k2(w w^T + D)", p2s(i, j) - k2 * (w[i] * w[j] + dij));
      ledger.ExpectZero(std::string("Pi ") += ij + " = w w^T/2 + diag(m/(m-1) k3, k4, 1/2)",
                        pi(i, j) - (w[i] * w[j] / 2 + (i == j ? pd[i] : ex(0))));
    }
  }
  // Leading minors, with m = 1/(1 − μ), μ = (m−1)/m ∈ (0, 1) for m > 1: polynomials (or ratios of polynomials) with
  // positive coefficients in k₁…k₄, μ, so positive for all positive gains and every m > 1.
  const exmap m_of_mu = {{m, 1 / (1 - mu)}};
  const std::vector<ex> vars = {k1, k2, k3, k4, mu};
  const std::vector<ex> vars_nu = {k1, k2, k3, k4, mu};
  auto minors = [](const matrix& x) {
    return std::array<ex, 3>{x(0, 0), x(0, 0) * x(1, 1) - x(0, 1) * x(1, 0), x.determinant()};
  };
  const std::array<ex, 3> m1 = minors(p1s), m2 = minors(p2s);
  const ex mm = (m - 1) / m;
  ledger.ExpectZero("Pi1* minor 1 = k1 (k3 + mu k1^2)", m1[0] - k1 * (k3 + mm * k1 * k1));
  ledger.ExpectZero("Pi1* minor 2 = k1^2 (k3 k4 + mu k1^2 k4 + mu k2^2 k3)",
                    m1[1] - k1 * k1 * (k3 * k4 + mm * k1 * k1 * k4 + mm * k2 * k2 * k3));
  ledger.ExpectZero("det Pi1* = mu k1^3 k3 k4", m1[2] - mm * k1 * k1 * k1 * k3 * k4);
  ledger.ExpectZero("Pi2* minor 1 = k2 (k3 + k1^2)", m2[0] - k2 * (k3 + k1 * k1));
  ledger.ExpectZero("Pi2* minor 2 = k2^2 (k3 k4 + k1^2 k4 + k2^2 k3)",
                    m2[1] - k2 * k2 * (k3 * k4 + k1 * k1 * k4 + k2 * k2 * k3));
  ledger.ExpectZero("det Pi2* = k2^3 k3 k4", m2[2] - k2 * k2 * k2 * k3 * k4);
  const std::array<ex, 3> mp = minors(pi);
  for (unsigned k = 0; k < 3; ++k) {
    const std::string n = std::to_string(k + 1) + " ";
    ledger.ExpectZero(std::string("Pi1* minor ") += n + "has positive coefficients in (k, mu)",
                      numeric(PositiveRational(m1[k].subs(m_of_mu), vars) ? 0 : 1));
    ledger.ExpectZero(std::string("Pi2* minor ") += n + "has positive coefficients in k", numeric(PositiveRational(m2[k], vars) ? 0 : 1));
    ledger.ExpectZero(std::string("Pi minor ") += n + "has positive coefficients in (k, mu)",
                      numeric(PositiveRational(mp[k].subs(m_of_mu), vars_nu) ? 0 : 1));
  }
  // The split of eq. (46) is the member (0, 0, 0).
  const matrix p10 = uuvsmc_proofs::ToGinac(formulas::Pi1Family(gains, formulas::SplitMultipliers<ex>{0, 0, 0}));
  const matrix p1paper = uuvsmc_proofs::ToGinac(formulas::Pi1(gains));
  ex diff0 = 0;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) diff0 += pow(p10(i, j) - p1paper(i, j), 2);
  }
  ledger.ExpectZero("(a, b, c) = 0 is the split of eq. (46)", diff0);

  // (iv) Ω^(−(2m−2)) = ξ₁² with Ω = r⁻¹, ξ₁ = ±r^(m−1): r^(2m−2) = (r^(m−1))².
  {
    SplitExponent split(r, m, big_p);
    ledger.ExpectZero("Omega^-(2m-2) = xi1^2", split(expand(pow(r, 2 * m - 2) - pow(pow(r, m - 1), 2))));
  }
  return ledger.ExitCode();
}
