// Verify scope (docs/verification.md "Scope"): a gains file with no observer section or observer `none` is checked
// in controller scope (Theorem 2 only); the paper's observer keeps the full scope.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

using nlohmann::json;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;

constexpr const char* kGoodController =
    "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [1,1,1,1,1,1], K2: [1,1,1,1,1,1],\n"
    "              K3: [1,1,1,1,1,1], K4: [10,10,10,10,10,10] }\n";


bool HasPrefix(const json& checks, const std::string& prefix) {
  for (const json& c : checks) {
    if (c.at("id").get<std::string>().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_scope)

BOOST_AUTO_TEST_CASE(controller_only_file_with_good_gains_passes) {
  ScratchDir dir("scope_good");
  Write(dir.path() / "good.yaml", kGoodController);
  const auto r = RunCli("verify --mode audit --gains good.yaml --json", dir.path());
  BOOST_TEST(r.exit_code == 0, r.out);
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("scope") == "controller");
  BOOST_TEST(j.at("all_hold") == true);
  BOOST_TEST(j.at("theorem2_hold") == true);
  BOOST_TEST(j.at("theorem1_hold").is_null());  // not evaluated
  BOOST_TEST(!HasPrefix(j.at("checks"), "observer."));
  BOOST_TEST(!HasPrefix(j.at("checks"), "lemma2."));
  BOOST_TEST(HasPrefix(j.at("checks"), "controller."));
  BOOST_TEST(HasPrefix(j.at("checks"), "lemma4."));
  for (const json& b : j.at("bounds")) BOOST_TEST(b.at("id") == "T3");
  BOOST_TEST(j.at("bounds").size() == 6u);
  // The text report says so in one line.
  const auto t = RunCli("verify --mode audit --gains good.yaml", dir.path());
  BOOST_TEST(t.exit_code == 0);
  BOOST_TEST(t.out.find("scope: controller (Theorem 2) — the gains file has no observer; Theorem 1 not evaluated") !=
             std::string::npos);
  // observer `none` is the same loop with measured state
  Write(dir.path() / "none.yaml", std::string(kGoodController) + "observer: { type: none }\n");
  const auto n = RunCli("verify --mode audit --gains none.yaml --json", dir.path());
  BOOST_TEST(n.exit_code == 0);
  BOOST_TEST(json::parse(n.out).at("scope") == "controller");
}

BOOST_AUTO_TEST_CASE(paper_controller_gains_controller_only_fail) {
  ScratchDir dir("scope_paper");
  Write(dir.path() / "paper.yaml", "controller: { type: fstsmc }\n");  // every key left out: the paper's gains
  const auto r = RunCli("verify --mode audit --gains paper.yaml --json", dir.path());
  BOOST_TEST(r.exit_code == 1);
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("scope") == "controller");
  BOOST_TEST(j.at("all_hold") == false);
  int failing = 0;
  for (const json& c : j.at("checks")) {
    if (c.at("required") == true && c.at("holds") == false) ++failing;
  }
  BOOST_TEST(failing == 18);  // Π₁, gain condition and b₃ in every DOF (docs/verification.md)
}

BOOST_AUTO_TEST_CASE(a_file_with_the_paper_observer_is_full_scope) {
  ScratchDir dir("scope_full");
  Write(dir.path() / "obs.yaml", std::string(kGoodController) + "observer: { type: eshsmo }\n");
  const auto r = RunCli("verify --mode audit --gains obs.yaml --json", dir.path());
  BOOST_TEST(r.exit_code == 1);  // Theorem 1 cannot hold (paper_errors.md E5, E6)
  const json j = json::parse(r.out);
  BOOST_TEST(j.at("scope") == "full");
  BOOST_TEST(j.at("theorem1_hold") == false);
  BOOST_TEST(j.at("theorem2_hold") == true);
  BOOST_TEST(HasPrefix(j.at("checks"), "observer."));
  // the default (paper's gains) is full scope and unchanged
  const json d = json::parse(RunCli("verify --mode audit --json", dir.path()).out);
  BOOST_TEST(d.at("scope") == "full");
  BOOST_TEST(HasPrefix(d.at("checks"), "observer."));
}

BOOST_AUTO_TEST_CASE(library_scope_option) {
  uuvsmc::verify::VerifyOptions o;
  o.scope = uuvsmc::verify::VerifyScope::kController;
  const auto r = uuvsmc::verify::RunVerification({}, {}, o);
  BOOST_TEST((r.scope == uuvsmc::verify::VerifyScope::kController));
  BOOST_TEST(!r.theorem1_hold);
  for (const auto& c : r.checks) BOOST_TEST(c.id.rfind("observer.", 0) != 0u);
  o.scope = uuvsmc::verify::VerifyScope::kFull;
  BOOST_TEST(uuvsmc::verify::RunVerification({}, {}, o).checks.size() > r.checks.size());
}

BOOST_AUTO_TEST_SUITE_END()
