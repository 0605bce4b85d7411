// Every check of VerifyGains against values worked out by hand for the paper's gains (docs/equations.md §5.2, §7), for
// gain sets just inside and just outside each condition, the two counterexamples to the inequality printed after
// (41), and a boundary case that interval arithmetic cannot settle.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/verify.hpp"
#include "verify_test_helpers.hpp"

namespace {

using namespace uuvsmc::verify;
using uuvsmc::control::FstsmcGains;
using uuvsmc::observer::EshsmoGains;
using uuvsmc_verify_test::HandPi;
using uuvsmc_verify_test::HandPi1;
using uuvsmc_verify_test::HandPi2;
using uuvsmc_verify_test::SymmetricEigenvalues3;

// Hand values are closed forms evaluated in double; the library reaches them through Eigen's eigen solvers and
// a different order of operations: agreement to 1e-9 relative is far above round-off for these well-scaled
// quantities and far below any formula error.
constexpr double kRelTol = 1e-9;
// Just inside / outside: gains moved by this relative amount from a boundary.
constexpr double kNudge = 1e-6;

bool Close(double a, double b, double rel = kRelTol) {
  return std::abs(a - b) <= rel * std::max(std::abs(b), 1e-300);
}

VerifyOptions Options() {
  VerifyOptions o;
  o.simulate_bounds = false;
  return o;
}

/// A copy, so that a check of a temporary VerifyGains result outlives it.
Check Get(const std::vector<Check>& checks, const std::string& id, std::optional<int> dof = std::nullopt) {
  const Check* c = FindCheck(checks, id, dof);
  BOOST_REQUIRE_MESSAGE(c != nullptr, "missing check " << id);
  return *c;
}

FstsmcGains Uniform(double m, double k1, double k2, double k3, double k4) {
  FstsmcGains g;
  g.m = m;
  g.K1.setConstant(k1);
  g.K2.setConstant(k2);
  g.K3.setConstant(k3);
  g.K4.setConstant(k4);
  return g;
}

double MinEig3(const uuvsmc_verify_test::Sym3& a) { return SymmetricEigenvalues3(a)[0]; }

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_checks)

