// `uuvsmc report` of a `tune --history` document and of benchmark results (docs/report.md "What the page shows"),
// without a browser: the data document's traces against the records written (a history built here by hand, a raw
// Google Benchmark JSON written here), and the bad inputs: a history missing a member or with one of another type,
// a benchmark JSON without benchmarks; each exit 2 with one line naming the file and the member, nothing written.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "report_data.hpp"
#include "run_cli.hpp"
#include "uuvsmc/io/tune_history.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using uuvsmc::test::CliResult;
using uuvsmc::test::CountLines;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ReportData;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Snapshot;

/// Every figure of a data document by id.
json Figures(const json& doc) {
  json out = json::object();
  for (const json& s : doc["sections"]) {
    for (const json& item : s["items"]) {
      if (item.contains("figure")) out[item["figure"]["id"].get<std::string>()] = item["figure"];
    }
  }
  return out;
}

uuvsmc::tune::IterationInfo Iteration(int k, double objective, double violation, bool projection) {
  uuvsmc::tune::IterationInfo i;
  i.iteration = k;
  i.objective = objective;
  i.constraint_violation = violation;
  i.projection = projection;
  i.step = k == 0 ? 0.0 : 0.5;
  i.elapsed_s = 0.1 * k;
  i.evaluations = 2 * k + 1;
  return i;
}

/// A controller result made by hand: 2 projection and 3 solve iterations (one objective NaN), one failing check.
std::string HandMadeHistory() {
  static uuvsmc::tune::TuneOptions options;
  static uuvsmc::tune::TuneResult r;
  r.history = {Iteration(0, 5.0, 0.25, true), Iteration(1, 4.0, 0.0, true), Iteration(0, 3.0, 1e-3, false),
               Iteration(1, std::numeric_limits<double>::quiet_NaN(), 1e-6, false), Iteration(2, 2.5, 0.0, false)};
  r.gains.K2[3] = 123.5;
  r.gains.m = 3.25;
  r.start.K1[0] = 0.75;
  r.outcome = uuvsmc::tune::Outcome::kStopped;
  r.outcome_reason = "iteration limit";
  r.ipopt_status_text = "Maximum_Iterations_Exceeded";
  r.iterations = 2;
  r.projection_iterations = 1;
  r.passed = {"verify (certify mode): Theorem 2 proven"};
  r.failed = {"ipopt: stopped (iteration limit)"};
  uuvsmc::io::TuneHistoryRun run;
  run.options = &options;
  run.scenario = "paper-s1";
  run.controller = &r;
  run.accepted = false;
  return uuvsmc::io::TuneHistoryJson(run);
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_tune_history_is_drawn_point_for_point) {
  ScratchDir dir("report_tune");
  uuvsmc::test::Write(dir.path() / "h.json", HandMadeHistory());
  const CliResult r = RunCli("report h.json", dir.path());
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json doc = ReportData(ReadAll(dir.path() / "h.html"));
  BOOST_TEST(doc["kind"] == "tune");
  const json f = Figures(doc);
  const json& objective = f["fig-objective"]["traces"];
  BOOST_REQUIRE(objective.size() == 2);
  BOOST_TEST(objective[0]["name"] == "projection");
  BOOST_TEST(objective[0]["x"] == json::parse("[0, 1]"));
  BOOST_TEST(objective[0]["y"] == json::parse("[5.0, 4.0]"));
  BOOST_TEST(objective[1]["name"] == "solve");
  BOOST_TEST(objective[1]["x"] == json::parse("[0, 1, 2]"));
  BOOST_TEST(objective[1]["y"] == json::parse("[3.0, null, 2.5]"));  // NaN: no point, never a number
  const json& violation = f["fig-constraint"]["traces"];
  BOOST_TEST(violation[0]["y"] == json::parse("[0.25, 0.0]"));
  BOOST_TEST(violation[1]["y"] == json::parse("[1e-3, 1e-6, 0.0]"));
  BOOST_TEST(f["fig-constraint"]["layout"]["yaxis"]["type"] == "log");
  // Gains: returned K2 of φ and m as set, the paper's K2 of φ = 100 (docs/equations.md §6.1).
  int bars = 0;
  for (const json& t : f["fig-gains"]["traces"]) {
    ++bars;
    if (t["meta"]["gain"] == "K2" && t["meta"]["which"] == "returned") BOOST_TEST(t["y"][3] == 123.5);
    if (t["meta"]["gain"] == "K2" && t["meta"]["which"] == "paper") BOOST_TEST(t["y"][3] == 100.0);
    if (t["meta"]["gain"] == "K1" && t["meta"]["which"] == "start") BOOST_TEST(t["y"][0] == 0.75);
  }
  BOOST_TEST(bars == 15);
  // The checks, failing first.
  for (const json& s : doc["sections"]) {
    for (const json& item : s["items"]) {
      if (!item.contains("table") || item["table"]["id"] != "table-checks") continue;
      BOOST_TEST(item["table"]["rows"][0][0]["v"] == "FAILS");
      BOOST_TEST(item["table"]["rows"][0][1]["v"] == "ipopt: stopped (iteration limit)");
      BOOST_TEST(item["table"]["rows"][1][0]["v"] == "holds");
    }
  }
  BOOST_TEST(doc["title"] == "uuvsmc tune: not accepted");
  // The gains file with its history beside it is the same report.
  uuvsmc::test::Write(dir.path() / "g.yaml", "controller:\n  type: fstsmc\n");
  uuvsmc::test::Write(dir.path() / "g.yaml.history.json", HandMadeHistory());
  const CliResult g = RunCli("report g.yaml", dir.path());
  BOOST_REQUIRE_MESSAGE(g.exit_code == 0, g.err);
  const json beside = Figures(ReportData(ReadAll(dir.path() / "g.html")))["fig-objective"]["traces"];
  BOOST_TEST(beside[1]["y"] == objective[1]["y"]);
  BOOST_TEST(beside[1]["meta"]["source"] == "g.yaml.history.json");
}

