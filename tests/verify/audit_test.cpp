// Audit mode keeps the record of the paper: every entry E1, E2, … of docs/paper_errors.md that names a check of
// docs/verification.md finds it in the audit report (RunVerification on the paper's gains: the JSON and the text
// table) with the verdict the register states; entries that name bounds find them in the report; entries that
// name neither cite a proof under proofs/ that exists.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/io/verify_report.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::control::FstsmcGains;
using uuvsmc::observer::EshsmoGains;

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  BOOST_REQUIRE_MESSAGE(in.good(), "cannot read " << p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Entry {
  std::string number;  // "E5"
  std::set<std::string> checks, bounds, proofs;
};

/// The rows "| E<n> | … |" of the register, with the check ids, bound ids and proof files they cite.
std::vector<Entry> RegisterEntries(const std::string& text) {
  std::vector<Entry> out;
  const std::regex row(R"(^\| (E\d+) \|(.*)$)");
  const std::regex check(R"(`((?:observer|controller|lemma\d)\.[A-Za-z0-9_]+)`)");
  const std::regex bound(R"(\bbounds? ((?:T\d(?:_[a-z0-9_]+)?(?:, | and )?)+))");
  const std::regex tid(R"(T\d)");
  const std::regex proof(R"(proofs/[a-z0-9_]+\.md)");
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    Entry e;
    e.number = m[1];
    const std::string body = m[2];
    for (auto it = std::sregex_iterator(body.begin(), body.end(), check); it != std::sregex_iterator(); ++it) {
      e.checks.insert((*it)[1]);
    }
    for (auto it = std::sregex_iterator(body.begin(), body.end(), bound); it != std::sregex_iterator(); ++it) {
      const std::string list = (*it)[1];
      for (auto t = std::sregex_iterator(list.begin(), list.end(), tid); t != std::sregex_iterator(); ++t) {
        e.bounds.insert(t->str());
      }
    }
    for (auto it = std::sregex_iterator(body.begin(), body.end(), proof); it != std::sregex_iterator(); ++it) {
      e.proofs.insert(it->str());
    }
    out.push_back(std::move(e));
  }
  return out;
}

/// The verdicts the register states for the paper's gains (docs/paper_errors.md, and its "What holds as printed").
const std::map<std::string, bool>& RegisterVerdicts() {
  static const std::map<std::string, bool> v = {
      {"controller.paper_inequality", false}, {"controller.gain_condition", false},
      {"controller.Pi1_pd", false},           {"controller.Pi2_pd", true},
      {"controller.eq50_lower_bound", false}, {"lemma4.b_pos", false},
      {"lemma4.exponent_range", false},       {"lemma4.exponent_range_corrected", true},
      {"lemma4.d_pos", true},                 {"observer.b0_pos", false},
      {"observer.b0_pos_as_printed", false},  {"observer.c1_pos", false},
      {"observer.Mprime_printed", false},     {"observer.P2prime_identity", true},
      {"lemma2.negativity_as_stated", false}, {"observer.c0_pos", true},
  };
  return v;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_audit)