BOOST_AUTO_TEST_CASE(paper_gains_observer_checks_by_hand) {
  const VerifyOptions o = Options();
  const std::vector<Check> c = VerifyGains(FstsmcGains{}, EshsmoGains{}, o);
  const double lk = o.assumptions.lipschitz, md = o.assumptions.xdot2_bound;
  // Ā: s² + 10s + 1 = 0 ⇒ s = −5 ± √24; margin = 5 − √24.
  BOOST_TEST(Get(c, "observer.hurwitz").holds);
  BOOST_TEST(Close(Get(c, "observer.hurwitz").margin, 5.0 - std::sqrt(24.0), 1e-8));
  BOOST_TEST(Get(c, "observer.Lambda_pd").margin == 1.0);
  // (15) against the Kronecker solve.
  BOOST_TEST(Get(c, "observer.P_lyapunov").holds);
  BOOST_TEST(Get(c, "observer.P_lyapunov").value < 1e-12);
  // P_ch = [0.1 −0.5; −0.5 5.1]: eigenvalues 2.6 ∓ √6.5.
  const double pmin = 2.6 - std::sqrt(6.5), pmax = 2.6 + std::sqrt(6.5);
  BOOST_TEST(Close(Get(c, "observer.P_pd").margin, pmin));
  // b₀ = (λ_min(Λ) − 2‖P‖L_k)/λ_max(P); as printed with ‖P‖_F = √(12 · 26.52) and √L_k.
  BOOST_TEST(!Get(c, "observer.b0_pos").holds);
  BOOST_TEST(Close(Get(c, "observer.b0_pos").margin, (1.0 - 2.0 * pmax * lk) / pmax));
  BOOST_TEST(Close(Get(c, "observer.b0_pos_as_printed").margin,
                   (1.0 - 2.0 * std::sqrt(12.0 * 26.52) * std::sqrt(lk)) / pmax));
  // ‖B̄₁‖ with |p₁₂| = ½, p₂₂ = 5.1, W = 1: per channel (2·½·30, 2·½·2 + 2·5.1·30) = (30, 308).
  const double b1n = std::sqrt(12.0 * (30.0 * 30.0 + 308.0 * 308.0));
  BOOST_TEST(Close(Get(c, "observer.c0_pos").value, (2.0 * md * pmax + b1n) / std::sqrt(pmin)));
  BOOST_TEST(Close(Get(c, "observer.b1_pos").margin, 2.0 * (10.0 - lk)));
  const Check& c1 = Get(c, "observer.c1_pos");
  BOOST_TEST(!c1.holds);
  BOOST_TEST(std::isnan(c1.margin));
  BOOST_TEST((c1.certificate == Certificate::kNotApplicable));
  BOOST_TEST(Close(Get(c, "observer.c1_pos_assumed_e2").margin, 2.0 * std::sqrt(0.1) * (2.0 - 0.26)));
  // P′₁ = [55 −5; −5 1]: 28 ∓ √754; P′₂ = [1050 −100; −100 10]: 530 ∓ √280400.
  BOOST_TEST(Close(Get(c, "observer.P1prime_pd").margin, 28.0 - std::sqrt(754.0), 1e-8));
  BOOST_TEST(Close(Get(c, "observer.P2prime_pd").margin, 530.0 - std::sqrt(280400.0), 1e-7));
  BOOST_TEST(Get(c, "observer.P2prime_identity").holds);
  BOOST_TEST(Get(c, "observer.Mprime_printed").value == 35.0 - 110.0);
  BOOST_TEST(!Get(c, "observer.Mprime_printed").holds);
  BOOST_TEST(Close(Get(c, "observer.c2_pos").value, md * std::hypot(110.0, 10.0) / std::sqrt(28.0 - std::sqrt(754.0)),
                   1e-8));
  BOOST_TEST(!Get(c, "lemma2.negativity_as_stated").holds);
}

