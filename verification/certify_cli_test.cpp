// `uuvsmc verify --mode certify` end to end (src/cli/cmd_certify.cpp): the verdicts and exit codes, `holds` =
// (verdict == proven), the inverse margins against their closed forms, the assumptions' precedence and provenance,
// every certificate `verify` writes accepted by the standalone checker (the paper's gains, the BlueROV2 example,
// random gain sets) and the same certificates tampered rejected; bad input of --mode, --assume, --certificate.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/verify/exact.hpp"

namespace {

using nlohmann::json;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::verify::exact::Rational;
namespace exact = uuvsmc::verify::exact;

struct Outcome {
  int exit_code{-1};
  std::string line;
};

Outcome Check(const std::filesystem::path& path) {
  const std::filesystem::path out = path.string() + ".out";
  const std::string command =
      "'" + std::string(UUVSMC_CHECKER_PATH) + "' '" + path.string() + "' >'" + out.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, uuvsmc::test::ReadAll(out)};
  std::filesystem::remove(out);
  return o;
}

const json& Theorem(const json& report, const std::string& id) {
  for (const json& t : report.at("theorems")) {
    if (t.at("id") == id) return t;
  }
  BOOST_FAIL("no theorem " << id);
  return report;
}

/// Every condition's holds is its verdict == proven, and the theorem's verdict is the weakest of its conditions'.
void CheckConsistent(const json& report) {
  for (const json& t : report.at("theorems")) {
    std::string weakest = "proven";
    for (const json& c : t.at("conditions")) {
      BOOST_TEST(c.at("holds").get<bool>() == (c.at("verdict") == "proven"));
      if (c.at("verdict") == "refuted") weakest = "refuted";
      if (c.at("verdict") == "inconclusive" && weakest == "proven") weakest = "inconclusive";
    }
    BOOST_TEST(t.at("verdict").get<std::string>() == weakest);
  }
}

const json* Margin(const json& theorem, const std::string& name) {
  for (const json& m : theorem.at("inverse_margins")) {
    if (m.at("assumption") == name) return &m;
  }
  return nullptr;
}

std::string List6(const std::array<double, 6>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < 6; ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_certify_cli)

