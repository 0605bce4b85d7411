// `uuvsmc verify --vehicle` and `tune --vehicle` end to end: L_k and M_D are derived from the vehicle in use
// (verify::DeriveAssumptions) and reported with their provenance, checked against hand computations from the
// vehicles' published numbers (von Benzon et al. 2022, Table A1 for the BlueROV2 Heavy, as docs/vehicles.md
// transcribes it); the paper's vehicle keeps every verdict of the library's defaults.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

using nlohmann::json;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

/// The largest singular value of [0 1; −k, −d] in closed form: σ² = (F² + √(F⁴ − 4k²))/2, F² = 1 + k² + d².
double HandBlockNorm(double k, double d) {
  const double f2 = 1.0 + k * k + d * d;
  return std::sqrt(0.5 * (f2 + std::sqrt(f2 * f2 - 4.0 * k * k)));
}

/// The BlueROV2 Heavy of von Benzon et al. 2022, Table A1, written out here: M_ii = m + A_ii (x, y, z),
/// I_ii + A_ii (φ, θ, ψ); D_ii the linear damping; G₄₄ = G₅₅ = W z_G − B z_B = −B·(−0.01) with z_G = 0,
/// B = ρ g ∇ = 1000·9.82·0.0134 N.
struct HandRov {
  double m_ii[6] = {13.5 + 6.36, 13.5 + 7.12, 13.5 + 18.68, 0.26 + 0.189, 0.23 + 0.135, 0.37 + 0.222};
  double d_ii[6] = {13.7, 0.0, 33.0, 0.0, 0.8, 0.0};
  double g_ii[6] = {0.0, 0.0, 0.0, 0.01 * 1000.0 * 9.82 * 0.0134, 0.01 * 1000.0 * 9.82 * 0.0134, 0.0};

  [[nodiscard]] double Lipschitz() const {
    double best = 0.0;
    for (int i = 0; i < 6; ++i) best = std::max(best, HandBlockNorm(g_ii[i] / m_ii[i], d_ii[i] / m_ii[i]));
    return best;
  }
  /// paper-s2: |v̇_f,x| = |v̇_f,y| ≤ 0.3·0.05; |τ̇_D,i| ≤ 1000·0.05, divided by M_ii (M is diagonal: r_G = 0).
  [[nodiscard]] double Xdot2PaperS2() const {
    double sum = 2.0 * 0.015 * 0.015;
    for (const double m : m_ii) sum += (50.0 / m) * (50.0 / m);
    return std::sqrt(sum);
  }
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos, "missing: " << from);
  return text.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_vehicle)

