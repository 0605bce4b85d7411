// `uuvsmc tune --history` (docs/tuning.md "History"): FILE.history.json beside the gains file, in the same
// transaction, for every outcome. Each iteration record equals the progress line Ipopt's callback printed for it
// (parsed from stderr, at its printed precision); the returned gains equal the gains file's (read back by the YAML
// reader); a stopped run writes the history alone (no gains file without --write-best); a --history target that
// cannot be written is refused before the solve.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

/// The progress lines of stderr: (phase, iteration, objective, constraint violation, step, evaluations).
struct Progress {
  std::string phase;
  int iteration;
  double objective, violation, step;
  int evaluations;
};

std::vector<Progress> ProgressLines(const std::string& err) {
  static const std::regex line(R"(^\s+(projection|solve)\s+iter\s+(\d+)/\d+\s+objective\s+(\S+)\s+constraint )"
                               R"(violation\s+(\S+)\s+step\s+(\S+)\s+elapsed .* evaluations (\d+)$)");
  std::vector<Progress> out;
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) {
      out.push_back({m[1], std::stoi(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]), std::stoi(m[6])});
    }
  }
  return out;
}

/// |a − b| within the printed precision of b (8 significant digits for the objective, 3 for the others).
bool Printed(double value, double printed, int digits) {
  return std::fabs(value - printed) <= std::pow(10.0, -digits + 1) * std::fabs(printed) * 0.5 + 1e-300;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_history)

BOOST_AUTO_TEST_CASE(every_iteration_equals_its_progress_line_and_the_gains_the_file, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_history_audit");
  const auto r = RunCli("tune --objective bound --constraints audit --history --out g.yaml", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(CountEntries(dir.path()) == 2);  // g.yaml and g.yaml.history.json, nothing staged left
  const json h = json::parse(ReadAll(dir.path() / "g.yaml.history.json"));
  BOOST_TEST(h["kind"] == "uuvsmc tune history");
  BOOST_TEST(h["accepted"] == true);
  BOOST_TEST(h["gains_file"] == "g.yaml");
  BOOST_TEST(h["constraints"] == "audit");
  const json& c = h["controller"];
  BOOST_TEST(c["outcome"] == "converged");
  const std::vector<Progress> lines = ProgressLines(r.err);
  BOOST_TEST_REQUIRE(lines.size() == c["history"].size());
  bool projection = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const json& rec = c["history"][i];
    BOOST_TEST_CONTEXT("record " << i) {
      BOOST_TEST(rec["phase"] == lines[i].phase);
      BOOST_TEST(rec["iteration"] == lines[i].iteration);
      BOOST_TEST(rec["evaluations"] == lines[i].evaluations);
      BOOST_TEST(Printed(rec["objective"].get<double>(), lines[i].objective, 8));
      BOOST_TEST(Printed(rec["constraint_violation"].get<double>(), lines[i].violation, 3));
      BOOST_TEST(Printed(rec["step"].get<double>(), lines[i].step, 3));
    }
    projection = projection || lines[i].phase == "projection";
  }
  BOOST_TEST(projection);  // audit mode projects the start first
  // The last solve record is Ipopt's last iteration, as the result line counts it.
  BOOST_TEST(r.out.find("after " + std::to_string(c["iterations"].get<int>()) + " iterations") != std::string::npos);
  BOOST_TEST(c["history"].back()["iteration"] == c["iterations"]);
  // The returned gains are the file's.
  const uuvsmc::io::GainsFile g = uuvsmc::io::LoadGainsYaml(dir.path() / "g.yaml");
  BOOST_TEST(c["gains"]["returned"]["m"].get<double>() == g.fstsmc.m);
  for (int k = 0; k < 6; ++k) {
    BOOST_TEST(c["gains"]["returned"]["K1"][k].get<double>() == g.fstsmc.K1[k]);
    BOOST_TEST(c["gains"]["returned"]["K4"][k].get<double>() == g.fstsmc.K4[k]);
    BOOST_TEST(c["gains"]["paper"]["K2"][k].get<double>() == (k < 3 ? 0.01 : 100.0));  // docs/equations.md §6.1
  }
  for (const json& check : c["checks"]) BOOST_TEST(check["holds"] == true, check["text"]);
}

BOOST_AUTO_TEST_CASE(a_stopped_run_writes_the_history_alone, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_history_stopped");
  const auto r = RunCli("tune --objective bound --max-iter 1 --history --quiet --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(!fs::exists(dir.path() / "g.yaml"));
  BOOST_TEST(CountEntries(dir.path()) == 1);
  const json h = json::parse(ReadAll(dir.path() / "g.yaml.history.json"));
  BOOST_TEST(h["accepted"] == false);
  BOOST_TEST(h["gains_file"] == "");
  BOOST_TEST(h["controller"]["outcome"] == "stopped");
  BOOST_TEST(h["controller"]["history"].size() == 2u);  // iterations 0 and 1
  BOOST_TEST(h["controller"]["checks"][0]["holds"] == false);  // failing first
  // With --write-best both files, the history naming the gains file.
  const auto w = RunCli("tune --objective bound --max-iter 1 --history --write-best --quiet --out g.yaml", dir.path());
  BOOST_TEST(w.exit_code == 1);
  BOOST_TEST(fs::exists(dir.path() / "g.yaml"));
  BOOST_TEST(json::parse(ReadAll(dir.path() / "g.yaml.history.json"))["gains_file"] == "g.yaml");
}

BOOST_AUTO_TEST_CASE(a_history_target_that_cannot_be_written_is_refused_before_the_solve) {
  ScratchDir dir("tune_history_target");
  fs::create_directories(dir.path() / "g.yaml.history.json");
  const auto r = RunCli("tune --objective bound --history --quiet --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 2, r.err);
  BOOST_TEST(r.err == "uuvsmc: --history = g.yaml.history.json: a file name (it is a directory)\n");
  BOOST_TEST(!fs::exists(dir.path() / "g.yaml"));
}

BOOST_AUTO_TEST_SUITE_END()