// The paper's gains with paper-s2 (the default): both theorems proven, every certificate accepted; the bisected
// inverse margins of Theorem 1 agree with their closed forms from the report's own bounds.
BOOST_AUTO_TEST_CASE(paper_gains_full_loop) {
  ScratchDir dir("certify_paper");
  const auto r = RunCli("verify --json --certificate cert.json", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("mode") == "certify");
  BOOST_TEST(j.at("verdict") == "proven");
  BOOST_TEST(j.at("exit_code") == 0);
  CheckConsistent(j);
  const json& t1 = Theorem(j, "theorem1");
  BOOST_TEST(t1.at("verdict") == "proven");
  BOOST_TEST(Theorem(j, "theorem2").at("verdict") == "proven");
  // Closed forms at fixed μ: the condition is e₂(0)ᵢ + δᵢ‖g‖₁ < β₁ per channel, so the smallest β₁ is the largest
  // peak_e2 bound, and the largest factor on every e₂(0) is minᵢ (β₁ − ultimate_e2ᵢ)/e₂(0)ᵢ.
  double peak = 0.0;
  double e2_scale = INFINITY;
  const json& e2_initial = j.at("assumptions").at("e2_initial");
  std::array<double, 12> ultimate{};
  for (const json& b : t1.at("bounds")) {
    if (b.at("id") == "peak_e2") peak = std::max(peak, b.at("value").get<double>());
    if (b.at("id") == "ultimate_e2") ultimate[b.at("channel").get<std::size_t>()] = b.at("value").get<double>();
  }
  for (std::size_t ch = 0; ch < 12; ++ch) {
    const double e0 = e2_initial[ch].get<double>();
    if (e0 > 0) e2_scale = std::min(e2_scale, (2.0 - ultimate[ch]) / e0);
  }
  const json* beta = Margin(t1, "beta1 (beta2, beta3 scaled with it)");
  BOOST_TEST_REQUIRE(beta != nullptr);
  const double beta_limit = beta->at("limit").get<double>();
  BOOST_TEST(beta_limit >= peak);                 // proven there: above the threshold
  BOOST_TEST(beta_limit <= peak * (1 + 1.01e-3));  // within the bisection's tolerance
  // e₂(0)ᵢ + δᵢ‖g‖₁ < β₁ is sufficient, so the factor on e₂(0) reaches at least e2_scale (the split bound of
  // Theorem 1 may prove more); the bisected limit is tight: proven at it, not proven 0.2 % beyond (re-run here
  // with --assume, independently of the bisection).
  const json* scale = Margin(t1, "e2_initial_scale");
  BOOST_TEST_REQUIRE(scale != nullptr);
  const double f = scale->at("limit").get<double>();
  BOOST_TEST(f >= e2_scale / (1 + 1.01e-3));
  for (const double factor : {f, f * 1.002}) {
    std::string list = "e2_initial: [";
    for (std::size_t ch = 0; ch < 12; ++ch) {
      char buffer[40];
      std::snprintf(buffer, sizeof(buffer), "%.17g", e2_initial[ch].get<double>() * factor);
      list += (ch ? ", " : "") + std::string(buffer);
    }
    uuvsmc::test::Write(dir.path() / "e2.yaml", list + "]\n");
    const json scaled = json::parse(RunCli("verify --json --assume e2.yaml", dir.path()).out);
    BOOST_TEST((Theorem(scaled, "theorem1").at("verdict") == "proven") == (factor == f), factor);
  }
  // Every proven condition has its certificate in the file, and the checker accepts them all.
  const json cert = json::parse(uuvsmc::test::ReadAll(dir.path() / "cert.json"));
  std::size_t proven = 0;
  for (const json& t : j.at("theorems")) {
    for (const json& c : t.at("conditions")) proven += c.at("certificate").is_string() && c.at("holds") ? 1 : 0;
  }
  std::size_t stored = 0;
  for (const json& t : cert.at("theorems")) stored += t.at("certificates").size();
  BOOST_TEST(stored == proven);
  const Outcome o = Check(dir.path() / "cert.json");
  BOOST_TEST(o.exit_code == 0, o.line);
  BOOST_TEST(o.line == "valid: 19 certificates (6 decomposition-lmi, 1 hurwitz-2, 12 sliding-l1)\n");
  // The text report: the verdict line and the certificate line.
  const auto text = RunCli("verify --mode certify", dir.path());
  BOOST_TEST(text.exit_code == 0);
  BOOST_TEST(text.out.find("theorem1: proven\n") != std::string::npos);
  BOOST_TEST(text.out.find("\nverdict: proven (exit code 0)\n") != std::string::npos);
  BOOST_TEST(text.out.find("  lipschitz = 6.094565615624448: derived from vehicle paper and scenario paper-s2") !=
             std::string::npos);
}

