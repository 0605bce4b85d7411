// Robust tuning (docs/tuning.md "Robust objectives"): the CVaR of sorted costs against the Rockafellar–Uryasev
// minimum found by a scan, the epigraph value at Ipopt's optimum against that direct CVaR, the robust (worst-case)
// tune against the nominal tune on held-out samples, and bad input for every new option (exit 2, one line).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "run_cli.hpp"
#include "uuvsmc/campaign/robust.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/tune/robust.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace tune = uuvsmc::tune;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

namespace {

/// A campaign of short paper-s1 runs (3 s, no observer) under model mismatch, a current and an initial heading.
constexpr const char* kCampaign = R"(campaign:
  name: robust-test
  base: { scenario: paper-s1, vehicle: paper, controller: fstsmc, observer: none, gains: paper, t_end: 3 }
  samples: 20
  seed: 7
  vary:
    plant.added_mass: { relative_uniform: 0.3 }
    plant.linear_damping: { relative_normal: 0.2 }
    current.offset[0]: { uniform: [-0.1, 0.1] }
    eta0[5]: { uniform: [-30, 30] }
)";

/// The Rockafellar–Uryasev minimum min_t t + Σ(J_k − t)₊/((1 − α)N), by evaluating it at every J_k (the function
/// is convex and piecewise linear in t with its kinks at the J_k, so its minimum is at one of them).
double CvarByScan(const std::vector<double>& j, double alpha) {
  const double beta = (1.0 - alpha) * static_cast<double>(j.size());
  double best = INFINITY;
  for (const double t : j) {
    double sum = 0.0;
    for (const double v : j) sum += std::max(0.0, v - t);
    best = std::min(best, t + sum / beta);
  }
  return best;
}

/// Tune's options on the campaign's nominal experiment with only C free (K₁…K₄ fixed at the paper's): a small
/// problem Ipopt solves to its tolerance in a few iterations.
tune::TuneOptions SmallOptions(const uuvsmc::campaign::RobustExperiments& ex) {
  tune::TuneOptions o;
  o.objective = tune::Objective::kTracking;
  o.scenario = ex.scenario;
  o.vehicle = ex.vehicle;
  o.layout = ex.layout;
  o.performance_constraints = false;
  for (int j = 1; j < tune::kGainsPerDof; ++j) o.bounds.Fix(j, o.start);
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_robust)

BOOST_AUTO_TEST_CASE(cvar_of_sorted_costs_equals_the_rockafellar_uryasev_minimum) {
  const std::vector<double> j = {1.0, 5.0, 3.0, 2.0, 4.5, 0.5, 2.5};
  for (const double alpha : {0.1, 0.3, 0.5, 0.6, 0.75, 0.9}) {
    BOOST_TEST(std::abs(tune::RiskOf(j, {tune::RiskKind::kCvar, alpha}) - CvarByScan(j, alpha)) < 1e-12, alpha);
  }
  // by hand: N = 4, α = 0.5 → the mean of the two largest; α = 0.6 → β = 1.6: (5 + 0.6·3)/1.6
  const std::vector<double> four = {1.0, 5.0, 3.0, 2.0};
  BOOST_TEST(tune::RiskOf(four, {tune::RiskKind::kCvar, 0.5}) == 4.0);
  BOOST_TEST(std::abs(tune::RiskOf(four, {tune::RiskKind::kCvar, 0.6}) - 4.25) < 1e-15);
  BOOST_TEST(tune::RiskOf(four, {tune::RiskKind::kWorst}) == 5.0);
  BOOST_TEST(tune::RiskOf(four, {tune::RiskKind::kMean}) == 2.75);
}

BOOST_AUTO_TEST_CASE(risk_parsing) {
  BOOST_TEST(tune::ParseRisk("cvar:0.8").alpha == 0.8);
  BOOST_TEST((tune::ParseRisk("mean").kind == tune::RiskKind::kMean));
  BOOST_TEST((tune::ParseRisk("worst").kind == tune::RiskKind::kWorst));
  for (const char* bad : {"cvar:1", "cvar:0", "cvar:", "cvar:x", "cvar:0.5 ", "max", "", "cvar:-0.2", "cvar:nan"}) {
    BOOST_CHECK_THROW((void)tune::ParseRisk(bad), uuvsmc::InputError);
  }
}

