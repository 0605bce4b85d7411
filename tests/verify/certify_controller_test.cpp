// Theorem 2 in certify mode (include/uuvsmc/verify/certify_controller.hpp, proofs/vdot_family.md), against
// independent computations: V̇ by central differences of V along (44) for random splits, the certificate's exact
// matrices re-checked by Sylvester's leading minors (determinants by cofactor expansion, not LDLᵀ) and against the
// closed forms k₁((m−1)/m wwᵀ + D), k₂(wwᵀ + D) written out here, a counterexample re-simulated by a separate
// explicit-Euler integrator, and the certified T₃ and ultimate |s| against simulated trajectories.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/verify/certify_controller.hpp"
#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace {

namespace v = uuvsmc::verify;
using v::exact::Rational;
using R3 = std::array<std::array<Rational, 3>, 3>;

v::CertifyAssumptions Assumptions(double y, double s0, double z0) {
  v::CertifyAssumptions a;
  a.gamma_dot_bound = uuvsmc::Vector6::Constant(y);
  a.s0_bound = uuvsmc::Vector6::Constant(s0);
  a.z0_bound = uuvsmc::Vector6::Constant(z0);
  return a;
}

double SgnPow(double x, double p) { return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), p), x); }

/// V = ξᵀΠξ written out from eq. (45) (not the library's LyapunovV).
double VOf(double m, double k1, double k2, double k3, double k4, double s, double z) {
  const double x1 = SgnPow(s, (m - 1.0) / m), x2 = s, x3 = z;
  const double p11 = 0.5 * (2.0 * m / (m - 1.0) * k3 + k1 * k1), p12 = 0.5 * k1 * k2, p13 = -0.5 * k1;
  const double p22 = 0.5 * (2.0 * k4 + k2 * k2), p23 = -0.5 * k2, p33 = 1.0;
  return p11 * x1 * x1 + p22 * x2 * x2 + p33 * x3 * x3 + 2.0 * (p12 * x1 * x2 + p13 * x1 * x3 + p23 * x2 * x3);
}

const v::ExactMatrix& MatrixNamed(const v::ProofCertificate& c, const std::string& name) {
  for (const v::ExactMatrix& m : c.matrices) {
    if (m.name == name) return m;
  }
  BOOST_FAIL("certificate has no matrix " + name);
  return c.matrices.front();
}

Rational NumberNamed(const v::ProofCertificate& c, const std::string& name) {
  for (const v::ExactNumber& n : c.numbers) {
    if (n.name == name) return *v::exact::Parse(n.exact);
  }
  BOOST_FAIL("certificate has no number " + name);
  return Rational(0);
}

R3 Parse3(const v::ExactMatrix& m) {
  BOOST_REQUIRE(m.rows == 3 && m.cols == 3 && m.entries.size() == 9);
  R3 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const auto q = v::exact::Parse(m.entries[static_cast<std::size_t>(3 * i + j)]);
      BOOST_REQUIRE(q.has_value());
      out[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = *q;
    }
  }
  return out;
}

/// Sylvester: all three leading principal minors, by cofactor expansion, positive (and the matrix symmetric).
bool SylvesterPd(const R3& a) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (a[i][j] != a[j][i]) return false;
    }
  }
  const Rational d1 = a[0][0];
  const Rational d2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  const Rational d3 = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                      a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                      a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return d1 > 0 && d2 > 0 && d3 > 0;
}

const v::CertifiedBound& BoundOf(const v::TheoremReport& r, const std::string& id, int dof) {
  for (const v::CertifiedBound& b : r.bounds) {
    if (b.id == id && b.dof == dof) return b;
  }
  BOOST_FAIL("no bound " + id);
  return r.bounds.front();
}

