// `uuvsmc report` on bad input (docs/report.md): a PATH that is no known output, a truncated or damaged CSV (the
// file and the line named), an --out that cannot take the report; each is exit 2 (exit 4 for a file the system
// cannot write) with one line on stderr, and leaves nothing behind (the folder's snapshot is unchanged). Also the
// CSV readers on crafted text, and the data a simulate report carries, compared with trajectory.csv row by row.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "report/csv.hpp"
#include "report_data.hpp"
#include "run_cli.hpp"
#include "uuvsmc/core/status.hpp"

namespace {

namespace fs = std::filesystem;
using uuvsmc::test::CliResult;
using uuvsmc::test::CountLines;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ReportData;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Snapshot;

/// A 1 s paper-s2 run (ESHSMO), 11 CSV rows, into dir/o.
void Simulate(const fs::path& dir) {
  const CliResult r = RunCli("simulate paper-s2 --t-end 1 --csv-every 100 --log-sliding --out o", dir);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, "stderr: " << r.err);
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_path_that_is_no_known_output_is_bad_input) {
  ScratchDir dir("report_unknown");
  fs::create_directories(dir.path() / "empty");
  uuvsmc::test::Write(dir.path() / "x.json", "{\"a\": 1}\n");
  uuvsmc::test::Write(dir.path() / "x.txt", "hello\n");
  const auto before = Snapshot(dir.path());
  for (const std::string path : {"empty", "x.json", "x.txt", "missing"}) {
    const CliResult r = RunCli("report " + path, dir.path());
    BOOST_TEST_CONTEXT(path) {
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(CountLines(r.err) == 1);
      BOOST_TEST(r.err.rfind("uuvsmc: PATH = " + path + ": a simulate --out folder", 0) == 0, r.err);
    }
  }
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_truncated_or_damaged_csv_names_the_file_and_the_line) {
  ScratchDir dir("report_truncated");
  Simulate(dir.path());
  const fs::path csv = dir.path() / "o" / "trajectory.csv";
  const std::string full = ReadAll(csv);
  BOOST_REQUIRE(CountLines(full) == 12);  // header + 11 rows
  // Cut in the middle of the last row: line 12 has no newline.
  uuvsmc::test::Write(csv, full.substr(0, full.size() - 40));
  auto before = Snapshot(dir.path());
  CliResult r = RunCli("report o", dir.path());
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err == "uuvsmc: o/trajectory.csv = line 12: a complete row ending in a newline (the file is "
                      "truncated)\n");
  BOOST_TEST((Snapshot(dir.path()) == before));
  // Row 4 (line 5) cut short but ended by a newline.
  std::size_t line_start = 0;
  for (int i = 0; i < 4; ++i) line_start = full.find('\n', line_start) + 1;
  const std::size_t line_end = full.find('\n', line_start);
  const std::string damaged = full.substr(0, line_start) + full.substr(line_start, 30) + full.substr(line_end);
  uuvsmc::test::Write(csv, damaged);
  before = Snapshot(dir.path());
  r = RunCli("report o", dir.path());
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err.rfind("uuvsmc: o/trajectory.csv = line 5: a row of ", 0) == 0, r.err);
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(an_out_that_cannot_take_the_report_leaves_nothing) {
  ScratchDir dir("report_out");
  Simulate(dir.path());
  fs::create_directories(dir.path() / "adir");
  const auto before = Snapshot(dir.path());
  CliResult r = RunCli("report o --out missing/r.html", dir.path());
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(r.err == "uuvsmc: --out = missing/r.html: a file name in an existing directory\n");
  r = RunCli("report o --out adir", dir.path());
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(r.err == "uuvsmc: --out = adir: a file name (it is a directory)\n");
  r = RunCli("report o --out /proc/uuvsmc-report.html", dir.path());
  BOOST_TEST(r.exit_code == 4);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err.rfind("uuvsmc: cannot write /proc/uuvsmc-report.html: ", 0) == 0, r.err);
  BOOST_TEST((Snapshot(dir.path()) == before));
  BOOST_TEST(!fs::exists("/proc/uuvsmc-report.html"));
}