BOOST_AUTO_TEST_CASE(cvar_epigraph_at_the_optimum_equals_the_direct_cvar) {
  // Every gain fixed (at gains other than the paper's, so that the normalised J_k differ): Ipopt solves the
  // epigraph over t, z₁…z₄ alone, a linear programme, to its tolerance; its optimum must be the CVaR of the J_k.
  const uuvsmc::campaign::CampaignSpec spec = uuvsmc::campaign::ParseCampaignYaml(kCampaign, "test", ".");
  const uuvsmc::campaign::RobustExperiments ex = uuvsmc::campaign::LoadRobustExperiments(spec, 0, 4);
  tune::TuneOptions o = SmallOptions(ex);
  o.start.C << 0.6, 0.8, 1.5, 2.0, 0.7, 1.2;
  o.start.K1 *= 1.3;
  o.bounds.Fix(0, o.start);
  o.bounds.Fix(1, o.start);
  for (const double alpha : {0.5, 0.7}) {
    const tune::Risk risk{tune::RiskKind::kCvar, alpha};
    const tune::RobustResult r = tune::RobustTune(o, ex.samples, risk);
    BOOST_TEST_MESSAGE("CVaR " << alpha << ": " << r.tune.ipopt_status_text << ", " << r.tune.iterations
                               << " iterations, epigraph " << r.epigraph_last << ", direct " << r.risk_last);
    BOOST_TEST_REQUIRE(r.tune.ipopt_status == 0);  // Solve_Succeeded
    BOOST_TEST(*std::max_element(r.costs_final.begin(), r.costs_final.end()) -
                   *std::min_element(r.costs_final.begin(), r.costs_final.end()) > 1e-3);  // not all equal
    // to Ipopt's tolerance for the tracking objective (10⁻⁵, docs/tuning.md); never below it beyond the
    // constraint tolerance (a feasible (t, z) bounds the CVaR from above)
    BOOST_TEST(std::abs(r.epigraph_last - r.risk_last) <= 1e-5 * r.risk_last);
    BOOST_TEST(r.epigraph_last >= r.risk_last - 1e-9);
    BOOST_TEST(std::abs(r.risk_last - CvarByScan(r.costs_final, alpha)) <= 1e-12 * r.risk_last);
    BOOST_TEST(r.tune.verified);  // Theorem 2 proven for the nominal vehicle
    // Theorem 2 on each sample's plant and initial state: without an observer it needs only the gains' positivity
    // and m > 2 (docs/certify.md), so every sample is proven
    const auto cert = uuvsmc::campaign::CertifyRobustSamples(ex.samples, o.layout, r.tune.gains);
    BOOST_TEST(cert.size() == 4u);
    for (const auto& c : cert) BOOST_TEST(c.proven, "sample " << c.index);
  }
  // the worst-case epigraph likewise: s* = max J_k
  const tune::RobustResult w = tune::RobustTune(o, ex.samples, {tune::RiskKind::kWorst});
  BOOST_TEST_REQUIRE(w.tune.ipopt_status == 0);
  BOOST_TEST(std::abs(w.epigraph_last - *std::max_element(w.costs_final.begin(), w.costs_final.end())) <=
             1e-5 * w.epigraph_last);
}

