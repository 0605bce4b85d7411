// What metrics.json records of an experiment (app::Describe, io::MetricsJson's "experiment" member): the
// resolved scenario, the gains that ran and readings that quote those gains, checked against the values the test
// itself put in (a gains file's text, a scenario field set here) and against the readings text committed before
// the readings came from the gains.
#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::app {
namespace {

using nlohmann::json;

Experiment PaperS1() {
  Experiment ex;
  ex.scenario = scenario::FindBuiltinScenario("paper-s1");
  ex.controller = "fstsmc";
  ex.observer = "none";
  return ex;
}

json Record(const Experiment& ex) { return json::parse(io::ExperimentJson(Describe(ex))); }

std::vector<double> Six(double a, double b) { return {a, a, a, b, b, b}; }

}  // namespace

BOOST_AUTO_TEST_SUITE(records)

BOOST_AUTO_TEST_CASE(papers_gains_give_todays_readings_text) {
  // The text metrics.json carried for paper-s1 / fstsmc / none before the readings were taken from the gains.
  const std::string expected =
      "eta(0) angles read as degrees (docs/equations.md §8.1, register 12)\n"
      "T_end = 200 s, control period dt = 0.001 s, observer sub-steps = 1 (register 13)\n"
      "M_A, D_L, D_N positive in Eq. (8); W = B = m g (register 10, 11)\n"
      "thruster matrix B rebuilt from Table 1, positive angle toward starboard (register 14)\n"
      "observer input: applied (saturated) wrench B sat(B+ tau) (register 18)\n"
      "metrics: RMSE over the whole run; convergence band 0.05 (alt 0.02) of |e(0)|; steady state = mean over the "
      "last 0.5 of the run (register 15)\n"
      "K2 = diag(0.01,0.01,0.01,100,100,100) (register 1); tau_MD = M0^-1 tau_D (register 6)\n";
  BOOST_TEST(ReadingsSummary(PaperS1()) == expected);
  // With the observer: the v̂_f-derivative line of the default (filtered) mode, as before.
  Experiment ex = PaperS1();
  ex.observer = "eshsmo";
  BOOST_TEST(ReadingsSummary(ex).find("d/dt v_f_hat in (41): filtered (time constant 0.05 s) (register 9), fed as "
                                      "the period average of the observer's sub-steps\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_gains_file_with_another_k2_is_what_readings_and_record_say) {
  Experiment ex = PaperS1();
  ex.gains = io::ParseGainsYaml("controller:\n  type: fstsmc\n  K2: [0.02, 0.02, 0.02, 50, 50, 50]\n  m: 5\n");
  const std::string readings = ReadingsSummary(ex);
  BOOST_TEST(readings.find("K2 = diag(0.02,0.02,0.02,50,50,50) (from the gains") != std::string::npos, readings);
  BOOST_TEST(readings.find("0.01,0.01") == std::string::npos);
  BOOST_TEST(Describe(ex).readings == readings);
  const json c = Record(ex)["gains"]["controller"];
  BOOST_TEST(c["type"] == "fstsmc");
  BOOST_TEST(c["K2"].get<std::vector<double>>() == Six(0.02, 50.0), boost::test_tools::per_element());
  BOOST_TEST(c["m"].get<double>() == 5.0);
  // Fields the file left out are recorded at the values that ran (the paper's: K1 = 0.5 I, C = I).
  BOOST_TEST(c["K1"].get<std::vector<double>>() == Six(0.5, 0.5), boost::test_tools::per_element());
  BOOST_TEST(c["C"].get<std::vector<double>>() == Six(1.0, 1.0), boost::test_tools::per_element());
  BOOST_TEST(c["vf_dot_mode"] == "filtered");
  BOOST_TEST(c.size() == 9u);  // type + m, C, K1…K4, vf_dot_mode, vf_dot_filter_time_constant
}

BOOST_AUTO_TEST_CASE(the_record_holds_the_resolved_scenario_and_every_gain_of_the_kinds_that_ran) {
  Experiment ex = PaperS1();
  ex.controller = "pid";
  ex.observer = "eshsmo";
  ex.scenario.dt = 0.002;  // as --dt would
  ex.scenario.t_end = 3.5;
  ex.scenario.disturbance.amplitude[3] = 7.5;
  ex.gains = io::ParseGainsYaml("controller:\n  type: pid\n  ki: [0, 0, 0, 0, 0, 0]\n");
  ex.options.rtol = 1e-6;
  const json r = Record(ex);
  const json s = r["scenario"];
  BOOST_TEST(s["name"] == "paper-s1");
  BOOST_TEST(s["dt"].get<double>() == 0.002);
  BOOST_TEST(s["t_end"].get<double>() == 3.5);
  BOOST_TEST(s["disturbance"]["amplitude"][3].get<double>() == 7.5);
  BOOST_TEST(s["reference"]["kind"] == "helix");
  BOOST_TEST(s["eta0"][0].get<double>() == ex.scenario.eta0[0]);
  BOOST_TEST(s["noise_sigma"].size() == 12u);
  BOOST_TEST(r["vehicle"]["name"] == "paper");
  BOOST_TEST(r["gains"]["controller"]["type"] == "pid");
  BOOST_TEST(r["gains"]["controller"]["ki"].get<std::vector<double>>() == Six(0.0, 0.0),
             boost::test_tools::per_element());
  BOOST_TEST(r["gains"]["controller"]["kp"].get<std::vector<double>>() == Six(1.4, 6.0),
             boost::test_tools::per_element());
  BOOST_TEST(r["gains"]["observer"]["type"] == "eshsmo");
  BOOST_TEST(r["gains"]["observer"].size() == 6u);  // type + l1, l2, beta1, beta2, beta3
  BOOST_TEST(r["integrator"]["rtol"].get<double>() == 1e-6);
  BOOST_TEST(r["integrator"]["name"] == "cvode");
  // PID uses no d/dt v̂_f: no line about its mode, and no K2 line.
  const std::string readings = ReadingsSummary(ex);
  BOOST_TEST(readings.find("d/dt v_f_hat") == std::string::npos);
  BOOST_TEST(readings.find("K2") == std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::app
