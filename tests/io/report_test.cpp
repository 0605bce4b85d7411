// The verify and tune report writers (io/verify_report.hpp, io/tune_report.hpp) report the library's verdicts:
// the JSON's all_hold / theorem verdicts / checks are the VerifyReport's, the text's failing list is
// verify::FailingRequiredChecks, and tune's failure line names each failing required check with its margin.
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/io/tune_report.hpp"
#include "uuvsmc/io/verify_report.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

namespace verify = uuvsmc::verify;
namespace io = uuvsmc::io;

verify::VerifyReport PaperReport(verify::VerifyScope scope, verify::VerifyOptions* options) {
  options->simulate_bounds = false;
  options->scope = scope;
  return verify::RunVerification({}, {}, *options);
}

std::string LastLine(const std::string& text) {
  const std::size_t end = text.size() - 1;  // the final newline
  const std::size_t start = text.rfind('\n', end - 1);
  return text.substr(start + 1, end - start - 1);
}

verify::Check MakeCheck(std::string id, std::optional<int> dof, bool required, bool holds, double margin) {
  verify::Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.required = required;
  c.holds = holds;
  c.margin = margin;
  c.certificate = verify::Certificate::kAgreed;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(io_reports)

BOOST_AUTO_TEST_CASE(verify_json_carries_the_reports_verdicts_and_checks) {
  verify::VerifyOptions o;
  const verify::VerifyReport r = PaperReport(verify::VerifyScope::kFull, &o);
  const nlohmann::json j = nlohmann::json::parse(io::VerifyReportJson(r, o, ""));
  BOOST_TEST(j["all_hold"].get<bool>() == r.all_hold);
  BOOST_TEST(j["scope"] == "full");
  BOOST_TEST(j["theorem1_hold"].get<bool>() == r.theorem1_hold);
  BOOST_TEST(j["theorem2_hold"].get<bool>() == r.theorem2_hold);
  BOOST_TEST(j["gains"] == "paper");
  BOOST_TEST_REQUIRE(j["checks"].size() == r.checks.size());
  for (std::size_t k = 0; k < r.checks.size(); ++k) {
    const verify::Check& c = r.checks[k];
    const nlohmann::json& jc = j["checks"][k];
    BOOST_TEST(jc["id"] == c.id);
    BOOST_TEST(jc["holds"].get<bool>() == c.holds);
    BOOST_TEST(jc["certificate"] == verify::ToString(c.certificate));
    if (std::isfinite(c.margin)) {
      BOOST_TEST(jc["margin"].get<double>() == c.margin);  // shortest round-trip text: exact
    } else {
      BOOST_TEST(jc["margin"].is_null());
    }
  }
  BOOST_TEST(j["assumptions"]["lipschitz"].get<double>() == o.assumptions.lipschitz);

  verify::VerifyOptions oc;
  const verify::VerifyReport rc = PaperReport(verify::VerifyScope::kController, &oc);
  const nlohmann::json jc = nlohmann::json::parse(io::VerifyReportJson(rc, oc, "g.yaml"));
  BOOST_TEST(jc["scope"] == "controller");
  BOOST_TEST(jc["theorem1_hold"].is_null());
  BOOST_TEST(jc["gains"] == "g.yaml");
}

BOOST_AUTO_TEST_CASE(verify_text_lists_the_failing_required_checks) {
  // The paper's gains fail required checks (docs/paper_errors.md); the closing line counts and names exactly the
  // checks FailingRequiredChecks returns, out of the required ones.
  verify::VerifyOptions o;
  const verify::VerifyReport r = PaperReport(verify::VerifyScope::kFull, &o);
  BOOST_TEST_REQUIRE(!r.all_hold);
  const auto failing = verify::FailingRequiredChecks(r.checks);
  int required = 0;
  for (const verify::Check& c : r.checks) required += c.required ? 1 : 0;
  const std::string text = io::VerifyReportText(r, o, "the paper's gains");
  BOOST_TEST(text.rfind("uuvsmc verify: the paper's gains\n", 0) == 0);
  const std::string last = LastLine(text);
  const std::string head = std::to_string(failing.size()) + " of " + std::to_string(required) +
                           " required checks do not hold: ";
  BOOST_TEST_REQUIRE(last.rfind(head, 0) == 0, last);
  std::size_t pos = head.size();
  for (const verify::Check* c : failing) {
    const std::string name = c->dof ? c->id + "[" + uuvsmc::kDofNames[*c->dof] + "]" : c->id;
    BOOST_TEST(last.compare(pos, name.size(), name) == 0, name);
    pos += name.size() + 2;  // ", "
  }
  BOOST_TEST(pos == last.size() + 2);
}

BOOST_AUTO_TEST_CASE(tune_lines_name_the_failing_checks_and_count_the_required_ones) {
  uuvsmc::tune::TuneResult r;
  r.verification.checks = {MakeCheck("controller.m_gt_2", std::nullopt, true, true, 1.0),
                           MakeCheck("controller.Pi1_pd", 2, true, false, -0.25),
                           MakeCheck("controller.paper_inequality", 0, false, false, -3.0),
                           MakeCheck("lemma4.c_pos", 5, true, false, -1e-3)};
  BOOST_TEST(io::TuneVerifyFailureLine(r) ==
             "uuvsmc tune: the returned point fails verify (audit mode, controller scope); nothing written: "
             "controller.Pi1_pd[z] margin -0.25 (agreed) lemma4.c_pos[psi] margin -0.001 (agreed)\n");
  BOOST_TEST(io::TuneWrittenLine(r, "g.yaml") ==
             "verify (audit mode, controller scope, interval certificates): all 3 required checks hold; "
             "wrote g.yaml\n");
}

// With a certify run (ConstraintSet::kCertify) the lines say what certify mode decided: the conditions that are not
// proven, or Theorem 2 proven with the count of the conditions that carry a certificate (here 2 of 3).
BOOST_AUTO_TEST_CASE(tune_lines_of_a_certify_run_name_theorem2_and_count_its_certificates) {
  uuvsmc::tune::TuneResult r;
  verify::TheoremReport t;
  t.id = "theorem2";
  verify::Condition m;
  m.id = "theorem2.m_gt_2";
  m.verdict = verify::Verdict::kProven;
  verify::Condition d;
  d.id = "theorem2.decomposition";
  d.dof = 3;
  d.verdict = verify::Verdict::kProven;
  d.certificate = verify::ProofCertificate{"decomposition-lmi", {}, {}};
  verify::Condition e = d;
  e.dof = 4;
  t.conditions = {m, d, e};
  r.certification.theorems = {t};
  r.certification.verdict = verify::Verdict::kProven;
  BOOST_TEST(io::TuneWrittenLine(r, "g.yaml") ==
             "verify (certify mode): Theorem 2 proven, 2 certificates; wrote g.yaml\n");
  r.certification.theorems[0].conditions[2].verdict = verify::Verdict::kInconclusive;
  r.certification.theorems[0].conditions[2].reason = "not positive definite";
  r.certification.verdict = verify::Verdict::kInconclusive;
  BOOST_TEST(io::TuneVerifyFailureLine(r) ==
             "uuvsmc tune: the returned point is not proven by verify (certify mode, Theorem 2 inconclusive); "
             "nothing written: theorem2.decomposition[theta] inconclusive (not positive definite)\n");
}

BOOST_AUTO_TEST_SUITE_END()