BOOST_AUTO_TEST_CASE(a_tune_history_missing_a_field_names_the_file_and_the_field) {
  ScratchDir dir("report_tune_bad");
  const json good = json::parse(HandMadeHistory());
  const std::string what = " (a history as `uuvsmc tune --history` writes it)\n";
  struct Case {
    json doc;
    std::string line;
  };
  json no_objective = good;
  no_objective["controller"]["history"][1].erase("objective");
  json no_k2 = good;
  no_k2["controller"]["gains"]["paper"].erase("K2");
  json text_iteration = good;
  text_iteration["controller"]["history"][0]["iteration"] = "x";
  json short_c = good;
  short_c["controller"]["gains"]["returned"]["C"] = json::parse("[1, 2]");
  json no_checks = good;
  no_checks["controller"].erase("checks");
  for (const Case& c : {Case{no_objective, "controller.history[1].objective = (missing): a number (or null)"},
                        Case{no_k2, "controller.gains.paper.K2 = (missing): an array"},
                        Case{text_iteration, "controller.history[0].iteration = \"x\": a number"},
                        Case{short_c, "controller.gains.returned.C = (an array of 2): an array of 6 numbers"},
                        Case{no_checks, "controller.checks = (missing): an array"}}) {
    uuvsmc::test::Write(dir.path() / "h.json", c.doc.dump(1));
    const auto before = Snapshot(dir.path());
    const CliResult r = RunCli("report h.json", dir.path());
    BOOST_TEST_CONTEXT(c.line) {
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(CountLines(r.err) == 1);
      BOOST_TEST(r.err == "uuvsmc: h.json: " + c.line + what);
      BOOST_TEST((Snapshot(dir.path()) == before));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_benchmark_json_without_benchmarks_is_bad_input) {
  ScratchDir dir("report_bench_bad");
  const std::string what = " (benchmarks/report.py's report.json or a Google Benchmark --benchmark_out JSON)\n";
  uuvsmc::test::Write(dir.path() / "raw.json", "{\"context\": {}, \"benchmarks\": []}\n");
  fs::create_directories(dir.path() / "r");
  uuvsmc::test::Write(dir.path() / "r" / "report.json", "{\"machine\": {}, \"medians\": {}}\n");
  uuvsmc::test::Write(dir.path() / "m.json",
                      "{\"machine\": {}, \"medians\": {\"BM_X\": {\"real_time_s\": 1e-9, \"repetitions\": 3}}}\n");
  const auto before = Snapshot(dir.path());
  for (const auto& [path, line] :
       {std::pair<std::string, std::string>{"raw.json", "raw.json: benchmarks = []: at least one benchmark"},
        {"r", "r/report.json: medians = {}: at least one benchmark"},
        {"m.json", "m.json: medians.BM_X.cpu_time_s = (missing): a number"}}) {
    const CliResult r = RunCli("report " + path, dir.path());
    BOOST_TEST_CONTEXT(path) {
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(CountLines(r.err) == 1);
      BOOST_TEST(r.err == "uuvsmc: " + line + what);
    }
  }
  BOOST_TEST((Snapshot(dir.path()) == before));
}

BOOST_AUTO_TEST_CASE(a_raw_google_benchmark_json_is_reported_by_its_medians) {
  ScratchDir dir("report_bench_raw");
  // BM_Pieces: three repetitions and their aggregates (the median and the cv taken, as benchmarks/report.py does);
  // BM_Run/paper_s1_rk4: one run in ms.
  uuvsmc::test::Write(dir.path() / "raw.json", R"({
  "context": {"host_name": "h", "num_cpus": 2},
  "benchmarks": [
    {"name": "BM_Piece", "run_name": "BM_Piece", "run_type": "iteration", "cpu_time": 10.0, "real_time": 10.5, "time_unit": "ns", "iterations": 100},
    {"name": "BM_Piece", "run_name": "BM_Piece", "run_type": "iteration", "cpu_time": 12.0, "real_time": 12.5, "time_unit": "ns", "iterations": 100},
    {"name": "BM_Piece", "run_name": "BM_Piece", "run_type": "iteration", "cpu_time": 11.0, "real_time": 11.5, "time_unit": "ns", "iterations": 100},
    {"name": "BM_Piece_mean", "run_name": "BM_Piece", "run_type": "aggregate", "aggregate_name": "mean", "cpu_time": 11.0, "real_time": 11.5, "time_unit": "ns", "repetitions": 3},
    {"name": "BM_Piece_median", "run_name": "BM_Piece", "run_type": "aggregate", "aggregate_name": "median", "cpu_time": 11.0, "real_time": 11.5, "time_unit": "ns", "repetitions": 3, "heap_allocs_per_call": 0},
    {"name": "BM_Piece_cv", "run_name": "BM_Piece", "run_type": "aggregate", "aggregate_name": "cv", "cpu_time": 0.09, "real_time": 0.08, "time_unit": "ns", "repetitions": 3},
    {"name": "BM_Run/paper_s1_rk4", "run_name": "BM_Run/paper_s1_rk4", "run_type": "iteration", "cpu_time": 150.0, "real_time": 151.0, "time_unit": "ms", "iterations": 1}
  ]
})");
  const CliResult r = RunCli("report raw.json", dir.path());
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json f = Figures(ReportData(ReadAll(dir.path() / "raw.html")));
  const json& piece = f["fig-pieces"]["traces"][0];
  BOOST_TEST(piece["y"] == json::parse(R"(["BM_Piece"])"));
  BOOST_TEST(piece["x"][0].get<double>() == 11.0 * 1e-9);
  BOOST_TEST(piece["error_x"]["array"][0].get<double>() == 0.09 * (11.0 * 1e-9));
  BOOST_TEST(piece["customdata"][0] == 3);
  const json& run = f["fig-runs"]["traces"][0];
  BOOST_TEST(run["name"] == "rk4");
  BOOST_TEST(run["x"] == json::parse(R"(["paper_s1"])"));
  BOOST_TEST(run["y"][0].get<double>() == 150.0 * 1e-3);
  BOOST_TEST(run["error_y"]["array"][0].get<double>() == 0.0);  // one run: no CV, no error bar
  BOOST_TEST(!f.contains("fig-control-step"));
}