BOOST_AUTO_TEST_CASE(bluerov2_heavy_reports_the_constants_of_its_published_numbers) {
  ScratchDir dir("verify_vehicle_rov");
  const HandRov hand;
  const auto r = RunCli("verify --mode audit --vehicle bluerov2-heavy --json", dir.path());
  BOOST_TEST(r.exit_code == 1);  // Theorem 1 cannot hold (docs/verification.md "Consequence for tuning")
  const json j = json::parse(r.out);
  const json& a = j.at("assumptions");
  BOOST_TEST(a.at("lipschitz").get<double>() == hand.Lipschitz(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a.at("xdot2_bound").get<double>() == hand.Xdot2PaperS2(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::fabs(hand.Lipschitz() - 4.2523) < 1e-4);  // the pitch block: [0 1; −3.605, −2.192]
  BOOST_TEST(j.at("vehicle").at("name") == "bluerov2-heavy");
  BOOST_TEST(j.at("vehicle").at("source") == "built-in");
  BOOST_TEST(j.at("scenario") == "paper-s2");
  const json& lines = j.at("assumption_provenance");
  BOOST_TEST_REQUIRE(lines.size() == 7u);
  BOOST_TEST(lines[1].get<std::string>().starts_with("lipschitz = 4.2523"));
  BOOST_TEST(lines[2].get<std::string>().find("scenario paper-s2") != std::string::npos);

  // The text report names the vehicle and prints every provenance line.
  const auto text = RunCli("verify --mode audit --vehicle bluerov2-heavy", dir.path());
  BOOST_TEST(text.exit_code == 1);
  BOOST_TEST(text.out.find("vehicle: bluerov2-heavy (built-in); scenario: paper-s2") != std::string::npos);
  for (const json& line : lines) BOOST_TEST(text.out.find("  " + line.get<std::string>() + "\n") != std::string::npos);

  // paper-s1 has no current and no disturbance: M_D = 0, L_k unchanged.
  const json s1 = json::parse(RunCli("verify --mode audit --vehicle bluerov2-heavy --scenario paper-s1 --json", dir.path()).out);
  BOOST_TEST(s1.at("assumptions").at("xdot2_bound").get<double>() == 0.0);
  BOOST_TEST(s1.at("assumptions").at("lipschitz").get<double>() == hand.Lipschitz(),
             boost::test_tools::tolerance(1e-12));
  // An unknown scenario is bad input naming the flag.
  const auto bad = RunCli("verify --mode audit --scenario nowhere", dir.path());
  BOOST_TEST(bad.exit_code == 2);
  BOOST_TEST(bad.err.rfind("uuvsmc: --scenario = nowhere", 0) == 0, "stderr: " << bad.err);
}

BOOST_AUTO_TEST_CASE(a_vehicle_file_that_changes_only_the_damping_moves_lk_as_the_hand_formula_says) {
  ScratchDir dir("verify_vehicle_damping");
  const auto shown = RunCli("show vehicle bluerov2-heavy", dir.path());
  BOOST_TEST_REQUIRE(shown.exit_code == 0);
  {
    std::ofstream f(dir.path() / "damped.yaml");
    f << Replace(shown.out, "linear_damping: [13.7, 0, 33, 0, 0.8, 0]", "linear_damping: [13.7, 0, 33, 0.5, 2.4, 0]");
  }
  HandRov hand;
  const double original = hand.Lipschitz();
  hand.d_ii[3] = 0.5;
  hand.d_ii[4] = 2.4;
  const json j = json::parse(RunCli("verify --mode audit --vehicle damped.yaml --json", dir.path()).out);
  const double lk = j.at("assumptions").at("lipschitz").get<double>();
  BOOST_TEST(lk == hand.Lipschitz(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(lk > original + 1.0);  // the pitch block's damping term grows from 2.19 to 6.58 1/s
  // Damping does not enter M_D.
  BOOST_TEST(j.at("assumptions").at("xdot2_bound").get<double>() == hand.Xdot2PaperS2(),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(j.at("vehicle").at("source") == "damped.yaml");
}

BOOST_AUTO_TEST_CASE(the_papers_vehicle_keeps_every_verdict_of_the_default_assumptions) {
  ScratchDir dir("verify_vehicle_paper");
  const auto r = RunCli("verify --mode audit --json", dir.path());
  const json j = json::parse(r.out);
  // The derived L_k: the roll block with G₄₄ = 4187.5·9.81·0.493, M₄₄ = 3702, D₄₄ = 9810 (Sec. 5.1).
  BOOST_TEST(j.at("assumptions").at("lipschitz").get<double>() ==
                 HandBlockNorm(4187.5 * 9.81 * 0.493 / 3702.0, 9810.0 / 3702.0),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(j.at("vehicle").at("name") == "paper");
  // The library with the committed rounded defaults (L_k = 6.0946, M_D = 0.028581) gives the same verdicts.
  const uuvsmc::verify::VerifyReport lib = uuvsmc::verify::RunVerification(
      uuvsmc::control::FstsmcGains{}, uuvsmc::observer::EshsmoGains{}, uuvsmc::verify::VerifyOptions{});
  BOOST_TEST(r.exit_code == (lib.all_hold ? 0 : 1));
  BOOST_TEST(j.at("all_hold") == lib.all_hold);
  BOOST_TEST(j.at("theorem1_hold") == lib.theorem1_hold);
  BOOST_TEST(j.at("theorem2_hold") == lib.theorem2_hold);
  const json& checks = j.at("checks");
  BOOST_TEST_REQUIRE(checks.size() == lib.checks.size());
  for (std::size_t i = 0; i < lib.checks.size(); ++i) {
    const uuvsmc::verify::Check& c = lib.checks[i];
    BOOST_TEST(checks[i].at("id") == c.id);
    BOOST_TEST(checks[i].at("holds") == c.holds, c.id);
    BOOST_TEST(checks[i].at("certificate") == uuvsmc::verify::ToString(c.certificate), c.id);
  }
  const json& bounds = j.at("bounds");
  BOOST_TEST_REQUIRE(bounds.size() == lib.bounds.size());
  for (std::size_t i = 0; i < lib.bounds.size(); ++i) {
    BOOST_TEST(bounds[i].at("defined") == lib.bounds[i].bound.defined(), lib.bounds[i].id);
  }
}

BOOST_AUTO_TEST_CASE(tune_on_bluerov2_heavy_names_it_and_its_gains_pass_verify_on_it, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_vehicle_rov");
  // --constraints audit: the paper's split, whose gain condition is re-derived below.
  const auto t =
      RunCli("tune --vehicle bluerov2-heavy --objective bound --constraints audit --quiet --out rov.yaml", dir.path());
  BOOST_TEST_REQUIRE(t.exit_code == 0, "stderr: " << t.err);
  BOOST_TEST(t.out.find("vehicle: bluerov2-heavy (built-in); scenario: paper-s1") != std::string::npos);
  BOOST_TEST(t.out.find("  lipschitz = 4.2523") != std::string::npos);
  BOOST_TEST(t.out.find("  xdot2_bound = 0:") != std::string::npos);  // paper-s1: no disturbance, no current
  const auto v = RunCli("verify --mode audit --gains rov.yaml --vehicle bluerov2-heavy", dir.path());
  BOOST_TEST(v.exit_code == 0, v.out);
  // Independently of verify: the corrected gain condition (41) per DOF, m²K₃K₄ − K₂²[m³K₃/(m−1) + (2m−1)²K₁²] > 0.
  const uuvsmc::io::GainsFile g = uuvsmc::io::LoadGainsYaml(dir.path() / "rov.yaml", "rov.yaml");
  const double m = g.fstsmc.m;
  for (int i = 0; i < 6; ++i) {
    const double k1 = g.fstsmc.K1[i], k2 = g.fstsmc.K2[i], k3 = g.fstsmc.K3[i], k4 = g.fstsmc.K4[i];
    BOOST_TEST(m * m * k3 * k4 - k2 * k2 * (m * m * m * k3 / (m - 1.0) + (2.0 * m - 1.0) * (2.0 * m - 1.0) * k1 * k1) >
               0.0);
  }
}

BOOST_AUTO_TEST_SUITE_END()