BOOST_AUTO_TEST_CASE(robust_tune_has_a_lower_held_out_worst_case_than_the_nominal_tune) {
  const uuvsmc::campaign::CampaignSpec spec = uuvsmc::campaign::ParseCampaignYaml(kCampaign, "test", ".");
  const uuvsmc::campaign::RobustExperiments ex = uuvsmc::campaign::LoadRobustExperiments(spec, 0, 12);
  const std::vector<tune::RobustSample> train(ex.samples.begin(), ex.samples.begin() + 4);
  const std::vector<tune::RobustSample> held_out(ex.samples.begin() + 4, ex.samples.end());
  tune::TuneOptions o = SmallOptions(ex);
  o.gradient = tune::GradientMethod::kExact;
  o.max_iter = 200;
  const tune::TuneResult nominal = tune::Tune(o);
  const tune::RobustResult robust = tune::RobustTune(o, train, {tune::RiskKind::kWorst});
  BOOST_TEST_MESSAGE("nominal " << nominal.iterations << " iterations, robust " << robust.tune.iterations
                                << "; robust surrogate risk " << robust.risk_final_surrogate << ", exact "
                                << robust.risk_final);
  const auto costs = [&](const uuvsmc::control::FstsmcGains& g) {
    return tune::SampleCosts(held_out, o.vehicle, o.layout, g, o.reference, o.weights, o.threads);
  };
  const std::vector<double> n = costs(nominal.gains);
  const std::vector<double> r = costs(robust.tune.gains);
  const double worst_n = *std::max_element(n.begin(), n.end());
  const double worst_r = *std::max_element(r.begin(), r.end());
  BOOST_TEST_MESSAGE("held-out worst: nominal " << worst_n << " (" << nominal.ipopt_status_text << "), robust "
                                                << worst_r << " (" << robust.tune.ipopt_status_text << ")");
  // Both solves reach Ipopt's tolerance on the surrogate, so the comparison is between two optima, not two
  // stopped runs (docs/tuning.md "Robust vs nominal").
  BOOST_TEST((nominal.outcome == tune::Outcome::kConverged), nominal.ipopt_status_text);
  BOOST_TEST((robust.tune.outcome == tune::Outcome::kConverged), robust.tune.ipopt_status_text);
  BOOST_TEST(robust.surrogate.active());
  BOOST_TEST(worst_r < worst_n);
  // thread count does not change the result
  o.threads = 1;
  const tune::RobustResult one = tune::RobustTune(o, train, {tune::RiskKind::kWorst});
  BOOST_TEST((one.tune.gains.C - robust.tune.gains.C).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(one.risk_final == robust.risk_final);
}

BOOST_AUTO_TEST_CASE(bad_input_is_exit_2_and_writes_nothing) {
  ScratchDir dir("tune_robust_bad");
  {
    std::ofstream f(dir.path() / "c.yaml");
    f << kCampaign;
    std::ofstream s(dir.path() / "sweep.yaml");
    s << kCampaign << "  sweep:\n    plant.mass: { grid: [0.9, 1.1, 2] }\n";
  }
  const struct {
    const char* args;
    const char* field;
  } cases[] = {
      {"tune --robust c.yaml --risk cvar:1 --out g.yaml", "--risk"},
      {"tune --robust c.yaml --risk median --out g.yaml", "--risk"},
      {"tune --risk worst --out g.yaml", "--risk"},
      {"tune --robust c.yaml --robust-samples 0 --out g.yaml", "--robust-samples"},
      {"tune --robust c.yaml --robust-samples 21 --out g.yaml", "--robust-samples"},
      {"tune --robust c.yaml --robust-samples x --out g.yaml", "--robust-samples"},
      {"tune --robust-samples 4 --out g.yaml", "--robust-samples"},
      {"tune --robust c.yaml --robust-samples 4 --robust-holdout 17 --out g.yaml", "--robust-holdout"},
      {"tune --robust-holdout 2 --out g.yaml", "--robust-holdout"},
      {"tune --robust missing.yaml --out g.yaml", "--robust"},
      {"tune --robust sweep.yaml --out g.yaml", "campaign.sweep"},
      {"tune --robust c.yaml --objective bound --out g.yaml", "--objective"},
      {"tune --robust c.yaml --constraints audit --out g.yaml", "--constraints"},
      {"tune --robust c.yaml --scenario paper-s2 --out g.yaml", "--scenario"},
      {"tune --robust c.yaml --method pso --out g.yaml", "--method"},
      {"tune --method newton --out g.yaml", "--method"},
      {"tune --method pso --evaluations 10 --out g.yaml", "--evaluations"},
      {"tune --method pso --evaluations many --out g.yaml", "--evaluations"},
      {"tune --evaluations 100 --out g.yaml", "--evaluations"},
      {"tune --method pso --seed -1 --out g.yaml", "--seed"},
      {"tune --method pso --seed 4294967296 --out g.yaml", "--seed"},
      {"tune --seed 3 --out g.yaml", "--seed"},
      {"tune --robust c.yaml --tune observer --out g.yaml", "--tune"},
      {"tune --method pso --tune both --out g.yaml", "--tune"},
      {"tune --robust c.yaml --max-time 0 --out g.yaml", "--max-time"},
  };
  for (const auto& c : cases) {
    const auto r = RunCli(c.args, dir.path());
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.out << r.err);
    BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.field) != std::string::npos, c.args << ": " << r.err);
    BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"), c.args);
  }
}