BOOST_AUTO_TEST_CASE(paper_gains_controller_checks_by_hand) {
  const VerifyOptions o = Options();
  const std::vector<Check> c = VerifyGains(FstsmcGains{}, EshsmoGains{}, o);
  BOOST_TEST(Get(c, "controller.m_gt_2").margin == 1.0);
  for (int dof = 0; dof < 6; ++dof) {
    const double k2 = dof < 3 ? 0.01 : 100.0;
    const auto pi = HandPi(3.0, 0.5, k2, 1e-3, 1e-3);
    auto pi_e = SymmetricEigenvalues3(pi);
    pi_e[0] = uuvsmc_verify_test::SmallestEigenvalueAccurate(pi);
    const double pi1_min = MinEig3(HandPi1(3.0, 0.5, k2, 1e-3, 1e-3));
    const double pi2_min = uuvsmc_verify_test::SmallestEigenvalueAccurate(HandPi2(3.0, 0.5, k2, 1e-3, 1e-3));
    BOOST_TEST(Get(c, "controller.gains_positive", dof).margin == 1e-3);
    BOOST_TEST(Close(Get(c, "controller.Pi_pd", dof).margin, pi_e[0], 1e-7));
    BOOST_TEST(Get(c, "controller.Pi_pd", dof).holds);
    BOOST_TEST(Close(Get(c, "controller.Pi1_pd", dof).margin, pi1_min, 1e-7));
    BOOST_TEST(!Get(c, "controller.Pi1_pd", dof).holds);
    BOOST_TEST(Close(Get(c, "controller.Pi2_pd", dof).margin, pi2_min, 1e-6));
    BOOST_TEST(Get(c, "controller.Pi2_pd", dof).holds);
    // Condition 9·10⁻⁶ − K₂²(0.0135 + 6.25) and the printed −6.2635 + 9·10⁻⁶ K₂².
    BOOST_TEST(Close(Get(c, "controller.gain_condition", dof).margin, 9e-6 - k2 * k2 * 6.2635));
    BOOST_TEST(!Get(c, "controller.gain_condition", dof).holds);
    BOOST_TEST(Close(Get(c, "controller.paper_inequality", dof).margin, -6.2635 + 9e-6 * k2 * k2));
    BOOST_TEST(!Get(c, "controller.paper_inequality", dof).holds);
    // b₃ = λ_min(Π)^(1/4) λ_min(Π₁)/λ_max(Π) (m = 3), c₃ = λ_min(Π₂)/λ_max(Π), d₃ = Y‖ζ‖/√λ_min(Π).
    BOOST_TEST(Close(Get(c, "lemma4.b_pos", dof).margin, std::pow(pi_e[0], 0.25) * pi1_min / pi_e[2], 1e-6));
    BOOST_TEST(!Get(c, "lemma4.b_pos", dof).holds);
    BOOST_TEST(Close(Get(c, "lemma4.c_pos", dof).margin, pi2_min / pi_e[2], 1e-6));
    BOOST_TEST(Get(c, "lemma4.c_pos", dof).holds);
    BOOST_TEST(Close(Get(c, "lemma4.d_pos", dof).value,
                     o.assumptions.gamma_dot_bound * std::sqrt(0.25 + k2 * k2 + 4.0) / std::sqrt(pi_e[0]), 1e-7));
  }
  BOOST_TEST(Close(Get(c, "controller.eq50_lower_bound").value, std::sqrt(6.0)));
  BOOST_TEST(!Get(c, "controller.eq50_lower_bound").holds);
  BOOST_TEST(Get(c, "lemma4.exponent_range").value == 0.75);
  BOOST_TEST(Get(c, "lemma4.exponent_range").margin == -0.25);
  BOOST_TEST(!Get(c, "lemma4.exponent_range").holds);
  BOOST_TEST(Get(c, "lemma4.exponent_range_corrected").margin == 0.25);
  BOOST_TEST(Get(c, "lemma4.exponent_range_corrected").holds);
}

BOOST_AUTO_TEST_CASE(paper_gains_required_flags_certificates_and_summary) {
  const VerifyReport r = RunVerification(FstsmcGains{}, EshsmoGains{}, Options());
  const std::set<std::string> record = {"observer.b0_pos_as_printed", "observer.c1_pos_assumed_e2",
                                        "observer.Mprime_printed",     "observer.c2_pos",
                                        "lemma2.negativity_as_stated", "controller.paper_inequality",
                                        "controller.eq50_lower_bound", "lemma4.exponent_range",
                                        "lemma4.d_pos"};
  const std::set<std::string> must_exist = {"observer.hurwitz",     "observer.P_pd",        "observer.P1prime_pd",
                                            "observer.P2prime_pd",  "controller.m_gt_2",    "controller.Pi_pd",
                                            "controller.Pi1_pd",    "controller.Pi2_pd",    "controller.paper_inequality",
                                            "lemma4.exponent_range"};
  std::set<std::string> ids;
  for (const Check& ch : r.checks) {
    ids.insert(ch.id);
    BOOST_TEST(ch.required == (record.count(ch.id) == 0), ch.id);
    // Every verdict except the undefined c₁ is settled by the interval re-check and agrees.
    if (ch.id != "observer.c1_pos") BOOST_TEST(ch.certified(), ch.id << " " << ToString(ch.certificate));
    if (ch.dof) BOOST_TEST((*ch.dof >= 0 && *ch.dof < 6));
  }
  for (const std::string& id : must_exist) BOOST_TEST(ids.count(id) == 1, id);
  BOOST_TEST(!r.all_hold);
  BOOST_TEST(!r.theorem1_hold);
  BOOST_TEST(!r.theorem2_hold);
  int per_dof = 0;
  for (const Check& ch : r.checks) per_dof += ch.id == "controller.Pi1_pd";
  BOOST_TEST(per_dof == 6);
}

