// The exact verdicts of `verify` against an independent oracle, on random gain sets (docs/verification.md
// "Conventions", "Checks that cannot fail"): gains log-uniform over six decades (fixed seed), a third of them placed
// within 10⁻⁹ relative of a boundary. The oracle evaluates every rational check in GiNaC's exact rationals (CLN),
// on matrices written out here from docs/equations.md §5.2, §7.3–§7.4 (not through verify/formulas.hpp), and decides
// positive definiteness by Sylvester's leading minors by cofactor expansion (not the library's LDLᵀ). Every verdict
// must agree, no check's holds may disagree with its certificate, and the scale-free margins must have the
// verdict's sign away from rounding level.
#include <boost/test/unit_test.hpp>

#include <ginac/ginac.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

using GiNaC::numeric;
using uuvsmc::control::FstsmcGains;
using uuvsmc::observer::EshsmoGains;
using namespace uuvsmc::verify;

using N3 = std::array<std::array<numeric, 3>, 3>;
using N2 = std::array<std::array<numeric, 2>, 2>;

/// The exact value of a double in GiNaC, from exact::ToString's "p/q" (the brief's route: never from the double,
/// which GiNaC would turn into a float).
numeric FromText(double x) {
  const std::string s = exact::ToString(exact::FromDouble(x));
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) return numeric(s.c_str());
  return numeric(s.substr(0, slash).c_str()) / numeric(s.substr(slash + 1).c_str());
}

/// The same by a second route, frexp: x = f·2^e with f·2⁵³ an integer, assembled in GiNaC.
numeric FromFrexp(double x) {
  if (x == 0.0) return numeric(0);
  int e = 0;
  const double f = std::frexp(std::abs(x), &e);
  const auto mantissa = static_cast<long>(std::ldexp(f, 53));
  const numeric v = numeric(mantissa) * numeric(2).power(numeric(e - 53));
  return x < 0 ? numeric(-v) : v;
}

numeric Q(double x) {
  const numeric a = FromText(x);
  BOOST_REQUIRE_MESSAGE((a - FromFrexp(x)).is_zero(), "the two exact conversions of " << x << " differ");
  return a;
}

/// Sylvester by cofactor expansion: every leading principal minor > 0.
bool SylvesterPd(const N3& a) {
  const numeric d1 = a[0][0];
  const numeric d2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  const numeric d3 = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return d1.is_positive() && d2.is_positive() && d3.is_positive();
}
bool SylvesterPd(const N2& a) {
  return a[0][0].is_positive() && (a[0][0] * a[1][1] - a[0][1] * a[1][0]).is_positive();
}

// docs/equations.md §7.4, per DOF (k_j = K_j).
N3 OraclePi(const numeric& m, const numeric& k1, const numeric& k2, const numeric& k3, const numeric& k4) {
  const numeric h(1, 2);
  return {{{h * (2 * m / (m - 1) * k3 + k1 * k1), h * k1 * k2, -h * k1},
           {h * k1 * k2, h * (2 * k4 + k2 * k2), -h * k2},
           {-h * k1, -h * k2, numeric(1)}}};
}
N3 OraclePi1(const numeric& m, const numeric& k1, const numeric& k2, const numeric& k3, const numeric& k4) {
  const numeric a11 = k1 * (m * k3 + (m - 1) * k1 * k1) / m;
  const numeric a13 = -(m - 1) * k1 * k1 / m;
  const numeric a22 = k1 * ((3 * m - 1) * k2 * k2 + m * k4) / m;
  const numeric a23 = -(2 * m - 1) * k1 * k2 / m;
  const numeric a33 = (m - 1) * k1 / m;
  return {{{a11, numeric(0), a13}, {numeric(0), a22, a23}, {a13, a23, a33}}};
}
N3 OraclePi2(const numeric& m, const numeric& k1, const numeric& k2, const numeric& k3, const numeric& k4) {
  return {{{k2 * (k3 + (3 * m - 2) / m * k1 * k1), numeric(0), numeric(0)},
           {numeric(0), k2 * (k2 * k2 + k4), -k2 * k2},
           {numeric(0), -k2 * k2, k2}}};
}

/// AᵀP + PA + R of 2×2 matrices, every entry 0?
bool LyapunovIdentity(const N2& a, const N2& p, const N2& r) {
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      numeric s = r[i][j];
      for (int k = 0; k < 2; ++k) s += a[k][i] * p[k][j] + p[i][k] * a[k][j];
      if (!s.is_zero()) return false;
    }
  }
  return true;
}

/// log-uniform over [10⁻³, 10³].
double LogUniform(std::mt19937_64& rng) { return std::pow(10.0, std::uniform_real_distribution<double>(-3.0, 3.0)(rng)); }