BOOST_AUTO_TEST_CASE(a_simulate_report_carries_every_row_of_the_csv_it_shows) {
  ScratchDir dir("report_simulate");
  Simulate(dir.path());
  const CliResult r = RunCli("report o", dir.path());
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string html = ReadAll(dir.path() / "o" / "report.html");
  BOOST_TEST(html.find("</html>") != std::string::npos);
  const nlohmann::json data = ReportData(html);
  BOOST_TEST(data["kind"] == "simulate");
  // Re-read the CSV here with a plain line splitter (independent of the report's reader).
  std::ifstream in(dir.path() / "o" / "trajectory.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::size_t b = 0;;) {
    const std::size_t c = line.find(',', b);
    header.push_back(line.substr(b, c == std::string::npos ? c : c - b));
    if (c == std::string::npos) break;
    b = c + 1;
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::size_t b = 0;;) {
      const std::size_t c = line.find(',', b);
      row.push_back(std::stod(line.substr(b, c == std::string::npos ? c : c - b)));
      if (c == std::string::npos) break;
      b = c + 1;
    }
    rows.push_back(row);
  }
  BOOST_REQUIRE(rows.size() == 11U);
  std::set<std::string> ids;
  int checked = 0;
  for (const auto& section : data["sections"]) {
    for (const auto& item : section["items"]) {
      if (!item.contains("figure")) continue;
      ids.insert(item["figure"]["id"].get<std::string>());
      for (const auto& trace : item["figure"]["traces"]) {
        const std::string column = trace["meta"]["column"];
        const auto it = std::find(header.begin(), header.end(), column);
        if (it == header.end() || trace["type"] != "scatter") continue;
        const std::size_t c = static_cast<std::size_t>(it - header.begin());
        BOOST_TEST_CONTEXT(item["figure"]["id"] << " " << column) {
          BOOST_REQUIRE(trace["x"].size() == rows.size());
          for (std::size_t i = 0; i < rows.size(); ++i) {
            BOOST_TEST(trace["x"][i].get<double>() == rows[i][0]);
            BOOST_TEST(trace["y"][i].get<double>() == rows[i][c]);
          }
        }
        ++checked;
      }
    }
  }
  BOOST_TEST(checked == 6 * 2 + 6 + 8 + 12 + 12 + 12 + 6);  // pose + ref, error, thrust, τ, v_f, τ_MD, s
  for (const char* id : {"fig-trajectory-3d", "fig-pose", "fig-error", "fig-thrust", "fig-tau", "fig-observer-current",
                         "fig-observer-disturbance", "fig-sliding"}) {
    BOOST_TEST(ids.count(id) == 1U, id);
  }
}

BOOST_AUTO_TEST_CASE(csv_readers_on_crafted_text) {
  using uuvsmc::report::ParseNumericCsv;
  using uuvsmc::report::ParseTextCsv;
  const auto t = ParseNumericCsv("t,a\n0,1.5\n0.1,nan\n0.2,\n", "f.csv");
  BOOST_TEST(t.rows == 3U);
  BOOST_TEST(t.Get("a", "f.csv")[0] == 1.5);
  BOOST_TEST(std::isnan(t.Get("a", "f.csv")[1]));
  BOOST_TEST(std::isnan(t.Get("a", "f.csv")[2]));
  BOOST_CHECK_THROW((void)t.Get("b", "f.csv"), uuvsmc::InputError);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const uuvsmc::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BOOST_TEST(message([] { (void)ParseNumericCsv("t,a\n0,1\n1,2", "f.csv"); }) ==
             "f.csv = line 3: a complete row ending in a newline (the file is truncated)");
  BOOST_TEST(message([] { (void)ParseNumericCsv("t,a\n0,1\n1\n", "f.csv"); }) ==
             "f.csv = line 3: a row of 2 fields like the header (it has 1)");
  BOOST_TEST(message([] { (void)ParseNumericCsv("t,a\n0,1,2\n", "f.csv"); }) ==
             "f.csv = line 2: a row of 2 fields like the header (it has more)");
  BOOST_TEST(message([] { (void)ParseNumericCsv("t,a\n0,x1\n", "f.csv"); }) ==
             "f.csv = line 2: a number in column a (found \"x1\")");
  BOOST_TEST(message([] { (void)ParseNumericCsv("t,a\n", "f.csv"); }) ==
             "f.csv = (empty): a CSV file with a header row and at least one row");
  const auto q = ParseTextCsv("idx,state,m\n0,\"[1,2]\",3\n1,\"a \"\"b\"\"\",\n", "r.csv");
  BOOST_TEST(q.rows.size() == 2U);
  BOOST_TEST(q.rows[0][1] == "[1,2]");
  BOOST_TEST(q.rows[1][1] == "a \"b\"");
  BOOST_TEST(q.rows[1][2] == "");
  BOOST_TEST(message([] { (void)ParseTextCsv("a,b\n1,\"2\n", "r.csv"); }) ==
             "r.csv = line 2: a closing quote (the file is truncated)");
  BOOST_TEST(message([] { (void)ParseTextCsv("a,b\n1,2\n3\n", "r.csv"); }) ==
             "r.csv = line 3: a row of 2 fields like the header (it has 1)");
}

BOOST_AUTO_TEST_CASE(figures_without_chromium_are_bad_input_before_any_work) {
  ScratchDir dir("report_figures");
  Simulate(dir.path());
  const auto before = Snapshot(dir.path());
  const CliResult r = RunCli("report o --figures figs", dir.path(), "UUVSMC_CHROMIUM=/nonexistent/chromium ");
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(r.err == "uuvsmc: --figures = figs: headless Chromium to draw the figures, which is missing "
                      "(UUVSMC_CHROMIUM = /nonexistent/chromium is not executable): install the Debian package "
                      "chromium (scripts/setup.sh) or set UUVSMC_CHROMIUM\n");
  BOOST_TEST((Snapshot(dir.path()) == before));  // no report.html, no figs/
}
