// `uuvsmc verify` end to end (src/cli/cmd_verify.cpp): exit codes, the JSON schema of docs/verification.md, and
// values against hand derivations (the same as checks_test, here through the executable).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "run_cli.hpp"
#include "verify_test_helpers.hpp"

namespace {

using nlohmann::json;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

const json* FindCheck(const json& checks, const std::string& id, const json& dof) {
  for (const json& c : checks) {
    if (c.at("id") == id && c.at("dof") == dof) return &c;
  }
  return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_cli)

BOOST_AUTO_TEST_CASE(json_for_the_paper_gains) {
  ScratchDir dir("verify_json");
  const auto r = RunCli("verify --mode audit --json", dir.path());
  BOOST_TEST(r.exit_code == 1);
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("all_hold") == false);
  BOOST_TEST(j.at("theorem1_hold") == false);
  BOOST_TEST(j.at("theorem2_hold") == false);
  const json& checks = j.at("checks");
  BOOST_TEST_REQUIRE(checks.is_array());
  std::set<std::string> ids;
  for (const json& c : checks) {
    ids.insert(c.at("id").get<std::string>());
    BOOST_TEST((c.at("dof").is_null() || (c.at("dof").is_number_integer() && c.at("dof") >= 0 && c.at("dof") <= 5)));
    BOOST_TEST(c.at("equation").is_string());
    BOOST_TEST(c.at("required").is_boolean());
    BOOST_TEST(c.at("holds").is_boolean());
    BOOST_TEST((c.at("margin").is_number() || c.at("margin").is_null()));
    BOOST_TEST(c.at("certified").is_boolean());
    BOOST_TEST(c.at("note").is_string());
  }
  for (const char* id : {"observer.hurwitz", "observer.P_pd", "observer.P1prime_pd", "observer.P2prime_pd",
                         "controller.m_gt_2", "controller.Pi_pd", "controller.Pi1_pd", "controller.Pi2_pd",
                         "controller.paper_inequality", "lemma4.exponent_range"}) {
    BOOST_TEST(ids.count(id) == 1, id);
  }
  // controller.Pi1_pd, x: λ_min of Π₁ (m = 3, K₁ = ½, K₂ = 0.01, K₃ = K₄ = 10⁻³) by the closed-form cubic.
  const json* pi1 = FindCheck(checks, "controller.Pi1_pd", 0);
  BOOST_TEST_REQUIRE(pi1 != nullptr);
  const double lmin = uuvsmc_verify_test::SymmetricEigenvalues3(uuvsmc_verify_test::HandPi1(3.0, 0.5, 0.01, 1e-3, 1e-3))[0];
  BOOST_TEST(std::abs(pi1->at("value").get<double>() - lmin) < 1e-9);
  // Its verdict is decided exactly (kind condition: Π₁ ≻ 0 can fail), its margin is scale-free (≤ 1), negative here.
  BOOST_TEST(pi1->at("certificate") == "exact");
  BOOST_TEST(pi1->at("kind") == "condition");
  BOOST_TEST(pi1->at("margin").get<double>() < 0.0);
  BOOST_TEST(FindCheck(checks, "controller.Pi_pd", 0)->at("kind") == "always");
  BOOST_TEST(FindCheck(checks, "observer.P_lyapunov", nullptr)->at("kind") == "identity");
  BOOST_TEST(pi1->at("required") == true);
  BOOST_TEST(pi1->at("holds") == false);
  BOOST_TEST(pi1->at("certified") == true);
  BOOST_TEST(pi1->at("equation") == "(46)");
  // The printed inequality and Lemma 4's printed range are on the record, not required.
  BOOST_TEST(FindCheck(checks, "controller.paper_inequality", 3)->at("required") == false);
  BOOST_TEST(FindCheck(checks, "lemma4.exponent_range", nullptr)->at("required") == false);
  BOOST_TEST(FindCheck(checks, "controller.m_gt_2", nullptr)->at("margin") == 1.0);
  // The undefined c₁ is null, not a number.
  BOOST_TEST(FindCheck(checks, "observer.c1_pos", nullptr)->at("margin").is_null());
  // Bounds: T₃ is not defined for the paper's gains.
  bool saw_t3 = false;
  for (const json& b : j.at("bounds")) {
    if (b.at("id") == "T3") {
      saw_t3 = true;
      BOOST_TEST(b.at("defined") == false);
      BOOST_TEST(b.at("value").is_null());
      BOOST_TEST(b.at("reason").get<std::string>().rfind("not defined:", 0) == 0);
    }
  }
  BOOST_TEST(saw_t3);
}

