// Honest outcomes of `uuvsmc tune` (docs/tuning.md "Outcomes"): every Ipopt return status classified; a run stopped
// by --max-iter or --max-time exits 1, says "stopped", never prints the success line and writes nothing unless
// --write-best, whose file says what it is; a run that converges and passes every re-check exits 0; the tracking
// constraints are re-checked on a fresh simulation; progress goes to stderr and --quiet silences it.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace {

namespace tune = uuvsmc::tune;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

bool Has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

/// paper-s1 with a 2 s horizon (a tracking iteration is 31 runs of 2000 samples), written by `show scenario`.
void WriteShortScenario(const std::filesystem::path& dir) {
  const auto s = RunCli("show scenario paper-s1", dir);
  BOOST_TEST_REQUIRE(s.exit_code == 0, s.err);
  std::string text = s.out;
  const std::string from = "\nt_end: 200\n";
  const std::size_t at = text.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos, text);
  text.replace(at, from.size(), "\nt_end: 2\n");
  std::ofstream(dir / "short.yaml") << text;
}

/// The success line of `tune` (io::TuneWrittenLine) in either mode.
bool HasSuccessLine(const uuvsmc::test::CliResult& r) {
  return Has(r.out, "; wrote ") || Has(r.err, "; wrote ") || Has(r.out, "required checks hold;") ||
         Has(r.out, "certificates; wrote");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_outcome)

// Ipopt 3.11's ApplicationReturnStatus values (IpReturnCodes_inc.h), typed here: only Solve_Succeeded converges;
// Solved_To_Acceptable_Level and the limits are "stopped", a stop by the callback is "stopped" only for the time limit.
BOOST_AUTO_TEST_CASE(every_ipopt_status_is_classified) {
  const struct {
    int status;
    bool time_limit;
    tune::Outcome outcome;
    const char* reason;
  } cases[] = {
      {0, false, tune::Outcome::kConverged, "tolerance met"},
      {1, false, tune::Outcome::kStopped, "acceptable (not converged)"},
      {2, false, tune::Outcome::kInfeasible, "locally infeasible problem detected"},
      {3, false, tune::Outcome::kFailed, "search direction too small"},
      {4, false, tune::Outcome::kFailed, "diverging iterates"},
      {5, true, tune::Outcome::kStopped, "time limit"},
      {5, false, tune::Outcome::kFailed, "stopped by the caller"},
      {6, false, tune::Outcome::kStopped, "feasible point found (not converged)"},
      {-1, false, tune::Outcome::kStopped, "iteration limit"},
      {-2, false, tune::Outcome::kFailed, "restoration phase failed"},
      {-3, false, tune::Outcome::kFailed, "error in the step computation"},
      {-4, false, tune::Outcome::kStopped, "CPU time limit"},
      {-10, false, tune::Outcome::kFailed, "not enough degrees of freedom"},
      {-11, false, tune::Outcome::kFailed, "invalid problem definition"},
      {-12, false, tune::Outcome::kFailed, "invalid option"},
      {-13, false, tune::Outcome::kFailed, "invalid number (NaN or Inf) in the problem"},
      {-100, false, tune::Outcome::kFailed, "unrecoverable exception"},
      {-101, false, tune::Outcome::kFailed, "exception thrown"},
      {-102, false, tune::Outcome::kFailed, "insufficient memory"},
      {-199, false, tune::Outcome::kFailed, "Ipopt internal error"},
      {42, false, tune::Outcome::kFailed, "unknown Ipopt status"},
  };
  for (const auto& c : cases) {
    const tune::StatusOutcome o = tune::ClassifyIpoptStatus(c.status, c.time_limit);
    BOOST_TEST((o.outcome == c.outcome), c.status);
    BOOST_TEST(std::string(o.reason) == c.reason, c.status);
  }
  // The time-limit flag changes nothing but User_Requested_Stop.
  BOOST_TEST((tune::ClassifyIpoptStatus(0, true).outcome == tune::Outcome::kConverged));
  BOOST_TEST((tune::ClassifyIpoptStatus(-1, true).outcome == tune::Outcome::kStopped));
  BOOST_TEST(std::string(tune::ToString(tune::Outcome::kStopped)) == "stopped");
  BOOST_TEST(std::string(tune::ToString(tune::Outcome::kConverged)) == "converged");
}