int CountVerdict(const v::TheoremReport& r, const std::string& id, v::Verdict verdict) {
  int n = 0;
  for (const v::Condition& c : r.conditions) n += (c.id == id && c.verdict == verdict) ? 1 : 0;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(family_identity_by_central_differences) {
  // For random gains, states and multipliers (a, b, c): dV/dt along (44) with Γ̇ = 0, as a central difference of
  // V(x + ε f(x)), equals −Ω ξᵀΠ₁(a,b,c)ξ − ξᵀΠ₂(a,b,c)ξ.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double m = 2.2 + 3.0 * (0.5 + 0.5 * u(rng));
    const double k1 = std::exp(u(rng)), k2 = std::exp(u(rng)), k3 = std::exp(u(rng)), k4 = std::exp(u(rng));
    const double s = 2.0 * u(rng), z = 2.0 * u(rng);
    if (std::abs(s) < 1e-2) continue;
    const v::formulas::ControllerGains<double> g{m, k1, k2, k3, k4};
    const v::formulas::SplitMultipliers<double> abc{3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng)};
    const auto p1 = v::formulas::Pi1Family(g, abc), p2 = v::formulas::Pi2Family(g, abc);
    const double sdot = -k1 * SgnPow(s, (m - 1.0) / m) - k2 * s + z;
    const double zdot = -k3 * SgnPow(s, (m - 2.0) / m) - k4 * s;
    const double eps = 1e-6;
    const double fd = (VOf(m, k1, k2, k3, k4, s + eps * sdot, z + eps * zdot) -
                       VOf(m, k1, k2, k3, k4, s - eps * sdot, z - eps * zdot)) /
                      (2.0 * eps);
    const std::array<double, 3> xi = {SgnPow(s, (m - 1.0) / m), s, z};
    double q1 = 0.0, q2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        q1 += xi[i] * p1[i][j] * xi[j];
        q2 += xi[i] * p2[i][j] * xi[j];
      }
    }
    const double claimed = -std::pow(std::abs(s), -1.0 / m) * q1 - q2;
    BOOST_TEST(std::abs(fd - claimed) <= 1e-6 * (1.0 + std::abs(q1) + std::abs(q2)),
               "trial " << trial << ": fd " << fd << " claimed " << claimed);
  }
}

BOOST_AUTO_TEST_CASE(paper_gains_are_proven_and_certificates_recheck_by_sylvester) {
  const uuvsmc::control::FstsmcGains gains;  // the paper's gains (docs/equations.md §6.1)
  v::Theorem2Options o;
  o.simulate = false;
  o.optimise_split = false;  // the closed-form member, checked against its closed form below
  const v::TheoremReport r = v::CertifyTheorem2(gains, Assumptions(0.05, 5.0, 0.0), o);
  BOOST_TEST((r.verdict == v::Verdict::kProven));
  BOOST_TEST(CountVerdict(r, "theorem2.decomposition", v::Verdict::kProven) == 6);
  BOOST_TEST(CountVerdict(r, "theorem2.gains_positive", v::Verdict::kProven) == 6);
  BOOST_TEST(CountVerdict(r, "theorem2.m_gt_2", v::Verdict::kProven) == 1);
  for (const v::Condition& c : r.conditions) {
    if (c.id != "theorem2.decomposition") continue;
    BOOST_REQUIRE(c.certificate.has_value());
    const v::ProofCertificate& cert = *c.certificate;
    BOOST_TEST(cert.kind == "decomposition-lmi");
    const Rational m = NumberNamed(cert, "m"), k1 = NumberNamed(cert, "k1"), k2 = NumberNamed(cert, "k2");
    const Rational k3 = NumberNamed(cert, "k3"), k4 = NumberNamed(cert, "k4");
    const Rational t1 = NumberNamed(cert, "t1"), t2 = NumberNamed(cert, "t2"), l = NumberNamed(cert, "l");
    BOOST_TEST((t1 > 0 && t2 > 0 && l > 0));
    const R3 pi = Parse3(MatrixNamed(cert, "Pi")), pi1 = Parse3(MatrixNamed(cert, "Pi1abc"));
    const R3 pi2 = Parse3(MatrixNamed(cert, "Pi2abc"));
    const R3 d1 = Parse3(MatrixNamed(cert, "Pi1abc_minus_t1Pi")), d2 = Parse3(MatrixNamed(cert, "Pi2abc_minus_t2Pi"));
    const R3 dl = Parse3(MatrixNamed(cert, "Pi_minus_lI"));
    // The closed forms, written out: w = [k1, k2, −1], D = diag(k3, k4, 0); Π = ½wwᵀ + diag(m/(m−1)k3, k4, ½).
    const std::array<Rational, 3> w = {k1, k2, Rational(-1)};
    const std::array<Rational, 3> dd = {k3, k4, Rational(0)};
    const std::array<Rational, 3> pd = {m / (m - 1) * k3, k4, Rational(1, 2)};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        const Rational diag = i == j ? dd[i] : Rational(0);
        BOOST_TEST(pi1[i][j] == k1 * ((m - 1) / m * w[i] * w[j] + diag));
        BOOST_TEST(pi2[i][j] == k2 * (w[i] * w[j] + diag));
        BOOST_TEST(pi[i][j] == Rational(1, 2) * w[i] * w[j] + (i == j ? pd[i] : Rational(0)));
        BOOST_TEST(d1[i][j] == pi1[i][j] - t1 * pi[i][j]);
        BOOST_TEST(d2[i][j] == pi2[i][j] - t2 * pi[i][j]);
        BOOST_TEST(dl[i][j] == pi[i][j] - (i == j ? l : Rational(0)));
      }
    }
    for (const R3* a : {&pi, &pi1, &pi2, &d1, &d2, &dl}) BOOST_TEST(SylvesterPd(*a));
    // Tampered: with t1 enlarged a million-fold, Π₁(a,b,c) − t1 Π is no longer positive definite.
    R3 bad = pi1;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) bad[i][j] -= 1000000 * t1 * pi[i][j];
    }
    BOOST_TEST(!SylvesterPd(bad));
  }
}

