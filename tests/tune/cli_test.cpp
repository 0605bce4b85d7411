// `uuvsmc tune` end to end: bad input is exit 2 with one stderr line and nothing written; a bound-objective run
// writes a controller-only gains file that `verify --gains` passes (exit 0) and `simulate --gains` runs with the
// scenario's observer.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

namespace {

using uuvsmc::test::CountEntries;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_cli)

BOOST_AUTO_TEST_CASE(bad_input_is_exit_2_and_writes_nothing) {
  ScratchDir dir("tune_bad");
  const struct {
    const char* args;
    const char* field;
  } cases[] = {
      {"tune --objective speed --out g.yaml", "--objective"},
      {"tune --constraints paper --out g.yaml", "--constraints"},
      {"tune --margin -1 --out g.yaml", "--margin"},
      {"tune --margin 0.9 --out g.yaml", "--margin"},
      {"tune --margin abc --out g.yaml", "--margin"},
      {"tune --max-iter -3 --out g.yaml", "--max-iter"},
      {"tune --threads 0 --out g.yaml", "--threads"},
      {"tune --thrust-fraction 2 --out g.yaml", "--thrust-fraction"},
      {"tune --scenario no-such-scenario --out g.yaml", "--scenario = no-such-scenario"},
      {"tune --out missing_dir/g.yaml", "--out"},
      {"tune --gradient backward --out g.yaml", "--gradient = backward"},
      {"tune --gradient exact --scenario paper-s2 --out g.yaml", "--gradient = exact"},
      {"tune --smoothing -0.1 --out g.yaml", "--smoothing = -0.1"},
      {"tune --smoothing 2 --out g.yaml", "--smoothing = 2"},
      {"tune --smoothing abc --out g.yaml", "--smoothing = abc"},
      {"tune --smooth-clip nan --out g.yaml", "--smooth-clip = nan"},
      {"tune --smooth-tv 5000 --out g.yaml", "--smooth-tv = 5000"},
      {"tune --smooth-excess -1 --out g.yaml", "--smooth-excess = -1"},
      {"tune --smoothing 0.01 --scenario paper-s2 --out g.yaml", "--smoothing"},
      {"tune --smoothing 0.01 --method pso --out g.yaml", "--smoothing = 0.01"},
      {"tune --hessian newton --out g.yaml", "--hessian = newton"},
      {"tune --hessian gauss-newton --out g.yaml", "--hessian = gauss-newton"},  // forward differences
      {"tune --hessian gauss-newton --gradient central --out g.yaml", "--hessian = gauss-newton"},
      {"tune --hessian gauss-newton --objective bound --out g.yaml", "--hessian = gauss-newton"},
      {"tune --hessian lbfgs --method pso --out g.yaml", "--hessian = lbfgs"},
      {"tune --hessian differences --out g.yaml", "--hessian = differences"},  // forward differences
      {"tune --hessian differences --objective bound --out g.yaml", "--hessian = differences"},
      {"tune --fix K5 --out g.yaml", "--fix = K5"},
      {"tune --fix C,C --out g.yaml", "--fix = C,C"},
      {"tune --fix K1, --out g.yaml", "--fix = K1,"},
      {"tune --fix c --out g.yaml", "--fix = c"},
      {"tune --fix C,K1,K2,K3,K4 --out g.yaml", "--fix = C,K1,K2,K3,K4"},  // nothing free
      {"tune --tune observer --fix C --out g.yaml", "--fix = C"},
  };
  for (const auto& c : cases) {
    const auto r = RunCli(c.args, dir.path());
    BOOST_TEST(r.exit_code == 2, c.args);
    BOOST_TEST(Lines(r.err) == 1, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.field) != std::string::npos, c.args << ": " << r.err);
    BOOST_TEST(CountEntries(dir.path()) == 0, c.args);
  }
}

BOOST_AUTO_TEST_CASE(bound_run_writes_a_file_verify_passes, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_bound");
  const auto r = RunCli("tune --objective bound --constraints audit --margin 1e-3 --out g.yaml", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("objective") != std::string::npos);
  BOOST_TEST(r.err.find("constraint violation") != std::string::npos);  // per-iteration progress, on stderr
  const uuvsmc::io::GainsFile file = uuvsmc::io::LoadGainsYaml((dir.path() / "g.yaml").string());
  BOOST_TEST(file.controller_given);
  BOOST_TEST(!file.observer_given);  // controller-only: simulate keeps the scenario's observer
  const auto v = RunCli("verify --mode audit --gains g.yaml --json", dir.path());
  BOOST_TEST(v.exit_code == 0, v.out);
  const nlohmann::json j = nlohmann::json::parse(v.out);
  BOOST_TEST(j.at("scope") == "controller");
  BOOST_TEST(j.at("all_hold") == true);
  // The paper's gains fail verify (full scope, and controller scope alike).
  BOOST_TEST(RunCli("verify --mode audit", dir.path()).exit_code == 1);
  // simulate --gains with the controller-only file on paper-s2 keeps the scenario's observer (eshsmo).
  const auto s = RunCli("simulate paper-s2 --gains g.yaml --t-end 0.05 --out s2", dir.path());
  BOOST_TEST_REQUIRE(s.exit_code == 0, s.err);
  const nlohmann::json m = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "s2" / "metrics.json"));
  BOOST_TEST(m.at("observer") == "eshsmo");
  // Deterministic: a second run writes the same file.
  const std::string first = uuvsmc::test::ReadAll(dir.path() / "g.yaml");
  BOOST_TEST_REQUIRE(RunCli("tune --objective bound --constraints audit --margin 1e-3 --quiet --out g2.yaml",
                            dir.path())
                         .exit_code == 0);
  BOOST_TEST(uuvsmc::test::ReadAll(dir.path() / "g2.yaml") == first);
}

// --fix K1,K2,K3,K4 on the first 4 s of paper-s1 with the exact gradient: the C-only problem that Ipopt solves to
// its tolerance (tests/tune/convergence_test.cpp, through the library), here from the CLI: exit 0, converged, K1..K4
// exactly the paper's in the written file, C moved, and `verify --gains` proves the file on its own.
BOOST_AUTO_TEST_CASE(fixed_gain_kinds_stay_at_the_start_and_c_only_converges, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_fix");
  std::ofstream(dir.path() / "s1_4s.yaml") << "name: s1-4s\nbase: paper-s1\nt_end: 4\n";
  const auto r = RunCli("tune --scenario s1_4s.yaml --gradient exact --fix K1,K2,K3,K4 --max-iter 200 --quiet "
                        "--out g.yaml",
                        dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("m fixed at 3; held at the start: K1, K2, K3, K4\n") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("outcome: converged (tolerance met)") != std::string::npos, r.out);
  const uuvsmc::io::GainsFile file = uuvsmc::io::LoadGainsYaml((dir.path() / "g.yaml").string());
  const uuvsmc::control::FstsmcGains paper;
  BOOST_TEST(file.fstsmc.m == paper.m);
  BOOST_TEST((file.fstsmc.K1.array() == paper.K1.array()).all());
  BOOST_TEST((file.fstsmc.K2.array() == paper.K2.array()).all());
  BOOST_TEST((file.fstsmc.K3.array() == paper.K3.array()).all());
  BOOST_TEST((file.fstsmc.K4.array() == paper.K4.array()).all());
  BOOST_TEST((file.fstsmc.C - paper.C).cwiseAbs().maxCoeff() > 1e-3);  // C was tuned
  BOOST_TEST(RunCli("verify --gains g.yaml --scenario s1_4s.yaml", dir.path()).exit_code == 0);
}

BOOST_AUTO_TEST_SUITE_END()