// Robust tuning with the exact gradient from the CLI (docs/tuning.md "Robust objectives"): every sample runs the smooth
// surrogate with its own plant; with C free it reaches Ipopt's tolerance (measured: 119 iterations, 15 s), exits 0
// and writes a file verify proves; the report says the risks and costs are the exact loop's, and the training costs
// it prints are those of SampleCosts on the exact loop.
BOOST_AUTO_TEST_CASE(exact_gradient_robust_tune_converges_from_the_cli, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_robust_exact");
  std::ofstream(dir.path() / "c.yaml") << kCampaign;
  const auto r = RunCli("tune --robust c.yaml --robust-samples 2 --gradient exact --fix K1,K2,K3,K4 --max-iter 200 "
                        "--quiet --out g.yaml",
                        dir.path());
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("outcome: converged (tolerance met)") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("smooth surrogate (epsilon 0.01") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("re-simulated on the exact loop") != std::string::npos, r.out);
  BOOST_REQUIRE(std::filesystem::exists(dir.path() / "g.yaml"));
  BOOST_TEST(RunCli("verify --gains g.yaml", dir.path()).exit_code == 0);
  // The printed tuned training costs are the exact loop's: recompute them from the written gains.
  const uuvsmc::campaign::CampaignSpec spec = uuvsmc::campaign::ParseCampaignYaml(kCampaign, "test", ".");
  const uuvsmc::campaign::RobustExperiments ex = uuvsmc::campaign::LoadRobustExperiments(spec, 0, 2);
  const uuvsmc::io::GainsFile written = uuvsmc::io::LoadGainsYaml((dir.path() / "g.yaml").string());
  const tune::TuneOptions o = SmallOptions(ex);
  const std::vector<double> c =
      tune::SampleCosts(ex.samples, o.vehicle, o.layout, written.fstsmc, o.reference, o.weights, 1);
  const std::string line = fmt::format("  tuned  {:.6g} {:.6g}\n", c[0], c[1]);
  BOOST_TEST(r.out.find(line) != std::string::npos, line << " in " << r.out);
}

// A swarm has no convergence test, so its outcome is "stopped" and it is judged as a stopped Ipopt run
// (docs/tuning.md "Outcomes"): exit 1, never the success line, no file unless --write-best, whose header says so.
BOOST_AUTO_TEST_CASE(pso_is_stopped_exit_1_and_writes_only_with_write_best) {
  ScratchDir dir("tune_pso_outcome");
  const std::string run = "tune --method pso --objective bound --evaluations 60 --quiet --out g.yaml";
  const auto r = RunCli(run, dir.path());
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(r.out.find("stopped") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("pso: stopped (evaluation budget spent") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("wrote ") == std::string::npos, r.out);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
  const auto w = RunCli(run + " --write-best", dir.path());
  BOOST_TEST(w.exit_code == 1, w.out << w.err);
  BOOST_REQUIRE(std::filesystem::exists(dir.path() / "g.yaml"));
  std::ifstream f(dir.path() / "g.yaml");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  BOOST_TEST(text.find("stopped") != std::string::npos, text.substr(0, 400));
  BOOST_TEST(text.find("NOT a verified result") != std::string::npos, text.substr(0, 400));
}

BOOST_AUTO_TEST_SUITE_END()