BOOST_AUTO_TEST_CASE(negative_k4_is_refuted_and_the_counterexample_diverges) {
  uuvsmc::control::FstsmcGains gains;
  gains.K4[2] = -0.001;  // z: K₄ < 0
  v::Theorem2Options o;
  o.falsification_runs = 2;
  o.max_steps = 20000;
  const v::TheoremReport r = v::CertifyTheorem2(gains, Assumptions(0.0, 1.0, 0.0), o);
  BOOST_TEST((r.verdict == v::Verdict::kRefuted));
  const v::Condition* refuted = nullptr;
  for (const v::Condition& c : r.conditions) {
    if (c.id == "theorem2.gains_positive" && c.dof == 2) refuted = &c;
  }
  BOOST_REQUIRE(refuted != nullptr);
  BOOST_TEST((refuted->verdict == v::Verdict::kRefuted));
  BOOST_REQUIRE(refuted->counterexample.has_value());
  const v::Counterexample& ce = *refuted->counterexample;
  BOOST_TEST(ce.confirmed_by_simulation);
  BOOST_REQUIRE(ce.state.size() == 2u);
  // Re-simulate (44) with Γ̇ = 0 by explicit Euler at a 10× finer step than needed, up to the reported time.
  const double m = gains.m, k1 = gains.K1[2], k2 = gains.K2[2], k3 = gains.K3[2], k4 = gains.K4[2];
  double s = ce.state[0], z = ce.state[1];
  const double h = 1e-2;
  for (double t = 0.0; t < ce.time && std::abs(s) < 1e6; t += h) {
    const double sd = -k1 * SgnPow(s, (m - 1.0) / m) - k2 * s + z;
    const double zd = -k3 * SgnPow(s, (m - 2.0) / m) - k4 * s;
    s += h * sd;
    z += h * zd;
  }
  BOOST_TEST(std::abs(s) >= 10.0 * std::abs(ce.state[0]));
  // The other DOFs stay proven.
  BOOST_TEST(CountVerdict(r, "theorem2.decomposition", v::Verdict::kProven) == 5);
}

BOOST_AUTO_TEST_CASE(negative_k1_is_refuted_and_m_2_is_inconclusive) {
  // K₁ < 0 in yaw: refuted, and the counterexample grows under an independent explicit-Euler re-simulation.
  uuvsmc::control::FstsmcGains gains;
  gains.K1[5] = -0.5;
  v::Theorem2Options o;
  o.simulate = false;
  const v::TheoremReport r = v::CertifyTheorem2(gains, Assumptions(0.0, 1.0, 0.0), o);
  BOOST_TEST((r.verdict == v::Verdict::kRefuted));
  const v::Condition* refuted = nullptr;
  for (const v::Condition& c : r.conditions) {
    if (c.id == "theorem2.gains_positive" && c.dof == 5) refuted = &c;
  }
  BOOST_REQUIRE(refuted != nullptr);
  BOOST_REQUIRE(refuted->counterexample.has_value());
  const double m = gains.m, k1 = gains.K1[5], k2 = gains.K2[5], k3 = gains.K3[5], k4 = gains.K4[5];
  double s = refuted->counterexample->state[0], z = refuted->counterexample->state[1];
  const double s0 = s, h = 1e-4;
  for (double t = 0.0; t < refuted->counterexample->time && std::abs(s) < 1e6; t += h) {
    const double sd = -k1 * SgnPow(s, (m - 1.0) / m) - k2 * s + z;
    const double zd = -k3 * SgnPow(s, (m - 2.0) / m) - k4 * s;
    s += h * sd;
    z += h * zd;
  }
  BOOST_TEST(std::abs(s) >= 10.0 * std::abs(s0));
  // m = 2: Lemma 4's exponent is ½, the hypothesis fails; that is no counterexample, so inconclusive, not refuted.
  uuvsmc::control::FstsmcGains g2;
  g2.m = 2.0;
  o.falsification_runs = 2;
  o.max_steps = 2000;
  o.simulate = true;
  const v::TheoremReport r2 = v::CertifyTheorem2(g2, Assumptions(0.05, 1.0, 0.0), o);
  BOOST_TEST((r2.verdict == v::Verdict::kInconclusive));
  BOOST_TEST(CountVerdict(r2, "theorem2.m_gt_2", v::Verdict::kInconclusive) == 1);
  BOOST_TEST(CountVerdict(r2, "theorem2.decomposition", v::Verdict::kInconclusive) == 6);
  for (const v::Condition& c : r2.conditions) {
    if (c.id == "theorem2.decomposition") BOOST_TEST(c.counterexample.has_value());  // the worst trajectory found
  }
}

