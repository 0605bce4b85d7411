// The standalone certificate checker (verification/check_certificate.cpp) on certificates written by
// io::CertificateJson: it accepts correct ones and rejects tampered ones with the right message. The
// certificates here are built by hand (their matrices computed in this file with Boost.Multiprecision rationals,
// their ‖g‖₁ by the closed form of the real-root case and by a Simpson quadrature of the complex-root case), so the
// checker's recomputation (gmpxx, its own formulas and its own Taylor quadrature) is compared against a third
// computation; verify_certify_cli re-checks every certificate `uuvsmc verify` writes.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"
#include "uuvsmc/io/certify_report.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/exact.hpp"

namespace {

using nlohmann::json;
using uuvsmc::verify::exact::Rational;
namespace exact = uuvsmc::verify::exact;
namespace v = uuvsmc::verify;

struct Outcome {
  int exit_code{-1};
  std::string line;
};

/// Runs the checker on `path`.
Outcome Check(const std::filesystem::path& path) {
  const std::filesystem::path out = path.string() + ".out";
  const std::string command = "'" + std::string(UUVSMC_CHECKER_PATH) + "' '" + path.string() + "' >'" + out.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.line = uuvsmc::test::ReadAll(out);
  std::filesystem::remove(out);
  return o;
}

v::ExactMatrix Matrix3(const std::string& name, const std::array<std::array<Rational, 3>, 3>& a) {
  v::ExactMatrix m{name, 3, 3, {}, "positive_definite"};
  for (const auto& row : a) {
    for (const Rational& x : row) m.entries.push_back(exact::ToString(x));
  }
  return m;
}

v::ExactNumber Exact(const std::string& name, const Rational& q) {
  const double d = exact::ToDouble(q);
  return {name, exact::ToString(q), d, d};
}

using M3 = std::array<std::array<Rational, 3>, 3>;

/// A decomposition-lmi certificate for DOF `dof` of `g`, with the multipliers (a, b, c) and shifts t₁, t₂, its
/// matrices computed here from docs/equations.md §7.4 and the (a, b, c) family.
v::Condition Decomposition(const uuvsmc::control::FstsmcGains& g, int dof, const Rational& a, const Rational& b,
                           const Rational& c, const Rational& t1, const Rational& t2) {
  const Rational m = exact::FromDouble(g.m), k1 = exact::FromDouble(g.K1[dof]), k2 = exact::FromDouble(g.K2[dof]),
                 k3 = exact::FromDouble(g.K3[dof]), k4 = exact::FromDouble(g.K4[dof]);
  const Rational z(0), half(1, 2);
  M3 pi{{{half * (2 * m / (m - 1) * k3 + k1 * k1), half * k1 * k2, -half * k1},
         {half * k1 * k2, half * (2 * k4 + k2 * k2), -half * k2},
         {-half * k1, -half * k2, Rational(1)}}};
  M3 p1{{{k1 * (m * k3 + (m - 1) * k1 * k1) / m + z, a, -(m - 1) * k1 * k1 / m},
         {a, k1 * ((3 * m - 1) * k2 * k2 + m * k4) / m + b, -(2 * m - 1) * k1 * k2 / m + c},
         {-(m - 1) * k1 * k1 / m, -(2 * m - 1) * k1 * k2 / m + c, (m - 1) * k1 / m}}};
  M3 p2{{{k2 * (k3 + (3 * m - 2) / m * k1 * k1) - 2 * a, -b / 2, -c},
         {-b / 2, k2 * (k2 * k2 + k4), -k2 * k2},
         {-c, -k2 * k2, k2}}};
  M3 s1 = p1, s2 = p2;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      s1[i][j] -= t1 * pi[i][j];
      s2[i][j] -= t2 * pi[i][j];
    }
  }
  for (const M3* x : {&pi, &p1, &p2, &s1, &s2}) {
    BOOST_TEST_REQUIRE(exact::DecidePositiveDefinite(*x).positive_definite);  // a certificate of a true claim
  }
  v::ProofCertificate cert{"decomposition-lmi",
                      {Exact("k1", k1), Exact("k2", k2), Exact("k3", k3), Exact("k4", k4), Exact("m", m),
                       Exact("C", exact::FromDouble(g.C[dof])), Exact("a", a), Exact("b", b), Exact("c", c),
                       Exact("t1", t1), Exact("t2", t2)},
                      {Matrix3("Pi", pi), Matrix3("Pi1abc", p1), Matrix3("Pi2abc", p2),
                       Matrix3("Pi1abc_minus_t1Pi", s1), Matrix3("Pi2abc_minus_t2Pi", s2)}};
  v::Condition cond;
  cond.id = "theorem2.decomposition";
  cond.dof = dof;
  cond.verdict = v::Verdict::kProven;
  cond.certificate = cert;
  return cond;
}