/// ±10⁻⁹ relative, the sign at random.
double Nudge(std::mt19937_64& rng) { return (rng() % 2 == 0 ? 1.0 : -1.0) * 1e-9; }

struct Tally {
  std::map<std::string, std::array<int, 2>> outcomes;  // id → {fails, holds}
  int compared{0};
  void Add(const std::string& id, bool holds) {
    ++outcomes[id][holds ? 1 : 0];
    ++compared;
  }
};

const Check& Get(const std::vector<Check>& checks, const std::string& id, std::optional<int> dof = std::nullopt) {
  const Check* c = FindCheck(checks, id, dof);
  BOOST_REQUIRE_MESSAGE(c != nullptr, "missing " << id);
  return *c;
}

/// No check's holds disagrees with its certificate: certified verdicts are exact or settled enclosures, and an
/// open or undefined one never holds.
void ExpectHoldsMatchesCertificate(const std::vector<Check>& checks) {
  for (const Check& c : checks) {
    BOOST_TEST((c.certificate != Certificate::kDisagree), c.id);
    if (c.certificate == Certificate::kUndecided || c.certificate == Certificate::kNotApplicable) {
      BOOST_TEST(!c.holds, c.id);
    }
  }
}

/// The exact verdict of a rational check: certificate exact, holds as the oracle says.
void ExpectExact(const Check& c, bool oracle, Tally* tally) {
  BOOST_TEST((c.certificate == Certificate::kExact), c.id << " dof " << c.dof.value_or(-1));
  BOOST_TEST(c.holds == oracle, c.id << " dof " << c.dof.value_or(-1) << " value " << c.value);
  tally->Add(c.id, oracle);
}