BOOST_AUTO_TEST_CASE(pi1_and_gain_condition_just_inside_and_outside) {
  // K₄ threshold for m = 3, K₁ = ½, K₂ = 0.01, K₃ = 10⁻³: K₂²(13.5K₃ + 25K₁²)/(9K₃) = 6.2635·10⁻⁴/9·10⁻³.
  const double k4_star = 6.2635e-4 / 9e-3;
  for (const double sign : {1.0, -1.0}) {
    const FstsmcGains g = Uniform(3.0, 0.5, 0.01, 1e-3, k4_star * (1.0 + sign * kNudge));
    const std::vector<Check> c = VerifyGains(g, EshsmoGains{}, Options());
    const Check& cond = Get(c, "controller.gain_condition", 0);
    const Check& pd = Get(c, "controller.Pi1_pd", 0);
    BOOST_TEST(cond.holds == (sign > 0));
    BOOST_TEST(pd.holds == (sign > 0));
    BOOST_TEST(Close(cond.margin, 9e-3 * k4_star * sign * kNudge, 1e-6));
    BOOST_TEST(cond.certified());
    BOOST_TEST(pd.certified());
    BOOST_TEST(Close(pd.margin, MinEig3(HandPi1(3.0, 0.5, 0.01, 1e-3, k4_star * (1.0 + sign * kNudge))), 1e-5));
    BOOST_TEST(Get(c, "lemma4.b_pos", 0).holds == (sign > 0));
  }
}

BOOST_AUTO_TEST_CASE(printed_inequality_counterexamples_in_both_directions) {
  // (a) Holds while Π₁ is indefinite: m = 3, K₁ = ½, K₂ = 10, K₃ = K₄ = 1.
  //     printed = −(13.5 + 6.25) + 9·100 = 880.25 > 0; condition = 9 − 100·19.75 = −1966 < 0.
  {
    const std::vector<Check> c = VerifyGains(Uniform(3.0, 0.5, 10.0, 1.0, 1.0), EshsmoGains{}, Options());
    BOOST_TEST(Close(Get(c, "controller.paper_inequality", 2).value, 880.25));
    BOOST_TEST(Get(c, "controller.paper_inequality", 2).holds);
    BOOST_TEST(Close(Get(c, "controller.gain_condition", 2).value, -1966.0));
    BOOST_TEST(!Get(c, "controller.Pi1_pd", 2).holds);
    BOOST_TEST(MinEig3(HandPi1(3.0, 0.5, 10.0, 1.0, 1.0)) < 0.0);
    BOOST_TEST(Get(c, "controller.Pi1_pd", 2).certified());
  }
  // (b) Fails while Π₁ is positive definite: K₂ = 0.1: printed = −19.75 + 0.09 = −19.66; condition = 9 − 0.1975.
  {
    const std::vector<Check> c = VerifyGains(Uniform(3.0, 0.5, 0.1, 1.0, 1.0), EshsmoGains{}, Options());
    BOOST_TEST(Close(Get(c, "controller.paper_inequality", 4).value, -19.66));
    BOOST_TEST(!Get(c, "controller.paper_inequality", 4).holds);
    BOOST_TEST(Close(Get(c, "controller.gain_condition", 4).value, 8.8025));
    BOOST_TEST(Get(c, "controller.Pi1_pd", 4).holds);
    BOOST_TEST(MinEig3(HandPi1(3.0, 0.5, 0.1, 1.0, 1.0)) > 0.0);
    BOOST_TEST(Get(c, "controller.Pi1_pd", 4).certified());
  }
}