/// A sliding-l1 certificate for observer channel `ch` with the enclosure [lo, hi] of ‖g‖₁.
v::Condition Sliding(const uuvsmc::observer::EshsmoGains& o, const v::CertifyAssumptions& a, int ch, double lo,
                     double hi) {
  const Rational b1 = exact::FromDouble(o.beta1);
  v::ProofCertificate cert{"sliding-l1",
                      {Exact("mu1", exact::FromDouble(o.beta2) / b1), Exact("mu2", exact::FromDouble(o.beta3) / b1),
                       Exact("beta1", b1), Exact("delta", exact::FromDouble(a.xdot2_bound[ch])),
                       Exact("e2_0", exact::FromDouble(a.e2_initial[ch])), {"g_l1", "", lo, hi}},
                      {}};
  v::Condition cond;
  cond.id = "theorem1.sliding_invariance";
  cond.channel = ch;
  cond.verdict = v::Verdict::kProven;
  cond.certificate = cert;
  return cond;
}

/// ‖g‖₁ for real roots r₁ > r₂ of s² + μ₁s + μ₂ (closed form): g = (r₁e^{r₁t} − r₂e^{r₂t})/(r₁ − r₂) changes sign
/// once, at t₀ = ln(r₂/r₁)/(r₁ − r₂), and ∫₀^∞ g = 0, so ‖g‖₁ = 2G(t₀), G(t) = (e^{r₁t} − e^{r₂t})/(r₁ − r₂).
double L1RealRoots(double mu1, double mu2) {
  const double d = std::sqrt(mu1 * mu1 - 4 * mu2);
  const double r1 = (-mu1 + d) / 2, r2 = (-mu1 - d) / 2;
  const double t0 = std::log(r2 / r1) / (r1 - r2);
  return 2 * (std::exp(r1 * t0) - std::exp(r2 * t0)) / (r1 - r2);
}

/// ‖g‖₁ for complex roots −σ ± iω by a composite Simpson rule on |g| over 400 time constants (10⁶ panels; g is
/// e^{−σt}(cos ωt − (σ/ω) sin ωt) from g(0) = 1, ġ(0) = −μ₁).
double L1ComplexRoots(double mu1, double mu2) {
  const double sigma = mu1 / 2, omega = std::sqrt(mu2 - sigma * sigma);
  const auto g = [&](double t) { return std::abs(std::exp(-sigma * t) * (std::cos(omega * t) - sigma / omega * std::sin(omega * t))); };
  const double T = 400.0 / sigma;
  const int n = 2000000;
  const double h = T / n;
  double s = g(0) + g(T);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * g(i * h);
  return s * h / 3;
}

struct Fixture {
  explicit Fixture(const std::string& name = "certificates") : dir(name) { Build(); }
  uuvsmc::test::ScratchDir dir;
  uuvsmc::control::FstsmcGains controller;
  uuvsmc::observer::EshsmoGains observer;
  v::CertifyAssumptions assumptions;
  std::vector<v::TheoremReport> theorems;

