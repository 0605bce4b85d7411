// The certify report (io/certify_report.hpp) on a hand-made TheoremReport: conditions not proven listed first,
// `holds` exactly (verdict == proven), the ratio simulated/certified, the combined verdict and exit code, the
// provenance lines; and the certificate file holds only proven conditions, with exact rationals.
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "uuvsmc/io/certify_report.hpp"

namespace {

namespace v = uuvsmc::verify;

v::TheoremReport Report() {
  v::TheoremReport t;
  t.id = "theorem2";
  t.statement = "a statement";
  v::Condition proven{"c.proven", 0, std::nullopt, "ref", v::Verdict::kProven, 0.25, "ok", v::ProofCertificate{"k", {}, {}}, std::nullopt};
  v::Condition refuted{"c.refuted", 1, std::nullopt, "ref", v::Verdict::kRefuted, -0.5, "bad", std::nullopt,
                       v::Counterexample{"reduced loop", {1.0}, 2.0, 3.0, 1.5, true}};
  v::Condition open{"c.open", 2, std::nullopt, "ref", v::Verdict::kInconclusive, 0.0, "?", std::nullopt, std::nullopt};
  t.conditions = {proven, refuted, open};
  t.verdict = v::Combine({proven.verdict, refuted.verdict, open.verdict});
  t.bounds = {v::CertifiedBound{"T3", 0, 4.0, "s", "m", 1.0}, v::CertifiedBound{"T3", 1, std::nullopt, "s", "m", 1.0}};
  t.inverse_margins = {v::InverseMargin{"gamma_dot_bound", 0.05, std::nullopt, "largest"}};
  return t;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(certify_report)

BOOST_AUTO_TEST_CASE(json_and_text) {
  v::CertifyAssumptions a;
  a.provenance = {"lipschitz = 2: --assume a.yaml"};
  const uuvsmc::io::CertifyContext context{"g.yaml", "paper", "built-in", "paper-s1"};
  const nlohmann::json j = nlohmann::json::parse(uuvsmc::io::CertifyReportJson({Report()}, a, context));
  BOOST_TEST(j.at("verdict") == "refuted");  // one refuted condition refutes the theorem
  BOOST_TEST(j.at("exit_code") == 1);
  const auto& c = j.at("theorems")[0].at("conditions");
  BOOST_TEST(c[0].at("holds") == true);
  BOOST_TEST(c[1].at("holds") == false);
  BOOST_TEST(c[2].at("holds") == false);
  BOOST_TEST(c[0].at("certificate") == "k");
  BOOST_TEST(c[1].at("counterexample").at("confirmed_by_simulation") == true);
  const auto& b = j.at("theorems")[0].at("bounds");
  BOOST_TEST(b[0].at("ratio") == 0.25);  // simulated 1 / certified 4
  BOOST_TEST(b[1].at("value").is_null());
  BOOST_TEST(b[1].at("ratio").is_null());
  BOOST_TEST(j.at("assumption_provenance")[0] == "lipschitz = 2: --assume a.yaml");
  const std::string text = uuvsmc::io::CertifyReportText({Report()}, a, context);
  const auto refuted = text.find("c.refuted"), open = text.find("c.open"), proven = text.find("c.proven");
  BOOST_TEST((refuted < open && open < proven));  // failing first: refuted, inconclusive, then proven
  BOOST_TEST(text.find("counterexample (reduced loop): value = 3 against 1.5 at t = 2 s, confirmed by simulation") !=
             std::string::npos);
  BOOST_TEST(text.find("\nverdict: refuted (exit code 1)\n") != std::string::npos);
  BOOST_TEST(text.find("largest limit of gamma_dot_bound: none found in the search range (current 0.05)") !=
             std::string::npos);
  // An empty list of theorems has shown nothing: inconclusive, exit code 3.
  BOOST_TEST(nlohmann::json::parse(uuvsmc::io::CertifyReportJson({}, a, context)).at("exit_code") == 3);
}

BOOST_AUTO_TEST_CASE(certificate_file_has_only_proven_conditions_in_rationals) {
  uuvsmc::control::FstsmcGains g;
  v::CertifyAssumptions a;
  a.xdot2_bound.fill(0.1);
  const nlohmann::json j = nlohmann::json::parse(uuvsmc::io::CertificateJson({Report()}, g, std::nullopt, a, {}));
  BOOST_TEST(j.at("theorems")[0].at("certificates").size() == 1u);
  BOOST_TEST(j.at("theorems")[0].at("certificates")[0].at("condition") == "c.proven");
  BOOST_TEST(j.at("gains").at("observer").is_null());
  BOOST_TEST(j.at("gains").at("controller").at("K1")[0] == "1/2");
  BOOST_TEST(j.at("assumptions").at("xdot2_bound")[3] == "3602879701896397/36028797018963968");  // 0.1 exactly
  BOOST_TEST(j.at("assumptions").at("gamma_dot_bound").is_null());
}

BOOST_AUTO_TEST_SUITE_END()
