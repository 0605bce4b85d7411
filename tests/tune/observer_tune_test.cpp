// Observer-gain synthesis under Theorem 1 (docs/tuning.md "Observer gains"): the closed forms against verify's
// rigorous enclosures (a second implementation), the AutoDiff Jacobian against central differences, the tuned gains
// against the optimum derived by hand and their sliding margin recomputed here from the real-distinct-roots closed
// form, `uuvsmc tune --tune observer|both` end to end with `uuvsmc verify` proving Theorem 1 on the file, and bad
// input for --tune.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/app/certify_defaults.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/observer_tune.hpp"
#include "uuvsmc/verify/observer_bounds.hpp"

namespace {

namespace tune = uuvsmc::tune;
namespace verify = uuvsmc::verify;
using uuvsmc::observer::EshsmoGains;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

bool Has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

/// Certify mode's derived assumptions of paper-s2 (current and disturbance: δ > 0, e2_0 > 0 in several channels).
tune::ObserverTuneOptions PaperS2Options() {
  tune::ObserverTuneOptions o;
  std::array<std::string, 10> provenance;
  o.assumptions = uuvsmc::app::DeriveCertifyDefaults(uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper()),
                                                     "paper", uuvsmc::scenario::FindBuiltinScenario("paper-s2"),
                                                     o.controller, &provenance);
  o.assumptions.provenance.assign(provenance.begin(), provenance.end());
  return o;
}

/// The split peak bound of one channel for real distinct roots −a, −b (0 < a < b), written here from
/// g(t) = (b e^(−bt) − a e^(−at))/(b − a), the impulse response of s/((s + a)(s + b)):
///   t* = ln(b/a)/(b − a) (g(t*) = 0), F(t*) = ∫₀^t* g = (e^(−at*) − e^(−bt*))/(b − a), ‖g‖₁ = 2F(t*) (∫₀^∞ g = 0),
///   sup_{t≥t*}|g| sampled on a grid of 10⁵ points over [t*, t* + 40/a] (no closed form used),
/// bound = max(e2_0 + δF(t*), e2_0 sup|g| + δ‖g‖₁).
double HandSplitBound(double a, double b, double e2_0, double delta) {
  const double t_star = std::log(b / a) / (b - a);
  const double lobe = (std::exp(-a * t_star) - std::exp(-b * t_star)) / (b - a);
  const double l1 = 2.0 * lobe;
  double tail = 0.0;
  for (int k = 0; k <= 100000; ++k) {
    const double t = t_star + 40.0 / a * k / 100000.0;
    tail = std::max(tail, std::abs((b * std::exp(-b * t) - a * std::exp(-a * t)) / (b - a)));
  }
  return std::max(e2_0 + delta * lobe, e2_0 * tail + delta * l1);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(observer_tune)

// The double closed forms of the tuner lie in verify's rigorous enclosures (outward-rounded intervals, a separate
// implementation) in the three root cases.
BOOST_AUTO_TEST_CASE(closed_forms_lie_in_verify_enclosures) {
  const struct {
    double b1, b2, b3;
    verify::RootCase root_case;
  } cases[] = {{2.0, 20.0, 10.0, verify::RootCase::kRealDistinct},
               {0.5, 1.0, 0.3, verify::RootCase::kRealDistinct},
               {1.0, 1.0, 2.0, verify::RootCase::kComplex},
               {3.0, 0.6, 5.0, verify::RootCase::kComplex},
               {1.0, 2.0, 1.0, verify::RootCase::kRepeated}};
  for (const auto& c : cases) {
    EshsmoGains g;
    g.beta1 = c.b1;
    g.beta2 = c.b2;
    g.beta3 = c.b3;
    const verify::SlidingNorms n = verify::ComputeSlidingNorms(g);
    BOOST_TEST_REQUIRE(n.enclosed);
    BOOST_TEST((n.root_case == c.root_case), c.b2);
    const tune::ObserverQuantities q = tune::ObserverClosedForms(g);
    const auto in = [](double x, double lo, double hi) { return x >= lo * (1 - 1e-13) && x <= hi * (1 + 1e-13); };
    BOOST_TEST(in(q.l1, n.l1_lo, n.l1_hi), q.l1 << " vs [" << n.l1_lo << ", " << n.l1_hi << "]");
    BOOST_TEST(in(q.lobe, n.lobe_lo, n.lobe_hi), q.lobe << " vs [" << n.lobe_lo << ", " << n.lobe_hi << "]");
    BOOST_TEST(in(q.tail, n.tail_lo, n.tail_hi), q.tail << " vs [" << n.tail_lo << ", " << n.tail_hi << "]");
    BOOST_TEST(std::abs(q.first_zero - n.first_zero) <= 1e-12 * n.first_zero);
    BOOST_TEST(q.decay_rate >= n.decay_rate * (1 - 1e-12));
    BOOST_TEST(q.decay_rate <= n.decay_rate * (1 + 1e-9));
  }
}

// The AutoDiff Jacobian of the constraint rows against central differences of the rows' values, in the real and
// complex cases.
BOOST_AUTO_TEST_CASE(constraint_jacobian_matches_central_differences) {
  const tune::ObserverTuneOptions o = PaperS2Options();
  const double floor = 0.4;
  for (const Eigen::Vector3d& x : {tune::ObserverVariablesOf(EshsmoGains{}), Eigen::Vector3d(-1.2, -0.9, -2.0),
                                  Eigen::Vector3d(0.1, 0.3, 1.5)}) {
    Eigen::VectorXd g;
    Eigen::MatrixXd jac;
    tune::ObserverConstraints(x, o, floor, &g, &jac);
    BOOST_TEST_REQUIRE(g.size() == tune::kObserverRows);
    Eigen::VectorXd g_plain;
    tune::ObserverConstraints(x, o, floor, &g_plain, nullptr);
    BOOST_TEST((g - g_plain).cwiseAbs().maxCoeff() == 0.0);  // the dual numbers' values are the double rows
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      Eigen::Vector3d xp = x;
      Eigen::Vector3d xm = x;
      xp[k] += h;
      xm[k] -= h;
      Eigen::VectorXd gp;
      Eigen::VectorXd gm;
      tune::ObserverConstraints(xp, o, floor, &gp, nullptr);
      tune::ObserverConstraints(xm, o, floor, &gm, nullptr);
      for (int r = 0; r < tune::kObserverRows; ++r) {
        const double fd = (gp[r] - gm[r]) / (2.0 * h);
        BOOST_TEST(std::abs(jac(r, k) - fd) <= 1e-7 * std::max(1.0, std::abs(fd)),
                   "row " << r << " x[" << k << "]: " << jac(r, k) << " vs " << fd);
      }
    }
  }
}