// Certificates of the paper-s1 controller-only gains, the BlueROV2 example and random gain sets are accepted;
// tampered copies are rejected, each with its claim.
BOOST_AUTO_TEST_CASE(checker_accepts_what_verify_writes_and_rejects_tampering) {
  ScratchDir dir("certify_check");
  uuvsmc::test::Write(dir.path() / "c.yaml", "controller: {type: fstsmc}\n");
  const auto r = RunCli("verify --gains c.yaml --scenario paper-s1 --certificate c.json", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  BOOST_TEST(Check(dir.path() / "c.json").line == "valid: 6 certificates (6 decomposition-lmi)\n");
  const std::string rov = std::string(UUVSMC_SOURCE_DIR) + "/examples/bluerov2-heavy/gains.yaml";
  BOOST_TEST(RunCli("verify --gains '" + rov + "' --vehicle bluerov2-heavy --certificate rov.json", dir.path())
                 .exit_code == 0);
  BOOST_TEST(Check(dir.path() / "rov.json").exit_code == 0);
  // Random positive gains, log-uniform over six decades (K₁…K₄, C), controller only.
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0);
  for (int n = 0; n < 2; ++n) {
    std::string yaml = "controller:\n  type: fstsmc\n";
    for (const char* key : {"C", "K1", "K2", "K3", "K4"}) {
      std::array<double, 6> v{};
      for (double& x : v) x = std::pow(10.0, exponent(rng));
      yaml += std::string("  ") + key + ": " + List6(v) + "\n";
    }
    uuvsmc::test::Write(dir.path() / "rand.yaml", yaml);
    const auto rr = RunCli("verify --gains rand.yaml --json --certificate rand.json", dir.path());
    BOOST_TEST(rr.exit_code == 0, yaml);  // every positive gain set is certified (proofs/vdot_family.md)
    BOOST_TEST(Check(dir.path() / "rand.json").exit_code == 0, yaml);
  }
  // Tampering with a real certificate.
  const json good = json::parse(uuvsmc::test::ReadAll(dir.path() / "c.json"));
  {
    json j = good;
    json& e = j["theorems"][0]["certificates"][0]["matrices"][1]["entries"][4];  // Pi1abc (2,2)
    // The numerator moved by one (the result written in lowest terms, as the file format requires).
    const Rational q = *exact::Parse(e.get<std::string>());
    e = exact::ToString(Rational(boost::multiprecision::numerator(q) + 1, boost::multiprecision::denominator(q)));
    uuvsmc::test::Write(dir.path() / "t.json", j.dump());
    const Outcome o = Check(dir.path() / "t.json");
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line.rfind("invalid: theorem2.decomposition (dof 0): matrix Pi1abc entry (2,2) = ", 0) == 0, o.line);
  }
  {
    json j = good;
    j["gains"]["controller"]["K3"][2] = "1/3";
    uuvsmc::test::Write(dir.path() / "t.json", j.dump());
    const Outcome o = Check(dir.path() / "t.json");
    BOOST_TEST(o.exit_code == 1);
    BOOST_TEST(o.line.rfind("invalid: theorem2.decomposition (dof 2): number k3 = ", 0) == 0, o.line);
    BOOST_TEST(o.line.find("is not the gains' K3[2] = 1/3") != std::string::npos);
  }
  {
    json j = good;
    j["theorems"][0]["certificates"][5]["matrices"].erase(4);  // Pi2abc_minus_t2Pi of psi
    uuvsmc::test::Write(dir.path() / "t.json", j.dump());
    BOOST_TEST(Check(dir.path() / "t.json").line ==
               "invalid: theorem2.decomposition (dof 5): matrix Pi2abc_minus_t2Pi is missing\n");
  }
}

// A small β₁ refutes Theorem 1 (the bang-bang counterexample confirmed by simulation), which leaves Y unbounded and
// Theorem 2 inconclusive: exit code 1.
BOOST_AUTO_TEST_CASE(refuted_observer) {
  ScratchDir dir("certify_refuted");
  uuvsmc::test::Write(dir.path() / "g.yaml", "observer: {type: eshsmo, beta1: 0.01}\n");
  const auto r = RunCli("verify --gains g.yaml --json", dir.path());
  BOOST_TEST(r.exit_code == 1);
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("verdict") == "refuted");
  CheckConsistent(j);
  bool confirmed = false;
  for (const json& c : Theorem(j, "theorem1").at("conditions")) {
    if (c.at("verdict") == "refuted") confirmed = confirmed || c.at("counterexample").at("confirmed_by_simulation");
  }
  BOOST_TEST(confirmed);
  BOOST_TEST(Theorem(j, "theorem2").at("verdict") == "inconclusive");
  BOOST_TEST(Theorem(j, "theorem2").at("conditions")[0].at("id") == "theorem2.gamma_dot_bound");
}