  void Build() {
    controller.K3 = uuvsmc::Vector6::Ones();  // Π₁ ≻ 0 of the paper's split with K₃ = K₄ = 1
    controller.K4 = uuvsmc::Vector6::Ones();
    assumptions.xdot2_bound.fill(0.03);
    assumptions.e2_initial.fill(0.26);
    assumptions.gamma_dot_bound = uuvsmc::Vector6::Constant(0.05);
    v::TheoremReport t2{"theorem2", "", v::Verdict::kProven, {}, {}, {}};
    t2.conditions.push_back(Decomposition(controller, 0, 0, 0, 0, Rational(1, 100), Rational(1, 1000)));
    t2.conditions.push_back(Decomposition(controller, 1, Rational(1, 1000), Rational(-1, 1000), Rational(1, 2000),
                                          Rational(1, 200), Rational(1, 1000)));
    v::Condition inconclusive;
    inconclusive.id = "theorem2.other";
    inconclusive.verdict = v::Verdict::kInconclusive;  // not proven: not in the file
    inconclusive.certificate = v::ProofCertificate{"nothing-to-check", {}, {}};
    t2.conditions.push_back(inconclusive);
    const double l1 = L1RealRoots(10.0, 5.0);  // the paper's β: μ₁ = 20/2, μ₂ = 10/2
    v::TheoremReport t1{"theorem1", "", v::Verdict::kProven, {Sliding(observer, assumptions, 0, l1 * (1 - 1e-12), l1 * (1 + 1e-12))}, {}, {}};
    theorems = {t1, t2};
  }