// A problem with a closed-form optimum: the projection objective Σ(log k − log k_ref)² under certify constraints
// (bounds only) is minimised by the reference clipped into the bounds. Ipopt converges to it, and the run is accepted.
BOOST_AUTO_TEST_CASE(projection_converges_to_the_clipped_reference_and_is_accepted) {
  tune::TuneOptions o;
  o.objective = tune::Objective::kProjection;
  o.reference.K4.setConstant(1e9);  // above the bound 1e8
  o.reference.K2 << 0.3, 0.3, 0.3, 30.0, 30.0, 30.0;
  o.reference.C.setConstant(2.0);
  const tune::TuneResult r = tune::Tune(o);
  BOOST_TEST((r.outcome == tune::Outcome::kConverged), r.ipopt_status_text);
  BOOST_TEST(r.accepted());
  BOOST_TEST(r.failed.empty());
  BOOST_TEST(r.passed.size() == 2u);  // ipopt converged, verify (certify mode)
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    BOOST_TEST(std::abs(r.gains.K4[i] / 1e8 - 1.0) < 1e-6, r.gains.K4[i]);
    BOOST_TEST(std::abs(r.gains.K2[i] / o.reference.K2[i] - 1.0) < 1e-6, r.gains.K2[i]);
    BOOST_TEST(std::abs(r.gains.C[i] / 2.0 - 1.0) < 1e-6, r.gains.C[i]);
  }
  // The same problem stopped after one iteration is not accepted, whatever verify says.
  o.max_iter = 1;
  const tune::TuneResult s = tune::Tune(o);
  BOOST_TEST((s.outcome == tune::Outcome::kStopped));
  BOOST_TEST(s.outcome_reason == "iteration limit");
  BOOST_TEST(s.verified);  // every positive gain set is proven by certify mode
  BOOST_TEST(!s.accepted());
  BOOST_TEST_REQUIRE(s.failed.size() == 1u);
  BOOST_TEST(Has(s.failed[0], "stopped (iteration limit"), s.failed[0]);
}