BOOST_AUTO_TEST_CASE(every_register_entry_appears_in_the_audit_report_with_its_verdict) {
  const fs::path root = UUVSMC_SOURCE_DIR;
  const std::vector<Entry> entries = RegisterEntries(ReadFile(root / "docs" / "paper_errors.md"));
  BOOST_TEST_REQUIRE(entries.size() >= 17u);

  uuvsmc::verify::VerifyOptions o;
  o.simulate_bounds = false;
  const uuvsmc::verify::VerifyReport r = uuvsmc::verify::RunVerification(FstsmcGains{}, EshsmoGains{}, o);
  const nlohmann::json j = nlohmann::json::parse(uuvsmc::io::VerifyReportJson(r, o, "", {}));
  const std::string text = uuvsmc::io::VerifyReportText(r, o, "the paper's gains", {});

  int entries_with_checks = 0;
  std::set<std::string> seen_ids;
  for (const Entry& e : entries) {
    BOOST_TEST_CONTEXT(e.number) {
      BOOST_TEST(!(e.checks.empty() && e.bounds.empty() && e.proofs.empty()), "cites no check, bound or proof");
      entries_with_checks += e.checks.empty() ? 0 : 1;
      for (const std::string& id : e.checks) {
        seen_ids.insert(id);
        int found = 0;
        for (const auto& c : j.at("checks")) {
          if (c.at("id") != id) continue;
          ++found;
          const auto v = RegisterVerdicts().find(id);
          BOOST_TEST_REQUIRE((v != RegisterVerdicts().end()), id << " has no verdict in this test's register copy");
          BOOST_TEST(c.at("holds").get<bool>() == v->second, id);
          // The verdict is certified (exact or a settled enclosure) or the quantity is not defined (c₁).
          const std::string cert = c.at("certificate");
          BOOST_TEST((cert == "exact" || cert == "agreed" || (cert == "not_applicable" && !v->second)), id << " " << cert);
        }
        BOOST_TEST(found > 0, id << " is not in the audit report");
        // The text table has its row (the first, for a per-DOF check), with the same verdict word: columns check,
        // dof, equation, req, kind, holds.
        const std::regex text_row("(^|\n)" + std::regex_replace(id, std::regex(R"(\.)"), R"(\.)") +
                                  R"( +\S+ +.+? +(yes|no) +(condition|identity|always) +(yes|NO) )");
        std::smatch m;
        BOOST_TEST_REQUIRE(std::regex_search(text, m, text_row), id << " has no row in the text report");
        BOOST_TEST((m[4] == "yes") == RegisterVerdicts().at(id), id);
      }
      for (const std::string& t : e.bounds) {
        bool found = false;
        for (const auto& b : j.at("bounds")) found = found || b.at("id") == t;
        BOOST_TEST(found, t << " is not among the report's bounds");
      }
      for (const std::string& p : e.proofs) BOOST_TEST(fs::exists(root / p), p);
    }
  }
  // Most entries are established by checks; the ones this test knows all occur in the register.
  BOOST_TEST(entries_with_checks >= 12);
  for (const auto& [id, holds] : RegisterVerdicts()) BOOST_TEST(seen_ids.count(id) == 1, id);
}

BOOST_AUTO_TEST_CASE(the_checks_that_cannot_fail_are_the_ones_the_catalogue_lists) {
  // docs/verification.md "Checks that cannot fail": one row per check with its kind; the library's kinds agree, in
  // full scope, and every check not listed is a condition.
  const std::string doc = ReadFile(fs::path(UUVSMC_SOURCE_DIR) / "docs" / "verification.md");
  const std::size_t from = doc.find("### Checks that cannot fail");
  BOOST_TEST_REQUIRE(from != std::string::npos);
  const std::string section = doc.substr(from, doc.find("\n#", from + 1) - from);
  const std::regex row(R"(\| `([a-z0-9]+\.[A-Za-z0-9_]+)` \| (identity|always) \|)");
  std::map<std::string, std::string> listed;
  for (auto it = std::sregex_iterator(section.begin(), section.end(), row); it != std::sregex_iterator(); ++it) {
    listed[(*it)[1]] = (*it)[2];
  }
  BOOST_TEST_REQUIRE(listed.size() == 14u);
  uuvsmc::verify::VerifyOptions o;
  o.simulate_bounds = false;
  const uuvsmc::verify::VerifyReport r = uuvsmc::verify::RunVerification(FstsmcGains{}, EshsmoGains{}, o);
  int fixed = 0;
  for (const uuvsmc::verify::Check& c : r.checks) {
    const auto it = listed.find(c.id);
    const std::string expected = it == listed.end() ? "condition" : it->second;
    BOOST_TEST(uuvsmc::verify::ToString(c.kind) == expected, c.id);
    if (it != listed.end()) {
      BOOST_TEST(c.required, c.id);
      BOOST_TEST(c.holds, c.id);  // and, for the paper's (admissible) gains, it holds
      ++fixed;
    }
  }
  BOOST_TEST(fixed == 34);  // 8 observer checks, 2 + 4 × 6 controller and Lemma 4 checks
}

BOOST_AUTO_TEST_SUITE_END()