/// Away from rounding level the scale-free margin has the verdict's sign; the relative inequality margins are
/// computed exactly and rounded once, so theirs always does.
void ExpectMarginSign(const Check& c, double rounding_level) {
  if (std::isfinite(c.margin) && std::abs(c.margin) > rounding_level) {
    BOOST_TEST((c.margin > 0.0) == c.holds, c.id << " dof " << c.dof.value_or(-1) << " margin " << c.margin);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_exact_oracle)

BOOST_AUTO_TEST_CASE(controller_verdicts_agree_with_a_ginac_oracle_on_random_and_boundary_gains) {
  std::mt19937_64 rng(20240241);  // fixed seed
  VerifyOptions o;
  o.simulate_bounds = false;
  o.scope = VerifyScope::kController;
  Tally tally;
  int near_boundary = 0;
  constexpr int kSets = 300;
  for (int set = 0; set < kSets; ++set) {
    FstsmcGains g;
    g.m = 6.0 - 4.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);  // (2, 6]
    for (int i = 0; i < 6; ++i) {
      g.C[i] = LogUniform(rng);
      g.K1[i] = LogUniform(rng);
      g.K2[i] = LogUniform(rng);
      g.K3[i] = LogUniform(rng);
      g.K4[i] = LogUniform(rng);
    }
    const bool boundary = set % 3 == 0;
    std::array<double, 6> side{};
    if (boundary) {
      // K₄ on the gain condition m²K₃K₄ = K₂²[m³K₃/(m−1) + (2m−1)²K₁²] (docs/equations.md §7.4), moved ±10⁻⁹.
      for (int i = 0; i < 6; ++i) {
        const double m = g.m, k1 = g.K1[i], k2 = g.K2[i], k3 = g.K3[i];
        const double k4_star = k2 * k2 * (m * m * m * k3 / (m - 1.0) + (2.0 * m - 1.0) * (2.0 * m - 1.0) * k1 * k1) /
                               (m * m * k3);
        side[i] = Nudge(rng);
        g.K4[i] = k4_star * (1.0 + side[i]);
      }
      ++near_boundary;
    }
    const std::vector<Check> c = VerifyGains(g, EshsmoGains{}, o);
    ExpectHoldsMatchesCertificate(c);
    const numeric m = Q(g.m);
    ExpectExact(Get(c, "controller.m_gt_2"), m > 2, &tally);
    const numeric a3 = (2 * m - 3) / (2 * m - 2);
    ExpectExact(Get(c, "lemma4.exponent_range_corrected"), a3 > numeric(1, 2) && a3 < 1, &tally);
    ExpectExact(Get(c, "lemma4.exponent_range"), a3 > 0 && a3 < numeric(1, 2), &tally);
    for (int i = 0; i < 6; ++i) {
      const numeric k1 = Q(g.K1[i]), k2 = Q(g.K2[i]), k3 = Q(g.K3[i]), k4 = Q(g.K4[i]), cs = Q(g.C[i]);
      const bool pi = SylvesterPd(OraclePi(m, k1, k2, k3, k4));
      const bool pi1 = SylvesterPd(OraclePi1(m, k1, k2, k3, k4));
      const bool pi2 = SylvesterPd(OraclePi2(m, k1, k2, k3, k4));
      const numeric cond = m * m * k3 * k4 - k2 * k2 * (m * m * m * k3 / (m - 1) + (2 * m - 1) * (2 * m - 1) * k1 * k1);
      const numeric printed = -(m * m * m * k3 / (m - 1) + (4 * m * m - 4 * m + 1) * k1 * k1) + m * m * k3 * k4 * k2 * k2;
      ExpectExact(Get(c, "controller.gains_positive", i),
                  cs.is_positive() && k1.is_positive() && k2.is_positive() && k3.is_positive() && k4.is_positive(),
                  &tally);
      ExpectExact(Get(c, "controller.Pi_pd", i), pi, &tally);
      ExpectExact(Get(c, "controller.Pi1_pd", i), pi1, &tally);
      ExpectExact(Get(c, "controller.Pi2_pd", i), pi2, &tally);
      ExpectExact(Get(c, "controller.gain_condition", i), cond.is_positive(), &tally);
      ExpectExact(Get(c, "controller.paper_inequality", i), printed.is_positive(), &tally);
      BOOST_REQUIRE(pi);  // positive gains: b₃'s sign is λ_min(Π₁)'s, c₃'s λ_min(Π₂)'s, d₃'s Y's
      ExpectExact(Get(c, "lemma4.b_pos", i), pi1, &tally);
      ExpectExact(Get(c, "lemma4.c_pos", i), pi2, &tally);
      ExpectExact(Get(c, "lemma4.d_pos", i), Q(o.assumptions.gamma_dot_bound).is_positive(), &tally);
      // det Π₁ = K₁³(m−1)/m³ × condition (proofs/det_pi1.md): Π₁ ≻ 0 ⇔ the condition, for positive gains.
      BOOST_TEST(pi1 == cond.is_positive());
      if (boundary) {
        // The side of the boundary the gains were moved to (10⁻⁹ relative ≫ the 10⁻¹⁶ of computing K₄*).
        BOOST_TEST(cond.is_positive() == (side[i] > 0.0));
      }
      for (const char* id : {"controller.gain_condition", "controller.paper_inequality"}) {
        ExpectMarginSign(Get(c, id, i), 0.0);
      }
      for (const char* id : {"controller.Pi_pd", "controller.Pi1_pd", "controller.Pi2_pd"}) {
        ExpectMarginSign(Get(c, id, i), 1e-12);
      }
    }
  }
  BOOST_TEST(near_boundary == kSets / 3);
  BOOST_TEST(tally.compared == kSets * (3 + 6 * 9));
  // The sample is not trivial: the conditions that can fail both hold and fail in it.
  for (const char* id : {"controller.Pi1_pd", "controller.gain_condition", "controller.paper_inequality",
                         "lemma4.b_pos"}) {
    BOOST_TEST(tally.outcomes[id][0] > 50, id << " fails " << tally.outcomes[id][0]);
    BOOST_TEST(tally.outcomes[id][1] > 50, id << " holds " << tally.outcomes[id][1]);
  }
  // The checks the catalogue marks "always" hold for every admissible gain set of the sample.
  for (const char* id : {"controller.m_gt_2", "controller.gains_positive", "controller.Pi_pd", "controller.Pi2_pd",
                         "lemma4.exponent_range_corrected", "lemma4.c_pos"}) {
    BOOST_TEST(tally.outcomes[id][0] == 0, id);
  }
}