BOOST_AUTO_TEST_CASE(max_iter_1_is_stopped_exit_1_and_writes_nothing, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_stopped");
  WriteShortScenario(dir.path());
  const auto r = RunCli("tune --scenario short.yaml --max-iter 1 --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
  BOOST_TEST(CountEntries(dir.path()) == 1);  // short.yaml only
  BOOST_TEST(Has(r.out, "outcome: stopped (iteration limit)"), r.out);
  BOOST_TEST(Has(r.err, "uuvsmc tune: stopped (iteration limit)"), r.err);
  BOOST_TEST(Has(r.err, "nothing written"), r.err);
  BOOST_TEST(!HasSuccessLine(r), r.out << r.err);
  BOOST_TEST(!Has(r.out, "tuned gains:"), r.out);
  // The tracking constraints were re-checked on a fresh simulation, and the result lists them.
  BOOST_TEST(Has(r.out, "tracking constraint RMSE x (re-simulated)"), r.out);
  // Progress: one line per iteration (0 and 1) on stderr, with the step, elapsed and remaining time.
  BOOST_TEST(Has(r.err, "iter   0/1"), r.err);
  BOOST_TEST(Has(r.err, "iter   1/1"), r.err);
  BOOST_TEST(Has(r.err, "step "), r.err);
  BOOST_TEST(Has(r.err, "elapsed "), r.err);
  BOOST_TEST(Has(r.err, "remaining "), r.err);
  BOOST_TEST(!Has(r.out, "constraint violation"), r.out);
  const auto q = RunCli("tune --scenario short.yaml --max-iter 1 --quiet --out g.yaml", dir.path());
  BOOST_TEST(q.exit_code == 1);
  BOOST_TEST(!Has(q.err, "constraint violation"), q.err);
  BOOST_TEST(Has(q.err, "uuvsmc tune: stopped (iteration limit)"), q.err);
}

BOOST_AUTO_TEST_CASE(write_best_writes_a_file_that_says_stopped, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_best");
  WriteShortScenario(dir.path());
  const auto r = RunCli("tune --scenario short.yaml --max-iter 1 --write-best --quiet --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(!HasSuccessLine(r), r.out << r.err);
  BOOST_TEST(Has(r.err, "the best point written to g.yaml (--write-best)"), r.err);
  BOOST_TEST_REQUIRE(std::filesystem::exists(dir.path() / "g.yaml"));
  const std::string text = ReadAll(dir.path() / "g.yaml");
  BOOST_TEST(text.rfind("# uuvsmc tune: the best point of a run that is not accepted (--write-best)\n", 0) == 0, text);
  BOOST_TEST(Has(text, "# outcome: stopped (iteration limit; Maximum_Iterations_Exceeded)\n"), text);
  BOOST_TEST(Has(text, "# NOT a verified result"), text);
  BOOST_TEST(Has(text, "# failed: ipopt: stopped (iteration limit"), text);
  // Still a gains file: it parses, with the controller section only.
  const uuvsmc::io::GainsFile file = uuvsmc::io::LoadGainsYaml((dir.path() / "g.yaml").string());
  BOOST_TEST(file.controller_given);
  BOOST_TEST(!file.observer_given);
}

// Robust tuning and the PSO baseline stopped by their budgets are judged as Ipopt's run: exit 1, "stopped", the
// returned gains under "returned gains (not accepted" and nothing written. (Both printed their gains by searching
// the report for "tuned gains:", which a run that is not accepted no longer has: an internal error, exit 5.)
BOOST_AUTO_TEST_CASE(stopped_robust_and_pso_runs_exit_1_and_say_so, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_variants");
  WriteShortScenario(dir.path());
  std::ofstream(dir.path() / "c.yaml") << "campaign:\n  name: rob-small\n  base: {scenario: paper-s1, t_end: 2}\n"
                                          "  samples: 4\n  seed: 5\n  vary:\n"
                                          "    eta0[0]: {normal: {mean: 0, std: 0.2}}\n";
  for (const char* args : {"tune --robust c.yaml --robust-samples 2 --max-iter 1 --gradient forward --quiet --out g.yaml",
                           "tune --method pso --evaluations 60 --scenario short.yaml --quiet --out g.yaml"}) {
    const auto r = RunCli(args, dir.path());
    BOOST_TEST(r.exit_code == 1, args << ": " << r.out << r.err);
    BOOST_TEST(Has(r.out, "returned gains (not accepted: see the outcome below):\n  m   3\n"), r.out);
    BOOST_TEST(Has(r.out, "outcome: stopped ("), r.out);
    BOOST_TEST(Has(r.err, "uuvsmc tune: stopped ("), r.err);
    BOOST_TEST(!HasSuccessLine(r), r.out << r.err);
    BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
  }
}

// A tracking constraint that the returned point breaks (thrust fraction far below what any gains reach) is named
// among the failed checks, from the re-simulation.
BOOST_AUTO_TEST_CASE(a_broken_tracking_constraint_is_reported_from_the_re_simulation,
                     *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_constraint");
  WriteShortScenario(dir.path());
  const auto r = RunCli("tune --scenario short.yaml --max-iter 1 --thrust-fraction 1e-6 --quiet --out g.yaml",
                        dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(Has(r.out, "FAILS: tracking constraint saturation (re-simulated)"), r.out);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
  BOOST_TEST(!HasSuccessLine(r), r.out << r.err);
}

BOOST_AUTO_TEST_CASE(max_time_stops_the_run, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_time");
  WriteShortScenario(dir.path());
  // 1 ms: past before Ipopt's first iteration ends (the reference run alone takes longer).
  const auto r = RunCli("tune --scenario short.yaml --max-time 0.001 --quiet --out g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(Has(r.out, "outcome: stopped (time limit)"), r.out);
  BOOST_TEST(Has(r.out, "User_Requested_Stop"), r.out);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
  BOOST_TEST(!HasSuccessLine(r), r.out << r.err);
}

BOOST_AUTO_TEST_CASE(a_converged_checked_run_exits_0_and_says_converged, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_converged");
  const auto r = RunCli("tune --objective bound --quiet --out g.yaml", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(Has(r.out, "outcome: converged (tolerance met)\n"), r.out);
  BOOST_TEST(Has(r.out, "  holds: verify (certify mode): Theorem 2 proven\n"), r.out);
  BOOST_TEST(!Has(r.out, "FAILS"), r.out);
  BOOST_TEST(Has(r.out, "verify (certify mode): Theorem 2 proven, 6 certificates; wrote g.yaml"), r.out);
  const std::string text = ReadAll(dir.path() / "g.yaml");
  BOOST_TEST(Has(text, "# outcome: converged (tolerance met; Solve_Succeeded)\n"), text);
  BOOST_TEST(!Has(text, "NOT a verified result"), text);
}

BOOST_AUTO_TEST_CASE(bad_max_time_is_exit_2_and_writes_nothing, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_outcome_bad");
  for (const char* value : {"0", "-1", "abc", "1e7", "nan", "inf"}) {
    const auto r = RunCli(std::string("tune --objective bound --max-time ") + value + " --out g.yaml", dir.path());
    BOOST_TEST(r.exit_code == 2, value);
    BOOST_TEST(Has(r.err, "--max-time"), value << ": " << r.err);
    BOOST_TEST(CountEntries(dir.path()) == 0, value);
  }
  // --write-best is a flag (CLI11 reads "=1", "=true" as on): a value that is not a truth value is bad input.
  const auto w = RunCli("tune --objective bound --write-best=maybe --out g.yaml", dir.path());
  BOOST_TEST(w.exit_code == 2, w.err);
  BOOST_TEST(Has(w.err, "--write-best"), w.err);
  BOOST_TEST(CountEntries(dir.path()) == 0);
}

BOOST_AUTO_TEST_SUITE_END()
