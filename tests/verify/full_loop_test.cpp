// Theorem 2's falsification and the full closed loop (docs/certify.md "Theorem 2: falsification in the reduced
// and the full loop"): the gain sets for which Theorem 2 is refuted (a gain ≤ 0) or inconclusive (m ≤ 2) are the
// ones control::Fstsmc rejects as bad input, so their counterexamples are of the reduced loop (44) alone and say
// so. Checked independently: the controller's constructor and `uuvsmc simulate` / `uuvsmc verify` (child
// processes) reject the same gains with exit code 2 naming the field, and write nothing.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/verify/certify_controller.hpp"

namespace {

namespace v = uuvsmc::verify;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

v::CertifyAssumptions Assumptions(double y, double s0) {
  v::CertifyAssumptions a;
  a.gamma_dot_bound = uuvsmc::Vector6::Constant(y);
  a.s0_bound = uuvsmc::Vector6::Constant(s0);
  a.z0_bound = uuvsmc::Vector6::Zero();
  return a;
}

const v::Condition* Find(const v::TheoremReport& r, const std::string& id, int dof) {
  for (const v::Condition& c : r.conditions) {
    if (c.id == id && c.dof == dof) return &c;
  }
  return nullptr;
}

/// The field control::Fstsmc's constructor names when it rejects the gains; empty when it accepts them.
std::string RejectedField(const uuvsmc::control::FstsmcGains& gains) {
  try {
    const uuvsmc::control::Fstsmc controller(uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper()), gains);
  } catch (const uuvsmc::InputError& e) {
    return e.field();
  }
  return {};
}

bool Contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_SUITE(theorem2_full_loop)

BOOST_AUTO_TEST_CASE(negative_k4_is_refuted_on_the_reduced_loop_and_the_full_loop_rejects_the_gains) {
  uuvsmc::control::FstsmcGains gains;
  gains.K4[2] = -0.001;  // z: K₄ < 0
  v::Theorem2Options o;
  o.falsification_runs = 2;
  o.max_steps = 20000;
  const v::TheoremReport r = v::CertifyTheorem2(gains, Assumptions(0.0, 1.0), o);
  BOOST_TEST((r.verdict == v::Verdict::kRefuted));
  const v::Condition* c = Find(r, "theorem2.gains_positive", 2);
  BOOST_TEST_REQUIRE(c != nullptr);
  BOOST_TEST((c->verdict == v::Verdict::kRefuted));
  BOOST_TEST_REQUIRE(c->counterexample.has_value());
  const v::Counterexample& ce = *c->counterexample;
  BOOST_TEST(ce.confirmed_by_simulation);  // by the reduced loop, the model Theorem 2 is stated for
  BOOST_TEST(ce.value >= 10.0 * ce.limit);
  // The real controller rejects the gains (its own constructor, not the certifier's text) ...
  BOOST_TEST(RejectedField(gains) == "controller.K4[2]");
  // ... and the counterexample and the reason say that the full loop was not simulated, and why.
  BOOST_TEST(Contains(ce.description, "reduced loop (44)"));
  BOOST_TEST(Contains(ce.description, "full loop not simulated"));
  BOOST_TEST(Contains(ce.description, "controller.K4[2]"));
  BOOST_TEST(Contains(c->reason, "full loop not simulated"));
  // The DOFs with positive gains carry no such note (they have no counterexample at all).
  for (int i : {0, 1, 3, 4, 5}) {
    const v::Condition* p = Find(r, "theorem2.gains_positive", i);
    BOOST_TEST_REQUIRE(p != nullptr);
    BOOST_TEST((p->verdict == v::Verdict::kProven));
    BOOST_TEST(!p->counterexample.has_value());
  }
}

BOOST_AUTO_TEST_CASE(m_2_is_inconclusive_and_its_worst_trajectory_is_of_the_reduced_loop) {
  uuvsmc::control::FstsmcGains gains;
  gains.m = 2.0;
  v::Theorem2Options o;
  o.falsification_runs = 2;
  o.max_steps = 2000;
  const v::TheoremReport r = v::CertifyTheorem2(gains, Assumptions(0.05, 1.0), o);
  BOOST_TEST((r.verdict == v::Verdict::kInconclusive));
  BOOST_TEST(RejectedField(gains) == "controller.m");
  for (int i = 0; i < 6; ++i) {
    const v::Condition* c = Find(r, "theorem2.decomposition", i);
    BOOST_TEST_REQUIRE(c != nullptr);
    BOOST_TEST((c->verdict == v::Verdict::kInconclusive));
    BOOST_TEST_REQUIRE(c->counterexample.has_value());
    BOOST_TEST(!c->counterexample->confirmed_by_simulation);
    BOOST_TEST(std::isfinite(c->counterexample->value));
    BOOST_TEST(Contains(c->counterexample->description, "full loop not simulated"));
    BOOST_TEST(Contains(c->counterexample->description, "controller.m"));
  }
}

BOOST_AUTO_TEST_CASE(simulate_and_verify_reject_the_refuted_and_the_inconclusive_gains) {
  ScratchDir dir("t2_full_loop");
  {
    std::ofstream f(dir.path() / "k4.yaml");
    f << "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [0.5,0.5,0.5,0.5,0.5,0.5],\n"
         "              K2: [0.01,0.01,0.01,0.01,0.01,0.01], K3: [0.001,0.001,0.001,0.001,0.001,0.001],\n"
         "              K4: [0.001,0.001,-0.001,0.001,0.001,0.001] }\n";
  }
  {
    std::ofstream f(dir.path() / "m2.yaml");
    f << "controller: { type: fstsmc, m: 2 }\n";
  }
  for (const auto& [file, field] : {std::pair<std::string, std::string>{"k4.yaml", "controller.K4[2]"},
                                    std::pair<std::string, std::string>{"m2.yaml", "controller.m"}}) {
    const auto s = RunCli("simulate paper-s1 --integrator rk4 --t-end 1 --gains " + file + " --out run --log-sliding",
                          dir.path());
    BOOST_TEST(s.exit_code == 2, file);
    BOOST_TEST(Contains(s.err, field), file << ": " << s.err);
    BOOST_TEST(!std::filesystem::exists(dir.path() / "run" / "trajectory.csv"), file);
    const auto w = RunCli("verify --gains " + file, dir.path());
    BOOST_TEST(w.exit_code == 2, file);
    BOOST_TEST(Contains(w.err, field), file << ": " << w.err);
  }
  // The same command with valid gains runs and logs s (so the rejection above is the gains', not the command's).
  {
    std::ofstream f(dir.path() / "ok.yaml");
    f << "controller: { type: fstsmc, m: 3 }\n";
  }
  const auto ok = RunCli("simulate paper-s1 --integrator rk4 --t-end 1 --gains ok.yaml --out run --log-sliding",
                         dir.path());
  BOOST_TEST(ok.exit_code == 0, ok.err);
  std::ifstream csv(dir.path() / "run" / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  BOOST_TEST(Contains(header, "s_3"));
}

BOOST_AUTO_TEST_SUITE_END()
