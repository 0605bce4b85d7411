// bound_ok and the sliding_bound columns of a campaign (docs/campaigns.md "bound_ok"): the columns equal an
// independent recomputation — CertifyTheorem2 called here at |s(0)| computed here from the sample's initial state
// and reference, and max |s| after T₃ from a `simulate --log-sliding` trajectory.csv of the replayed sample; the
// paper's gains give a defined bound_ok; a sample with a large current is reported as it comes out (documented).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/verify/certify_controller.hpp"

namespace uc = uuvsmc::campaign;
namespace fs = std::filesystem;
using uuvsmc::Matrix6;
using uuvsmc::Vector6;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;

namespace {

/// paper-s1 with the paper's gains and no observer (Y = 0.05 assumed), 2 s, the initial heading and a surge
/// current sampled: s(0) differs per sample (ψ(0)), the current does not enter the certificate. The sweep's second
/// point makes the sway current oscillate at 3 rad/s (|v̇_f| up to 0.3·3 = 0.9 m/s², far beyond Y = 0.05): it
/// violates the assumption Y.
const char* const kCampaign = R"(campaign:
  name: bound
  base: { scenario: paper-s1, controller: fstsmc, observer: none, integrator: rk4, t_end: 2 }
  samples: 2
  seed: 11
  vary:
    eta0[5]: { uniform: [-20, 20] }
    current.offset[0]: { uniform: [-0.2, 0.2] }
  sweep:
    current.frequency[1]: { list: [0.05, 3] }
  record: [status, bound_ok, sliding_bound]
)";

const char* const kDof[6] = {"x", "y", "z", "phi", "theta", "psi"};

/// The columns of a CSV file: the header's names and the rows as numbers.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

Csv ParseCsv(const std::string& text) {
  Csv c;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ls, cell, ',')) {
      if (header) {
        c.names.push_back(cell);
      } else {
        row.push_back(std::stod(cell));
      }
    }
    if (!header) c.rows.push_back(row);
    header = false;
  }
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bound_ok_columns_equal_an_independent_recomputation, *boost::unit_test::label("slow")) {
  ScratchDir dir("campaign_bound_ok");
  Write(dir.path() / "c.yaml", kCampaign);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out run", dir.path()).exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(dir.path() / "run" / "summary.json"));
  const uc::CampaignSpec spec = uc::ParseCampaignYaml(std::string(kCampaign), "test", {});
  const uuvsmc::app::Experiment base = uc::BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = uc::SweepPoints(spec);
  BOOST_REQUIRE(summary["worst"].size() == 4u);  // every sample, each with its row and replay command
  for (const nlohmann::json& worst : summary["worst"]) {
    const nlohmann::json& row = worst["row"];
    const auto idx = worst["idx"].get<std::int64_t>();
    BOOST_TEST_CONTEXT("sample " << idx) {
      // The paper's gains: Theorem 2 proven, so bound_ok is defined.
      BOOST_REQUIRE(row["bound_ok"].is_number_integer());
      // s(0) = J(η₀)v_r0 − η̇_d(0) + C(η₀ − η_d(0)) of the sample's own initial state, computed here.
      const uuvsmc::app::Experiment ex = uc::SampleExperiment(spec, base, uc::SampleValues(spec, base, points, idx));
      const uuvsmc::signals::Reference ref = ex.scenario.reference->Evaluate(0.0);
      Matrix6 j;
      BOOST_REQUIRE(uuvsmc::model::Jacobian(ex.scenario.eta0, &j) == uuvsmc::StepStatus::kOk);
      const Vector6 e0 = ex.scenario.eta0 - ref.eta_d;
      uuvsmc::verify::CertifyAssumptions a;
      for (int i = 0; i < 6; ++i) {
        a.s0_bound[i] = std::abs((j * ex.scenario.v_r0)[i] - ref.eta_d_dot[i] + ex.gains.fstsmc.C[i] * e0[i]);
      }
      a.z0_bound = Vector6::Zero();
      a.gamma_dot_bound = Vector6::Constant(0.05);
      uuvsmc::verify::Theorem2Options o;
      o.simulate = false;
      o.sample_dt = ex.scenario.dt;
      const uuvsmc::verify::TheoremReport t2 = uuvsmc::verify::CertifyTheorem2(ex.gains.fstsmc, a, o);
      BOOST_REQUIRE(t2.verdict == uuvsmc::verify::Verdict::kProven);
      Vector6 t3 = Vector6::Constant(-1.0);
      Vector6 ultimate = Vector6::Constant(-1.0);
      for (const auto& b : t2.bounds) {
        if (b.dof && b.value && b.id == "T3") t3[*b.dof] = *b.value;
        if (b.dof && b.value && b.id == "ultimate_s") ultimate[*b.dof] = *b.value;
      }
      // The replay with the sliding variable logged at every sample: max |sᵢ| over t ≥ T₃,ᵢ (rotational s in deg/s in the file).
      const std::string command = worst["command"].get<std::string>();
      const std::string out = "replay-out-" + std::to_string(idx);
      fs::create_directory(dir.path() / out);
      BOOST_REQUIRE(RunCli(command.substr(7) + " --log-sliding --csv-every 1 --out " + out, dir.path()).exit_code == 0);
      const Csv csv = ParseCsv(ReadAll(dir.path() / out / "trajectory.csv"));
      BOOST_REQUIRE(csv.names.size() >= 7u);
      const std::size_t s_col = csv.names.size() - 6;
      BOOST_REQUIRE(csv.names[s_col] == "s_1");
      bool all_within = row["status"] == "ok";
      for (int i = 0; i < 6; ++i) {
        const double scale = i >= 3 ? std::numbers::pi / 180.0 : 1.0;
        double max_s = -1.0;
        for (const auto& r : csv.rows) {
          if (r[0] >= t3[i]) max_s = std::max(max_s, std::abs(r[s_col + static_cast<std::size_t>(i)]) * scale);
        }
        BOOST_REQUIRE(max_s >= 0.0);
        const std::string d = kDof[i];
        BOOST_TEST(row["t3_" + d].get<double>() == t3[i]);
        BOOST_TEST(row["ultimate_s_" + d].get<double>() == ultimate[i]);
        // The file holds 10 significant digits.
        BOOST_TEST(row["max_s_after_t3_" + d].get<double>() == max_s, boost::test_tools::tolerance(1e-8));
        all_within = all_within && row["max_s_after_t3_" + d].get<double>() <= ultimate[i];
      }
      BOOST_TEST(row["bound_ok"].get<int>() == (all_within ? 1 : 0));
      // Documented outcome of the samples that violate Y (sweep point 1, sway current at 3 rad/s): not flagged.
      // T₃ = 0 (V(0) already lies in Q₃) and the certified ultimate |s| (6.4·10⁴ m/s for x, y, z) is four orders
      // above the run's max |s| (≈ |s(0)| ≤ 5.3 m/s over the 2 s), so the broken assumption does not show.
      if (worst["row"]["current.frequency[1]"].get<double>() == 3.0) BOOST_TEST(row["bound_ok"].get<int>() == 1);
    }
  }
}