// The optimum, derived by hand: ΣY grows with μ₂ at fixed μ₁ and along the decay floor with μ₁ (docs/tuning.md), so
// the decay floor a = r and the root separation b = ρa bind: μ₁ = (1 + ρ)r, μ₂ = ρr², with r the paper's slow root
// 5 − √20 (μ = 10, 5); the tie-break makes the worst sliding row bind: β₁ = max_i bound_i/(1 − X).
BOOST_AUTO_TEST_CASE(tuned_observer_is_the_hand_optimum_and_slides_with_a_positive_margin,
                     *boost::unit_test::label("slow")) {
  const tune::ObserverTuneOptions o = PaperS2Options();
  const tune::ObserverTuneResult r = tune::TuneObserver(o);
  BOOST_TEST_REQUIRE((r.outcome == tune::Outcome::kConverged), r.ipopt_status_text);
  BOOST_TEST(r.accepted());
  BOOST_TEST(r.verified);
  BOOST_TEST((r.certification.verdict == verify::Verdict::kProven));
  BOOST_TEST_REQUIRE(r.certification.theorems.size() == 2u);
  BOOST_TEST(r.certification.theorems[0].id == "theorem1");
  BOOST_TEST((r.certification.theorems[0].verdict == verify::Verdict::kProven));
  const double rate = 5.0 - std::sqrt(20.0);
  const double rho = 2.0;
  const double mu1 = r.gains.beta2 / r.gains.beta1;
  const double mu2 = r.gains.beta3 / r.gains.beta1;
  BOOST_TEST(std::abs(mu1 / ((1.0 + rho) * rate) - 1.0) < 1e-6, mu1);
  BOOST_TEST(std::abs(mu2 / (rho * rate * rate) - 1.0) < 1e-6, mu2);
  // The roots from the quadratic formula, and the sliding margin of every channel from the hand closed form.
  const double d = std::sqrt(mu1 * mu1 - 4.0 * mu2);
  const double a = 0.5 * (mu1 - d);
  const double b = 0.5 * (mu1 + d);
  BOOST_TEST_REQUIRE(b > a);
  double worst = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double bound = HandSplitBound(a, b, o.assumptions.e2_initial[i], o.assumptions.xdot2_bound[i]);
    BOOST_TEST(r.gains.beta1 - bound > 0.0, "channel " << i << ": " << bound << " vs beta1 " << r.gains.beta1);
    worst = std::max(worst, bound);
  }
  BOOST_TEST(worst > 0.25);  // the current's channels x, y: e2_0 = 0.26 m/s
  BOOST_TEST(std::abs(r.gains.beta1 * (1.0 - o.margin) / worst - 1.0) < 1e-6, r.gains.beta1 << " vs " << worst);
  // The certified Γ̇ bound fell from the paper's gains.
  BOOST_TEST(r.y_final.sum() < 0.5 * r.y_start.sum());
  // Deterministic.
  const tune::ObserverTuneResult again = tune::TuneObserver(o);
  BOOST_TEST(again.gains.beta1 == r.gains.beta1);
  BOOST_TEST(again.gains.beta3 == r.gains.beta3);
}