  std::filesystem::path Write(const json& j, const std::string& name = "cert.json") const {
    const auto p = dir.path() / name;
    uuvsmc::test::Write(p, j.dump(2));
    return p;
  }
  json Json() const {
    return json::parse(uuvsmc::io::CertificateJson(theorems, controller, observer, assumptions, {"paper", "paper", "built-in", "paper-s2"}));
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(certificate_checker)

BOOST_FIXTURE_TEST_CASE(accepts_a_correct_certificate, Fixture) {
  const json j = Json();
  BOOST_TEST(j.at("format") == "uuvsmc-certificate");
  BOOST_TEST(j.at("theorems")[1].at("certificates").size() == 2u);  // only the proven conditions
  BOOST_TEST(j.at("gains").at("controller").at("K2")[0] == exact::ToString(exact::FromDouble(0.01)));
  const Outcome o = Check(Write(j));
  BOOST_TEST(o.exit_code == 0, o.line);
  BOOST_TEST(o.line == "valid: 3 certificates (2 decomposition-lmi, 1 sliding-l1)\n");
}

BOOST_FIXTURE_TEST_CASE(l1_norm_in_both_root_cases, Fixture) {
  // Complex roots: μ₁ = 1, μ₂ = 10 (β = 2, 2, 20); ‖g‖₁ by Simpson, good to ~1e-9 relative.
  observer.beta2 = 2.0;
  observer.beta3 = 20.0;
  const double l1 = L1ComplexRoots(1.0, 10.0);
  theorems[0].conditions = {Sliding(observer, assumptions, 4, l1 * (1 - 1e-7), l1 * (1 + 1e-7))};
  BOOST_TEST(Check(Write(Json())).exit_code == 0);
  // An enclosure 1e-4 too high is disjoint from the checker's.
  theorems[0].conditions = {Sliding(observer, assumptions, 4, l1 * (1 + 1e-4), l1 * (1 + 2e-4))};
  const Outcome o = Check(Write(Json()));
  BOOST_TEST(o.exit_code == 1);
  BOOST_TEST(o.line.rfind("invalid: theorem1.sliding_invariance (channel 4): the enclosure of g_l1 is disjoint", 0) == 0, o.line);
  // A δ so large that the sliding condition fails: δ‖g‖₁ = 1.1 β₁.
  assumptions.xdot2_bound.fill(2.2 / l1);
  theorems[0].conditions = {Sliding(observer, assumptions, 4, l1 * (1 - 1e-7), l1 * (1 + 1e-7))};
  const Outcome big = Check(Write(Json()));
  BOOST_TEST(big.exit_code == 1);
  BOOST_TEST(big.line.rfind("invalid: theorem1.sliding_invariance (channel 4): the sliding condition", 0) == 0, big.line);
}

BOOST_FIXTURE_TEST_CASE(rejects_a_tampered_certificate, Fixture) {
  const json good = Json();
  // One entry of a matrix moved by one unit in the last place of its rational (numerator + 1).
  {
    json j = good;
    json& e = j["theorems"][1]["certificates"][0]["matrices"][1]["entries"][5];
    const Rational q = *exact::Parse(e.get<std::string>());
    e = exact::ToString(Rational(boost::multiprecision::numerator(q) + 1, boost::multiprecision::denominator(q)));
    const Outcome o = Check(Write(j));
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line.rfind("invalid: theorem2.decomposition (dof 0): matrix Pi1abc entry (2,3) = ", 0) == 0, o.line);
    BOOST_TEST(o.line.find("differs from its recomputation") != std::string::npos);
  }
  // A gain changed.
  {
    json j = good;
    j["gains"]["controller"]["K1"][1] = "1";
    const Outcome o = Check(Write(j));
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line == "invalid: theorem2.decomposition (dof 1): number k1 = 1/2 is not the gains' K1[1] = 1\n");
  }
  // A matrix dropped.
  {
    json j = good;
    j["theorems"][1]["certificates"][1]["matrices"].erase(2);
    const Outcome o = Check(Write(j));
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line == "invalid: theorem2.decomposition (dof 1): matrix Pi2abc is missing\n");
  }
  // Multipliers that break positive definiteness, with matrices recomputed consistently: the claim fails.
  {
    Fixture f("certificates_t1");
    f.theorems[1].conditions[0].certificate->numbers[6] = Exact("a", Rational(0));
    json j = f.Json();
    // t1 = 1 is far too large: Π₁ − Π is indefinite. Rewrite t1 and the shifted matrix as the checker computes it.
    j["theorems"][1]["certificates"][0]["numbers"][9]["exact"] = "1";
    j["theorems"][1]["certificates"][0]["numbers"][9]["lo"] = 1.0;
    j["theorems"][1]["certificates"][0]["numbers"][9]["hi"] = 1.0;
    json& m = j["theorems"][1]["certificates"][0]["matrices"];
    for (int k = 0; k < 9; ++k) {
      const Rational p1 = *exact::Parse(m[1]["entries"][k].get<std::string>());
      const Rational pi = *exact::Parse(m[0]["entries"][k].get<std::string>());
      m[3]["entries"][k] = exact::ToString(Rational(p1 - pi));
    }
    const Outcome o = Check(Write(j));
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line.rfind("invalid: theorem2.decomposition (dof 0): matrix Pi1abc_minus_t1Pi is not positive definite", 0) == 0, o.line);
  }
  // A number outside its enclosure, an unknown kind, an unknown claim.
  {
    json j = good;
    j["theorems"][1]["certificates"][0]["numbers"][6]["lo"] = 1.0;
    j["theorems"][1]["certificates"][0]["numbers"][6]["hi"] = 2.0;
    BOOST_TEST(Check(Write(j)).line == "invalid: theorem2.decomposition (dof 0): number a = 0 is not within one ulp of its [lo, hi]\n");
    j = good;
    j["theorems"][1]["certificates"][0]["kind"] = "magic";
    BOOST_TEST(Check(Write(j)).line == "invalid: theorem2.decomposition (dof 0): unknown certificate kind \"magic\"\n");
  }
}

BOOST_FIXTURE_TEST_CASE(unreadable_files, Fixture) {
  BOOST_TEST(Check(dir.path() / "missing.json").exit_code == 2);
  uuvsmc::test::Write(dir.path() / "text.json", "not json");
  const Outcome text = Check(dir.path() / "text.json");
  BOOST_TEST(text.exit_code == 2);
  BOOST_TEST(text.line.rfind("unreadable: not JSON", 0) == 0);
  BOOST_TEST(Check(Write(json{{"format", "other"}})).line == "unreadable: not a uuvsmc certificate\n");
  json j = Json();
  j["gains"]["controller"]["K1"][0] = "1/0";
  BOOST_TEST(Check(Write(j)).exit_code == 2);
  j = Json();
  j["gains"]["controller"]["K1"][0] = "2/4";
  BOOST_TEST(Check(Write(j)).line == "unreadable: gains.controller.K1[0] = \"2/4\" is not in lowest terms\n");
}

BOOST_AUTO_TEST_SUITE_END()