BOOST_AUTO_TEST_CASE(observer_verdicts_agree_with_a_ginac_oracle_on_random_and_boundary_gains, *boost::unit_test::label("slow")) {
  std::mt19937_64 rng(20240242);
  Tally tally;
  constexpr int kSets = 60;
  for (int set = 0; set < kSets; ++set) {
    EshsmoGains og;
    og.l1 = LogUniform(rng);
    og.l2 = LogUniform(rng);
    og.beta1 = LogUniform(rng);
    og.beta2 = LogUniform(rng);
    og.beta3 = LogUniform(rng);
    VerifyOptions o;
    o.simulate_bounds = false;
    o.assumptions.weights = LyapunovWeights{LogUniform(rng), LogUniform(rng)};
    o.assumptions.lipschitz = LogUniform(rng);
    o.assumptions.e2_bound_assumed = LogUniform(rng);
    const bool boundary = set % 3 == 0;
    if (boundary) {
      // b₁ = 2(l₁ − L_k), c₁ with the assumed ē ∝ β₁ − ē, and the printed M′₁₁ = derived ⇔ β₂ = β₃: each ±10⁻⁹.
      o.assumptions.lipschitz = og.l1 * (1.0 + Nudge(rng));
      o.assumptions.e2_bound_assumed = og.beta1 * (1.0 + Nudge(rng));
      og.beta3 = set % 2 == 0 ? og.beta2 : og.beta2 * (1.0 + Nudge(rng));
    }
    const std::vector<Check> c = VerifyGains(FstsmcGains{}, og, o);
    ExpectHoldsMatchesCertificate(c);
    const numeric l1 = Q(og.l1), l2 = Q(og.l2), b1 = Q(og.beta1), b2 = Q(og.beta2), b3 = Q(og.beta3);
    const numeric lam1 = Q(o.assumptions.weights.lambda1), lam2 = Q(o.assumptions.weights.lambda2);
    // docs/equations.md §5.2 / (15): P of one channel, Ā = [−l₁ 1; −l₂ 0], ĀᵀP + PĀ = −Λ.
    const N2 p{{{(lam1 + l2 * lam2) / (2 * l1), -lam2 / 2},
                {-lam2 / 2, lam1 / (2 * l1 * l2) + lam2 / (2 * l1) + l1 * lam2 / (2 * l2)}}};
    const N2 abar{{{-l1, numeric(1)}, {-l2, numeric(0)}}};
    const N2 lam{{{lam1, numeric(0)}, {numeric(0), lam2}}};
    // §7.3: μ₁ = β₂/β₁, μ₂ = β₃/β₁, A′, P′₁, P′₂, M′.
    const numeric mu1 = b2 / b1, mu2 = b3 / b1;
    const N2 ap{{{-mu1, numeric(1)}, {-mu2, numeric(0)}}};
    const N2 p1{{{mu1 * mu1 / 2 + mu2, -mu1 / 2}, {-mu1 / 2, numeric(1)}}};
    const N2 p2{{{mu1 * mu1 * mu1 + mu1 * mu2, -mu1 * mu1}, {-mu1 * mu1, mu1}}};
    ExpectExact(Get(c, "observer.hurwitz"), l1.is_positive() && l2.is_positive(), &tally);
    ExpectExact(Get(c, "observer.Lambda_pd"), lam1.is_positive() && lam2.is_positive(), &tally);
    ExpectExact(Get(c, "observer.P_lyapunov"), LyapunovIdentity(abar, p, lam), &tally);
    ExpectExact(Get(c, "observer.P_pd"), SylvesterPd(p), &tally);
    ExpectExact(Get(c, "observer.b1_pos"), l1 > Q(o.assumptions.lipschitz), &tally);
    ExpectExact(Get(c, "observer.c1_pos_assumed_e2"), b1 > Q(o.assumptions.e2_bound_assumed), &tally);
    ExpectExact(Get(c, "observer.P1prime_pd"), SylvesterPd(p1), &tally);
    ExpectExact(Get(c, "observer.P2prime_pd"), SylvesterPd(p2), &tally);
    ExpectExact(Get(c, "observer.P2prime_identity"), LyapunovIdentity(ap, p1, p2), &tally);
    ExpectExact(Get(c, "observer.Mprime_printed"), (2 * mu2 + mu2 * mu2 - (mu1 * mu1 + 2 * mu2)).is_zero(), &tally);
    ExpectExact(Get(c, "observer.c2_pos"), Q(o.assumptions.xdot2_bound).is_positive(), &tally);
    for (const char* id : {"observer.b1_pos", "observer.c1_pos_assumed_e2"}) ExpectMarginSign(Get(c, id), 0.0);
    for (const char* id : {"observer.P_pd", "observer.P1prime_pd", "observer.P2prime_pd"}) {
      ExpectMarginSign(Get(c, id), 1e-12);
    }
    // Identities: margin 0 exactly when they hold.
    BOOST_TEST(Get(c, "observer.P_lyapunov").margin == 0.0);
    BOOST_TEST(Get(c, "observer.P2prime_identity").margin == 0.0);
    // The checks left on intervals (√ of λ(P)) have a settled or undecided certificate, never exact.
    for (const char* id : {"observer.b0_pos", "observer.b0_pos_as_printed", "observer.c0_pos"}) {
      BOOST_TEST((Get(c, id).certificate != Certificate::kExact), id);
    }
  }
  BOOST_TEST(tally.compared == kSets * 11);
  for (const char* id : {"observer.b1_pos", "observer.c1_pos_assumed_e2", "observer.Mprime_printed"}) {
    BOOST_TEST(tally.outcomes[id][0] > 5, id << " fails " << tally.outcomes[id][0]);
    BOOST_TEST(tally.outcomes[id][1] > 5, id << " holds " << tally.outcomes[id][1]);
  }
  for (const char* id : {"observer.hurwitz", "observer.Lambda_pd", "observer.P_lyapunov", "observer.P_pd",
                         "observer.P1prime_pd", "observer.P2prime_pd", "observer.P2prime_identity"}) {
    BOOST_TEST(tally.outcomes[id][0] == 0, id);
  }
}

BOOST_AUTO_TEST_SUITE_END()