BOOST_AUTO_TEST_CASE(tune_observer_writes_a_file_verify_proves, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_observer_cli");
  const auto t = RunCli("tune --tune observer --quiet --out o.yaml", dir.path());
  BOOST_TEST_REQUIRE(t.exit_code == 0, t.out << t.err);
  BOOST_TEST(Has(t.out, "outcome (observer): converged (tolerance met)"), t.out);
  BOOST_TEST(Has(t.out, "theorem1 proven, theorem2 proven; wrote o.yaml"), t.out);
  const uuvsmc::io::GainsFile file = uuvsmc::io::LoadGainsYaml((dir.path() / "o.yaml").string());
  BOOST_TEST(file.observer_given);
  BOOST_TEST(file.observer_type == "eshsmo");
  BOOST_TEST(file.controller_given);
  BOOST_TEST(file.eshsmo.beta1 < 2.0);  // not the paper's
  const auto v = RunCli("verify --gains o.yaml --scenario paper-s2 --json", dir.path());
  BOOST_TEST_REQUIRE(v.exit_code == 0, v.out << v.err);
  const nlohmann::json j = nlohmann::json::parse(v.out);
  BOOST_TEST(j.at("verdict") == "proven");
  BOOST_TEST(j.at("theorems").at(0).at("id") == "theorem1");
  BOOST_TEST(j.at("theorems").at(0).at("verdict") == "proven");
  // Stopped after one iteration: exit 1, "stopped", nothing written.
  const auto s = RunCli("tune --tune observer --max-iter 1 --quiet --out s.yaml", dir.path());
  BOOST_TEST(s.exit_code == 1, s.out << s.err);
  BOOST_TEST(Has(s.out, "outcome (observer): stopped (iteration limit)"), s.out);
  BOOST_TEST(!Has(s.out, "; wrote "), s.out);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "s.yaml"));
  // With --write-best the file exists, with both sections, and its header says what it is.
  const auto w = RunCli("tune --tune observer --max-iter 1 --write-best --quiet --out w.yaml", dir.path());
  BOOST_TEST(w.exit_code == 1, w.out << w.err);
  BOOST_TEST(Has(w.err, "the best point written to w.yaml (--write-best)"), w.err);
  const std::string text = ReadAll(dir.path() / "w.yaml");
  BOOST_TEST(Has(text, "# outcome (observer): stopped (iteration limit; Maximum_Iterations_Exceeded)\n"), text);
  BOOST_TEST(Has(text, "# NOT a verified result"), text);
  BOOST_TEST(uuvsmc::io::LoadGainsYaml((dir.path() / "w.yaml").string()).observer_given);
}

BOOST_AUTO_TEST_CASE(tune_both_writes_both_sections, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_both_cli");
  const auto t = RunCli("tune --tune both --objective bound --quiet --out b.yaml", dir.path());
  BOOST_TEST_REQUIRE(t.exit_code == 0, t.out << t.err);
  BOOST_TEST(Has(t.out, "outcome: converged"), t.out);
  BOOST_TEST(Has(t.out, "outcome (observer): converged"), t.out);
  const std::string text = ReadAll(dir.path() / "b.yaml");
  BOOST_TEST(Has(text, "# outcome (controller): converged"), text);
  BOOST_TEST(Has(text, "# outcome (observer): converged"), text);
  const uuvsmc::io::GainsFile file = uuvsmc::io::LoadGainsYaml((dir.path() / "b.yaml").string());
  BOOST_TEST(file.observer_given);
  BOOST_TEST(file.fstsmc.K4[0] > 1.0);  // the bound objective's controller gains, not the paper's 0.001
  const auto v = RunCli("verify --gains b.yaml --scenario paper-s2 --json", dir.path());
  BOOST_TEST(v.exit_code == 0, v.out << v.err);
}

BOOST_AUTO_TEST_CASE(bad_tune_target_is_exit_2_and_writes_nothing, *boost::unit_test::label("slow")) {
  ScratchDir dir("tune_observer_bad");
  const struct {
    const char* args;
    const char* field;
  } cases[] = {
      {"tune --tune plant --out g.yaml", "--tune = plant"},
      {"tune --tune Observer --out g.yaml", "--tune"},
      {"tune --tune observer --margin 0.9 --out g.yaml", "--margin"},
      {"tune --tune observer --max-iter -1 --out g.yaml", "--max-iter"},
      {"tune --tune observer --max-time 0 --out g.yaml", "--max-time"},
      {"tune --tune observer --scenario nowhere --out g.yaml", "--scenario = nowhere"},
  };
  for (const auto& c : cases) {
    const auto r = RunCli(c.args, dir.path());
    BOOST_TEST(r.exit_code == 2, c.args);
    BOOST_TEST(Has(r.err, c.field), c.args << ": " << r.err);
    BOOST_TEST(CountEntries(dir.path()) == 0, c.args);
  }
  tune::ObserverTuneOptions o = PaperS2Options();
  o.root_ratio = 1.0;
  BOOST_CHECK_THROW(o.Validate(), uuvsmc::InputError);
  o = PaperS2Options();
  o.start.beta1 = 1e4;  // above the bound 1e3
  BOOST_CHECK_THROW(o.Validate(), uuvsmc::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
