// The campaign report's envelope (src/report/campaign_envelope.cpp, docs/report.md): its figure carries the columns
// of envelope.csv (read here with a plain line splitter) with its caption's grid and count; a truncated or damaged
// envelope.csv, one without its columns, or one summary.json names that is missing is exit 2 with one line naming
// the file (and the line) and leaves the folder unchanged; a campaign that did not record the envelope says so.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "report_data.hpp"
#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::test::CliResult;
using uuvsmc::test::CountLines;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ReportData;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Snapshot;
using uuvsmc::test::Write;

/// 3 samples of paper-s1 (1 s, RK4, no observer) into dir/camp, recording `record`.
void Campaign(const fs::path& dir, const std::string& record) {
  Write(dir / "c.yaml", "campaign:\n  name: env\n  base: { scenario: paper-s1, controller: fstsmc, observer: none, "
                        "integrator: rk4, t_end: 1 }\n  samples: 3\n  seed: 2\n  vary:\n    eta0[5]: { uniform: "
                        "[-30, 30] }\n  record: " + record + "\n");
  const CliResult r = RunCli("campaign c.yaml --out camp", dir);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, "stderr: " << r.err);
}

/// The first item of the report's campaign section.
nlohmann::json FirstItem(const fs::path& dir) {
  const CliResult r = RunCli("report camp", dir);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return ReportData(ReadAll(dir / "camp" / "report.html"))["sections"][0]["items"][0];
}

/// Exit 2, exactly `line` on stderr, nothing changed.
void CheckRefused(const fs::path& dir, const std::string& line) {
  const auto before = Snapshot(dir);
  const CliResult r = RunCli("report camp", dir);
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err.rfind(line, 0) == 0, r.err);
  BOOST_TEST((Snapshot(dir) == before));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_envelope_figure_carries_envelope_csv) {
  ScratchDir dir("report_envelope");
  Campaign(dir.path(), "[rmse, status, envelope]");
  const nlohmann::json item = FirstItem(dir.path());
  BOOST_REQUIRE(item.contains("figure"));
  const nlohmann::json& fig = item["figure"];
  BOOST_TEST(fig["id"] == "fig-envelope");
  const std::string caption = fig["caption"];
  BOOST_TEST(caption.find("over the 3 ok samples") != std::string::npos, caption);
  BOOST_TEST(caption.find("200 equal time buckets of 0.005 s over [0, 1] s") != std::string::npos, caption);
  BOOST_TEST(caption.find("type 7") != std::string::npos, caption);
  // envelope.csv by a plain splitter: header, then 200 rows of 39 numbers.
  std::istringstream in(ReadAll(dir.path() / "camp" / "envelope.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  BOOST_REQUIRE(rows.size() == 200u);
  const nlohmann::json& traces = fig["traces"];
  BOOST_REQUIRE(traces.size() == 36u);  // 6 DOF × min, P5, P95, P50, max, nominal
  for (const nlohmann::json& t : traces) {
    const std::string column = t["meta"]["column"];
    const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
    BOOST_REQUIRE_MESSAGE(c < header.size(), column);
    BOOST_REQUIRE(t["y"].size() == rows.size());
    for (std::size_t j = 0; j < rows.size(); ++j) {
      BOOST_TEST(t["x"][j].get<double>() == rows[j][0]);
      BOOST_TEST(t["y"][j].get<double>() == rows[j][c]);
    }
  }
  BOOST_TEST(traces[2]["fill"] == "tonexty");  // P95 filled down to P5, the trace before it
  BOOST_TEST(traces[1]["meta"]["column"] == "x_p5");
  BOOST_TEST(traces[2]["meta"]["column"] == "x_p95");
  BOOST_TEST(traces[5]["meta"]["column"] == "x_nominal");
  BOOST_TEST(traces[5]["name"] == "nominal run");
}

BOOST_AUTO_TEST_CASE(a_damaged_envelope_csv_is_bad_input_naming_the_file_and_the_line) {
  ScratchDir dir("report_envelope_bad");
  Campaign(dir.path(), "[rmse, status, envelope]");
  const fs::path csv = dir.path() / "camp" / "envelope.csv";
  const std::string full = ReadAll(csv);
  BOOST_REQUIRE(CountLines(full) == 201);
  Write(csv, full.substr(0, full.size() - 25));  // the last row cut: line 201 without its newline
  CheckRefused(dir.path(), "uuvsmc: camp/envelope.csv = line 201: a complete row ending in a newline (the file is "
                           "truncated)\n");
  std::string damaged = full;
  std::size_t at = 0;
  for (int i = 0; i < 4; ++i) at = damaged.find('\n', at) + 1;  // the start of line 5
  damaged.insert(damaged.find(',', at) + 1, "x");
  Write(csv, damaged);
  CheckRefused(dir.path(), "uuvsmc: camp/envelope.csv = line 5: a number in column t_from (found \"x");
  Write(csv, "t,t_from,t_to\n0.5,0,1\n");
  CheckRefused(dir.path(), "uuvsmc: camp/envelope.csv = (header): envelope.csv of uuvsmc campaign");
  fs::remove(csv);
  CheckRefused(dir.path(), "uuvsmc: camp/envelope.csv = (missing): the envelope.csv that summary.json names");
}

BOOST_AUTO_TEST_CASE(a_campaign_without_the_envelope_says_so) {
  ScratchDir dir("report_envelope_none");
  Campaign(dir.path(), "[rmse, status]");
  BOOST_TEST(!fs::exists(dir.path() / "camp" / "envelope.csv"));
  const nlohmann::json item = FirstItem(dir.path());
  BOOST_REQUIRE(item.contains("missing"));
  BOOST_TEST(item["missing"]["text"].get<std::string>().find("did not record") != std::string::npos);
}