BOOST_AUTO_TEST_CASE(other_conditions_just_inside_and_outside) {
  const VerifyOptions o = Options();
  for (const double sign : {1.0, -1.0}) {
    const bool inside = sign > 0;
    // Ā Hurwitz at l₂ = ±10⁻⁶: slow root of s² + 10s + l₂ ≈ −l₂/10, margin ≈ ±10⁻⁷.
    {
      EshsmoGains og;
      og.l2 = sign * 1e-6;
      const Check& h = Get(VerifyGains(FstsmcGains{}, og, o), "observer.hurwitz");
      BOOST_TEST(h.holds == inside);
      BOOST_TEST(Close(h.margin, sign * 1e-7, 1e-4));
      BOOST_TEST(h.certified());
    }
    // b₀ > 0 at L_k = λ_min(Λ)/(2λ_max(P))(1 ∓ ν).
    {
      VerifyOptions oo = o;
      oo.assumptions.lipschitz = 1.0 / (2.0 * (2.6 + std::sqrt(6.5))) * (1.0 - sign * kNudge);
      const Check& b0 = Get(VerifyGains(FstsmcGains{}, EshsmoGains{}, oo), "observer.b0_pos");
      BOOST_TEST(b0.holds == inside);
      BOOST_TEST(b0.certified());
    }
    // b₁ > 0 at L_k = l₁(1 ∓ ν): margin 2(l₁ − L_k) = ±2·10·ν.
    {
      VerifyOptions oo = o;
      oo.assumptions.lipschitz = 10.0 * (1.0 - sign * kNudge);
      const Check& b1 = Get(VerifyGains(FstsmcGains{}, EshsmoGains{}, oo), "observer.b1_pos");
      BOOST_TEST(b1.holds == inside);
      BOOST_TEST(Close(b1.margin, sign * 20.0 * kNudge, 1e-6));
      BOOST_TEST(b1.certified());
    }
    // c₁ with the assumed ē at β₁ = ē(1 ± ν).
    {
      EshsmoGains og;
      og.beta1 = 0.26 * (1.0 + sign * kNudge);
      const Check& c1 = Get(VerifyGains(FstsmcGains{}, og, o), "observer.c1_pos_assumed_e2");
      BOOST_TEST(c1.holds == inside);
      BOOST_TEST(c1.certified());
    }
    // P′₂ ≻ 0 ⇔ μ₂ > 0 (det P′₂ = μ₁²μ₂): β₃ = ±ν.
    {
      EshsmoGains og;
      og.beta3 = sign * kNudge;
      const Check& p2 = Get(VerifyGains(FstsmcGains{}, og, o), "observer.P2prime_pd");
      BOOST_TEST(p2.holds == inside);
      BOOST_TEST(p2.certified());
    }
    // P′₁ ≻ 0 ⇔ μ₁²/4 + μ₂ > 0: β₃ = β₁(−μ₁²/4)(1 ∓ ν) with μ₁ = 10.
    {
      EshsmoGains og;
      og.beta3 = -25.0 * og.beta1 * (1.0 - sign * kNudge);
      const Check& p1 = Get(VerifyGains(FstsmcGains{}, og, o), "observer.P1prime_pd");
      BOOST_TEST(p1.holds == inside);
      BOOST_TEST(p1.certified());
    }
    // Π ≻ 0 for m = 3, K₁ = ½, K₂ = K₃ = 1 ⇔ det Π > 0 ⇔ 2·¼K₄ + 3 + 12K₄ > 0 ⇔ K₄ > −0.24 (the leading minors
    // 0.5(3 + ¼) and ½(1.5(2K₄ + 1) + ¼K₄) stay positive there).
    {
      const Check& pi = Get(VerifyGains(Uniform(3.0, 0.5, 1.0, 1.0, -0.24 * (1.0 - sign * kNudge)), EshsmoGains{}, o),
                            "controller.Pi_pd", 1);
      BOOST_TEST(pi.holds == inside);
      BOOST_TEST(pi.certified());
      BOOST_TEST(Close(pi.margin, MinEig3(HandPi(3.0, 0.5, 1.0, 1.0, -0.24 * (1.0 - sign * kNudge))), 1e-4));
    }
    // Π₂ ≻ 0 ⇔ K₄ > 0 (det Π₂ = Π₂₁₁K₂²K₄) for positive K₁, K₂, K₃.
    {
      const std::vector<Check> c = VerifyGains(Uniform(3.0, 0.5, 1.0, 1.0, sign * kNudge), EshsmoGains{}, o);
      BOOST_TEST(Get(c, "controller.Pi2_pd", 3).holds == inside);
      BOOST_TEST(Get(c, "controller.Pi2_pd", 3).certified());
      BOOST_TEST(Get(c, "lemma4.c_pos", 3).holds == inside);
      BOOST_TEST(Get(c, "controller.gains_positive", 3).holds == inside);
    }
    // m > 2 and ½ < a₃ < 1 at m = 2 ± ν (a₃ = ½ at m = 2).
    {
      FstsmcGains g;
      g.m = 2.0 + sign * kNudge;
      const std::vector<Check> c = VerifyGains(g, EshsmoGains{}, o);
      BOOST_TEST(Get(c, "controller.m_gt_2").holds == inside);
      BOOST_TEST(Get(c, "lemma4.exponent_range_corrected").holds == inside);
      BOOST_TEST(Get(c, "lemma4.exponent_range_corrected").certified());
      // The printed 0 < a < ½ holds just below m = 2 and fails above it (for every m > 2).
      BOOST_TEST(Get(c, "lemma4.exponent_range").holds == !inside);
    }
  }
  // M′ as printed equals the derived one exactly when μ₁ = μ₂ (β₂ = β₃).
  EshsmoGains og;
  og.beta3 = og.beta2;
  BOOST_TEST(Get(VerifyGains(FstsmcGains{}, og, o), "observer.Mprime_printed").holds);
}