BOOST_AUTO_TEST_CASE(table_and_a_gains_file) {
  ScratchDir dir("verify_table");
  const auto r = RunCli("verify --mode audit", dir.path());
  BOOST_TEST(r.exit_code == 1);
  BOOST_TEST(r.out.find("controller.Pi1_pd") != std::string::npos);
  BOOST_TEST(r.out.find("required checks do not hold") != std::string::npos);
  // Gains that satisfy the corrected condition: Theorem 2's required checks all hold (Theorem 1's cannot).
  {
    std::ofstream f(dir.path() / "good.yaml");
    f << "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [1,1,1,1,1,1], K2: [1,1,1,1,1,1],\n"
         "              K3: [1,1,1,1,1,1], K4: [10,10,10,10,10,10] }\n"
         "observer: { type: eshsmo }\n";  // with an observer: full scope (scope_test.cpp has controller-only)
  }
  const auto g = RunCli("verify --mode audit --gains good.yaml --json", dir.path());
  BOOST_TEST(g.exit_code == 1);
  const json j = json::parse(g.out);
  BOOST_TEST(j.at("theorem2_hold") == true);
  BOOST_TEST(j.at("theorem1_hold") == false);
  for (const json& b : j.at("bounds")) {
    if (b.at("id") == "T3") {
      BOOST_TEST(b.at("defined") == true);
      BOOST_TEST(b.at("simulation").at("all_within_bound") == true);
      BOOST_TEST(b.at("simulation").at("max_ratio").get<double>() < 1.0);
    }
  }
  // A gains file for another observer is bad input (exit 2).
  {
    std::ofstream f(dir.path() / "ffteso.yaml");
    f << "observer: { type: ffteso }\n";
  }
  BOOST_TEST(RunCli("verify --mode audit --gains ffteso.yaml", dir.path()).exit_code == 2);
  BOOST_TEST(RunCli("verify --mode audit --gains missing.yaml", dir.path()).exit_code == 2);
}

BOOST_AUTO_TEST_CASE(the_reduced_loop_simulation_keeps_to_its_step_budget_and_says_what_it_skipped, *boost::unit_test::label("slow")) {
  // K₁…K₄ = 1e-3 (the condition of Theorem 2 holds: m²k₃k₄ = 9e-6 > k₂²[m³k₃/(m−1) + (2m−1)²k₁²] = 1.35e-8):
  // the per-run bounds of the reduced loop (from the spread of initial states, Γ̇ ≡ 0) are huge, and the RK4
  // covered them step by step (95–137 s of wall time). Within the budget the runs that have not met their target
  // are not evaluated: all_within_bound is false, the count and the note say so.
  ScratchDir dir("verify_budget");
  {
    std::ofstream f(dir.path() / "slow.yaml");
    f << "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [0.001,0.001,0.001,0.001,0.001,0.001],\n"
         "              K2: [0.001,0.001,0.001,0.001,0.001,0.001], K3: [0.001,0.001,0.001,0.001,0.001,0.001],\n"
         "              K4: [0.001,0.001,0.001,0.001,0.001,0.001] }\n";
  }
  const auto r = RunCli("verify --mode audit --gains slow.yaml --json", dir.path());
  BOOST_TEST_REQUIRE((r.exit_code == 0 || r.exit_code == 1), "stderr: " << r.err);
  const json j = json::parse(r.out);
  int t3 = 0, skipped = 0;
  for (const json& b : j.at("bounds")) {
    if (b.at("id") != "T3" || b.at("simulation").is_null()) continue;
    ++t3;
    const json& sim = b.at("simulation");
    const int n = sim.at("runs_not_evaluated").get<int>();
    if (n == 0) continue;
    ++skipped;
    BOOST_TEST(sim.at("all_within_bound") == false);
    BOOST_TEST(n <= sim.at("runs").get<int>());
    const std::string note = sim.at("note").get<std::string>();
    BOOST_TEST(note.find("not evaluated") != std::string::npos, note);
    BOOST_TEST(note.find("over the budget of 125000 steps per run") != std::string::npos, note);
    BOOST_TEST(sim.at("max_ratio").get<double>() < 1.0);  // no evaluated run exceeded its bound
  }
  BOOST_TEST(t3 == 6);
  BOOST_TEST(skipped > 0);
  // The text report names the skipped runs too.
  const auto text = RunCli("verify --mode audit --gains slow.yaml", dir.path());
  BOOST_TEST(text.out.find("NOT EVALUATED (step budget)") != std::string::npos, text.out);
  // The paper's gains: every simulated bound is evaluated, nothing skipped, the verdicts those of the JSON above
  // (json_for_the_paper_gains).
  const json paper = json::parse(RunCli("verify --mode audit --json", dir.path()).out);
  for (const json& b : paper.at("bounds")) {
    if (!b.at("simulation").is_null()) BOOST_TEST(b.at("simulation").at("runs_not_evaluated") == 0);
  }
}

BOOST_AUTO_TEST_SUITE_END()