// --assume > the gains file's assumptions: > the scenario file's > derived, each with its provenance line.
BOOST_AUTO_TEST_CASE(assumptions_precedence_and_provenance) {
  ScratchDir dir("certify_assume");
  uuvsmc::test::Write(dir.path() / "s.yaml",
                      "base: paper-s1\nname: mine\nassumptions: {lipschitz: 9, kappa_fraction: 0.25, z0_bound: 0.5}\n");
  uuvsmc::test::Write(dir.path() / "g.yaml",
                      "controller: {type: fstsmc}\nassumptions: {lipschitz: 3, s0_bound: 2, kappa_fraction: 0.3}\n");
  uuvsmc::test::Write(dir.path() / "a.yaml", "lipschitz: 2\ngamma_dot_bound: [0.1, 0.1, 0.1, 0.2, 0.2, 0.2]\n");
  const auto r = RunCli("verify --gains g.yaml --scenario s.yaml --assume a.yaml --json", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  const json& a = j.at("assumptions");
  BOOST_TEST(a.at("lipschitz") == 2.0);
  BOOST_TEST(a.at("kappa_fraction") == 0.3);
  BOOST_TEST(a.at("z0_bound")[0] == 0.5);
  BOOST_TEST(a.at("s0_bound")[3] == 2.0);
  BOOST_TEST(a.at("gamma_dot_bound")[4] == 0.2);
  const json& p = j.at("assumption_provenance");
  BOOST_TEST_REQUIRE(p.size() == 10u);
  BOOST_TEST(p[3] == "lipschitz = 2: --assume a.yaml");
  BOOST_TEST(p[6] == "gamma_dot_bound = [0.1, 0.1, 0.1, 0.2, 0.2, 0.2]: --assume a.yaml");
  BOOST_TEST(p[7] == "s0_bound = 2 (all 6): the assumptions: section of gains file g.yaml");
  BOOST_TEST(p[9] == "kappa_fraction = 0.3: the assumptions: section of gains file g.yaml");
  BOOST_TEST(p[8] == "z0_bound = 0.5 (all 6): the assumptions: section of scenario file s.yaml");
  BOOST_TEST(p[2].get<std::string>().rfind("angular_rate_bound = 1: assumed", 0) == 0);
  // Theorem 2 used the given Y: its inverse margin reports it.
  BOOST_TEST(Theorem(j, "theorem2").at("inverse_margins")[0].at("current") == 0.2);
}

BOOST_AUTO_TEST_CASE(bad_input) {
  ScratchDir dir("certify_bad");
  const auto mode = RunCli("verify --mode proof", dir.path());
  BOOST_TEST(mode.exit_code == 2);
  BOOST_TEST(mode.err == "uuvsmc: --mode = proof: certify (default) | audit\n");
  BOOST_TEST(RunCli("verify --mode", dir.path()).exit_code == 2);
  BOOST_TEST(RunCli("verify --assume nowhere.yaml", dir.path()).exit_code == 2);
  uuvsmc::test::Write(dir.path() / "a.yaml", "lipschitz: 0\n");
  const auto zero = RunCli("verify --assume a.yaml", dir.path());
  BOOST_TEST(zero.exit_code == 2);
  BOOST_TEST(zero.err == "uuvsmc: lipschitz = 0: a finite number > 0\n");
  uuvsmc::test::Write(dir.path() / "a.yaml", "lambda: [1, -2]\n");
  BOOST_TEST(RunCli("verify --assume a.yaml", dir.path()).err ==
             "uuvsmc: lambda[1] = -2: a number > 0: Lambda = blockdiag(lambda1 I, lambda2 I) must be positive "
             "definite\n");
  uuvsmc::test::Write(dir.path() / "a.yaml", "lipschits: 1\n");
  BOOST_TEST(RunCli("verify --assume a.yaml", dir.path()).err.rfind("uuvsmc: lipschits = (unknown key): one of ", 0) ==
             0);
  uuvsmc::test::Write(dir.path() / "a.yaml", "lipschitz: 1\n");
  const auto audit_assume = RunCli("verify --mode audit --assume a.yaml", dir.path());
  BOOST_TEST(audit_assume.exit_code == 2);
  BOOST_TEST(audit_assume.err.rfind("uuvsmc: --assume = a.yaml: certify mode only", 0) == 0);
  const auto audit_cert = RunCli("verify --mode audit --certificate c.json", dir.path());
  BOOST_TEST(audit_cert.exit_code == 2);
  BOOST_TEST(audit_cert.err.rfind("uuvsmc: --certificate = c.json: certify mode only", 0) == 0);
  // An unwritable certificate target: exit 2 naming it, before any work, and nothing written.
  const auto missing = RunCli("verify --certificate no/such/dir/c.json", dir.path());
  BOOST_TEST(missing.exit_code == 2);
  BOOST_TEST(missing.err.rfind("uuvsmc: --certificate = no/such/dir/c.json: ", 0) == 0, missing.err);
  std::filesystem::create_directory(dir.path() / "adir");
  const auto directory = RunCli("verify --certificate adir", dir.path());
  BOOST_TEST(directory.exit_code == 2);
  BOOST_TEST(directory.err.rfind("uuvsmc: --certificate = adir: ", 0) == 0, directory.err);
  BOOST_TEST(uuvsmc::test::CountEntries(dir.path()) == 2);  // a.yaml and adir (empty): nothing written
}

BOOST_AUTO_TEST_SUITE_END()