BOOST_AUTO_TEST_CASE(theorem1_chain_cannot_hold_for_any_gains) {
  // ē = (c₀/κ₀)/√λ_min(P) ≥ √12 β₁ λ_max(P)/λ_min(P) > β₁ (docs/paper_errors.md), so c₁ of (29) from Q₀ is negative
  // whenever it is defined. Here L_k = 0 and W = 0 make b₀ > 0 and c₀ as small as possible. This holds for the
  // triangle-inequality bound on ‖B̄₁‖ the audit checks use; with the smallest valid bound c₁ > 0 is attainable
  // (E6 restated, tests/verify/certify_observer_test.cpp).
  VerifyOptions o = Options();
  o.assumptions.lipschitz = 0.0;
  o.assumptions.sgn_integral_bound = 0.0;
  const double lambdas[][2] = {{1.0, 1.0}, {1.0, 1e-3}, {1e-3, 1.0}};
  const double l12[][2] = {{10.0, 1.0}, {50.0, 600.0}, {2.0, 0.5}};
  for (const auto& lam : lambdas) {
    for (const auto& l : l12) {
      o.assumptions.weights = LyapunovWeights{lam[0], lam[1]};
      EshsmoGains og;
      og.l1 = l[0];
      og.l2 = l[1];
      const std::vector<Check> c = VerifyGains(FstsmcGains{}, og, o);
      BOOST_TEST(Get(c, "observer.b0_pos").holds);
      const Check& c1 = Get(c, "observer.c1_pos");
      BOOST_TEST(!c1.holds);
      BOOST_TEST(c1.certified());
      // Hand ē lower bound from the β₁ term of ‖B̄₁‖ alone.
      const auto pe = uuvsmc_verify_test::SymmetricEigenvalues2(
          (lam[0] + l[1] * lam[1]) / (2.0 * l[0]), -0.5 * lam[1],
          lam[0] / (2.0 * l[0] * l[1]) + lam[1] / (2.0 * l[0]) + l[0] * lam[1] / (2.0 * l[1]));
      const double p11 = (lam[0] + l[1] * lam[1]) / (2.0 * l[0]);
      const double ebar_floor = std::sqrt(12.0) * og.beta1 * pe[1] / pe[0];
      BOOST_TEST(c1.margin < 2.0 * std::sqrt(p11) * (og.beta1 - ebar_floor));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_boundary_that_rounding_cannot_settle_is_reported_undecided) {
  // m = 3, K₁ = ¾, K₂ = 1, K₃ = 25/16, K₄ = 5/2: m²K₃K₄ = 35.15625 = K₂²(13.5K₃ + 25K₁²) exactly, so the condition
  // is exactly 0 and det Π₁ = 0 (Π₁ singular positive semidefinite).
  const FstsmcGains g = Uniform(3.0, 0.75, 1.0, 1.5625, 2.5);
  const VerifyReport r = RunVerification(g, EshsmoGains{}, Options());
  const Check& cond = Get(r.checks, "controller.gain_condition", 0);
  BOOST_TEST(cond.value == 0.0);
  BOOST_TEST(!cond.holds);
  BOOST_TEST((cond.certificate == Certificate::kUndecided));
  const Check& pd = Get(r.checks, "controller.Pi1_pd", 0);
  BOOST_TEST(std::abs(pd.value) < 1e-14);
  BOOST_TEST((pd.certificate == Certificate::kUndecided));
  BOOST_TEST(!r.theorem2_hold);
  // One ulp above the boundary the interval still cannot settle it; well above, it can.
  const Check& nudged = Get(VerifyGains(Uniform(3.0, 0.75, 1.0, 1.5625, std::nextafter(2.5, 3.0)), EshsmoGains{},
                                        Options()),
                            "controller.gain_condition", 0);
  BOOST_TEST((nudged.certificate == Certificate::kUndecided));
  const Check& clear = Get(VerifyGains(Uniform(3.0, 0.75, 1.0, 1.5625, 2.5 * (1.0 + 1e-9)), EshsmoGains{}, Options()),
                           "controller.gain_condition", 0);
  BOOST_TEST(clear.holds);
  BOOST_TEST(clear.certified());
}

BOOST_AUTO_TEST_CASE(theorem2_holds_for_gains_that_satisfy_the_corrected_condition) {
  // K₄ = 10 > K₂²(13.5K₃ + 25K₁²)/(9K₃) = 38.5/9 for K₁ = K₂ = K₃ = 1.
  const VerifyReport r = RunVerification(Uniform(3.0, 1.0, 1.0, 1.0, 10.0), EshsmoGains{}, Options());
  BOOST_TEST(r.theorem2_hold);
  BOOST_TEST(!r.theorem1_hold);
  BOOST_TEST(!r.all_hold);
  for (const Check& ch : r.checks) {
    if (ch.required && (ch.id.rfind("controller.", 0) == 0 || ch.id.rfind("lemma4.", 0) == 0)) {
      BOOST_TEST(ch.holds, ch.id);
    }
  }
  BOOST_TEST(AllRequiredHoldWithPrefix(r.checks, {"controller.", "lemma4."}));
}

BOOST_AUTO_TEST_CASE(all_required_hold_ignores_the_record_and_rejects_open_verdicts) {
  std::vector<Check> checks(2);
  checks[0].required = true;
  checks[0].holds = true;
  checks[0].certificate = Certificate::kAgreed;
  checks[1].required = false;
  checks[1].holds = false;
  BOOST_TEST(AllRequiredHold(checks));
  checks[0].certificate = Certificate::kNotApplicable;
  BOOST_TEST(AllRequiredHold(checks));
  checks[0].certificate = Certificate::kUndecided;
  BOOST_TEST(!AllRequiredHold(checks));
  checks[0].certificate = Certificate::kDisagree;
  BOOST_TEST(!AllRequiredHold(checks));
  checks[0].certificate = Certificate::kAgreed;
  checks[0].holds = false;
  BOOST_TEST(!AllRequiredHold(checks));
}

BOOST_AUTO_TEST_SUITE_END()