BOOST_AUTO_TEST_CASE(random_positive_gains_over_six_decades_are_all_proven) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> dec(-3.0, 3.0);
  std::uniform_real_distribution<double> mu(2.05, 6.0);
  v::Theorem2Options o;
  o.simulate = false;
  o.optimise_split = false;  // the claim under test: the closed-form member alone certifies every positive gain set
  for (int trial = 0; trial < 40; ++trial) {
    uuvsmc::control::FstsmcGains g;
    g.m = mu(rng);
    for (int i = 0; i < 6; ++i) {
      g.K1[i] = std::pow(10.0, dec(rng));
      g.K2[i] = std::pow(10.0, dec(rng));
      g.K3[i] = std::pow(10.0, dec(rng));
      g.K4[i] = std::pow(10.0, dec(rng));
    }
    const v::TheoremReport r = v::CertifyTheorem2(g, Assumptions(0.05, 1.0, 0.1), o);
    BOOST_TEST((r.verdict == v::Verdict::kProven), "trial " << trial);
    for (const v::Condition& c : r.conditions) {
      if (c.id != "theorem2.decomposition" || !c.certificate) continue;
      for (const char* name : {"Pi1abc_minus_t1Pi", "Pi2abc_minus_t2Pi", "Pi_minus_lI"}) {
        BOOST_TEST(SylvesterPd(Parse3(MatrixNamed(*c.certificate, name))), "trial " << trial << " " << name);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(t3_and_ultimate_bound_exceed_simulated_values, *boost::unit_test::label("slow")) {
  // Several gain sets: T₃ is an upper bound of the simulated entry time into Q₃ under bang-bang Γ̇ = ±Y, and the
  // ultimate |s| bound is above the max |s| after entry (a violation would be a bug).
  std::vector<uuvsmc::control::FstsmcGains> sets(3);
  sets[0].K1 = uuvsmc::Vector6::Constant(0.5);
  sets[0].K2 = uuvsmc::Vector6::Constant(10.0);
  sets[0].K3 = uuvsmc::Vector6::Constant(0.2);
  sets[0].K4 = uuvsmc::Vector6::Constant(5.0);
  sets[1].K1 = uuvsmc::Vector6::Constant(2.0);
  sets[1].K2 = uuvsmc::Vector6::Constant(1.0);
  sets[1].K3 = uuvsmc::Vector6::Constant(1.5);
  sets[1].K4 = uuvsmc::Vector6::Constant(0.8);
  sets[2].m = 4.0;
  sets[2].K1 = uuvsmc::Vector6::Constant(1.0);
  sets[2].K2 = uuvsmc::Vector6::Constant(0.5);
  sets[2].K3 = uuvsmc::Vector6::Constant(0.3);
  sets[2].K4 = uuvsmc::Vector6::Constant(2.0);
  v::Theorem2Options o;
  o.falsification_runs = 4;
  o.max_steps = 20000;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const v::TheoremReport r = v::CertifyTheorem2(sets[k], Assumptions(0.01, 5.0, 2.0), o);
    BOOST_TEST((r.verdict == v::Verdict::kProven));
    for (int dof = 0; dof < 6; ++dof) {
      const v::CertifiedBound& t3 = BoundOf(r, "T3", dof);
      const v::CertifiedBound& us = BoundOf(r, "ultimate_s", dof);
      BOOST_REQUIRE(t3.value.has_value());
      BOOST_REQUIRE(t3.simulated.has_value());
      BOOST_TEST(*t3.simulated <= *t3.value, "set " << k << " dof " << dof);
      BOOST_TEST(*t3.value > 0.0);
      BOOST_REQUIRE(us.value.has_value());
      BOOST_REQUIRE(us.simulated.has_value());
      BOOST_TEST(*us.simulated <= *us.value, "set " << k << " dof " << dof);
      BOOST_TEST(*us.simulated > 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(optimised_split_rate_lies_between_the_closed_form_and_an_upper_bound) {
  // The searched split's common rate min(t1, t2) is at least the closed-form member's, and at most the bound that
  // the entries no multiplier touches impose: Π₂(a,b,c) has the fixed block rows/columns {2, 3} and Π₁(a,b,c) the
  // fixed block {1, 3}, so (restriction to a coordinate subspace) t2 ≤ λ_min of that block of Π₂ relative to the
  // same block of Π, and t1 likewise (2×2 generalized eigenvalues in closed form here).
  std::vector<uuvsmc::control::FstsmcGains> sets(3);  // [0]: the paper's
  sets[1].K1 = uuvsmc::Vector6::Constant(2.0);
  sets[1].K2 = uuvsmc::Vector6::Constant(0.3);
  sets[1].K3 = uuvsmc::Vector6::Constant(1.5);
  sets[1].K4 = uuvsmc::Vector6::Constant(0.8);
  sets[2].m = 4.5;
  sets[2].K2 = uuvsmc::Vector6::Constant(3.0);
  v::Theorem2Options closed, optimised;
  closed.simulate = optimised.simulate = false;
  closed.optimise_split = false;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const v::TheoremReport rc = v::CertifyTheorem2(sets[k], Assumptions(0.05, 1.0, 0.0), closed);
    const v::TheoremReport ro = v::CertifyTheorem2(sets[k], Assumptions(0.05, 1.0, 0.0), optimised);
    BOOST_TEST((ro.verdict == v::Verdict::kProven));
    for (std::size_t c = 0; c < rc.conditions.size(); ++c) {
      if (rc.conditions[c].id != "theorem2.decomposition") continue;
      const v::ProofCertificate& cc = *rc.conditions[c].certificate;
      const v::ProofCertificate& co = *ro.conditions[c].certificate;
      const Rational tc = std::min(NumberNamed(cc, "t1"), NumberNamed(cc, "t2"));
      const Rational to = std::min(NumberNamed(co, "t1"), NumberNamed(co, "t2"));
      BOOST_TEST(to >= tc, "set " << k << " condition " << c);
      for (const v::ProofCertificate* cert : {&cc, &co}) {
        const R3 pi = Parse3(MatrixNamed(*cert, "Pi")), p1 = Parse3(MatrixNamed(*cert, "Pi1abc"));
        const R3 p2 = Parse3(MatrixNamed(*cert, "Pi2abc"));
        // λ_min of the 2×2 pencil (A, B) on indices (i, j): the smaller root of det(A − λB) = 0.
        auto pencil_min = [](const R3& a, const R3& b, int i, int j) {
          const double a11 = v::exact::ToDouble(a[i][i]), a12 = v::exact::ToDouble(a[i][j]);
          const double a22 = v::exact::ToDouble(a[j][j]);
          const double b11 = v::exact::ToDouble(b[i][i]), b12 = v::exact::ToDouble(b[i][j]);
          const double b22 = v::exact::ToDouble(b[j][j]);
          const double qa = b11 * b22 - b12 * b12, qb = -(a11 * b22 + a22 * b11 - 2.0 * a12 * b12);
          const double qc = a11 * a22 - a12 * a12;
          return (-qb - std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
        };
        const double t1_max = pencil_min(p1, pi, 0, 2), t2_max = pencil_min(p2, pi, 1, 2);
        BOOST_TEST(v::exact::ToDouble(NumberNamed(*cert, "t1")) <= t1_max * (1.0 + 1e-9));
        BOOST_TEST(v::exact::ToDouble(NumberNamed(*cert, "t2")) <= t2_max * (1.0 + 1e-9));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(theorem2_bad_options_and_assumptions_are_input_errors) {
  const uuvsmc::control::FstsmcGains gains;
  v::Theorem2Options o;
  o.reduced_dt = 0.0;
  BOOST_CHECK_THROW((void)v::CertifyTheorem2(gains, Assumptions(0.05, 1.0, 0.0), o), uuvsmc::InputError);
  o = {};
  o.falsification_runs = -1;
  BOOST_CHECK_THROW((void)v::CertifyTheorem2(gains, Assumptions(0.05, 1.0, 0.0), o), uuvsmc::InputError);
  o = {};
  v::CertifyAssumptions a = Assumptions(-0.05, 1.0, 0.0);
  BOOST_CHECK_THROW((void)v::CertifyTheorem2(gains, a, o), uuvsmc::InputError);
  a = Assumptions(0.05, 1.0, 0.0);
  a.gamma_dot_bound.reset();
  BOOST_CHECK_THROW((void)v::CertifyTheorem2(gains, a, o), uuvsmc::InputError);
}
