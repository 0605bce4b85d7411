// Campaigns end to end (docs/campaigns.md): a sampled field really changes the run (a heavier plant tracks a depth
// step worse; an eta0 sample is the run's initial state); the result files are byte-identical for 1 and 2 threads,
// for two shards merged, and for a run interrupted by SIGINT and resumed (the envelope's series and envelope.csv
// included); a worst sample replayed with its printed
// `uuvsmc simulate` command reproduces its recorded metrics bit for bit; bad input is exit 2 with one line naming
// the field.
#include <boost/test/unit_test.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/campaign/store.hpp"
#include "uuvsmc/core/status.hpp"

namespace uc = uuvsmc::campaign;
namespace fs = std::filesystem;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;

namespace {

/// A short campaign of 4 samples × 2 sweep points of paper-s1 (2 s, RK4) with every kind of field.
const char* const kSmoke = R"(campaign:
  name: smoke
  base: { scenario: paper-s1, controller: fstsmc, observer: eshsmo, integrator: rk4, t_end: 2 }
  samples: 4
  seed: 7
  vary:
    plant.added_mass: { relative_uniform: 0.3 }
    plant.mass: { uniform: [0.7, 1.3] }
    current.offset[0]: { uniform: [-0.3, 0.3] }
    eta0[5]: { uniform: [-30, 30] }
    gains.observer.beta1: { relative_normal: 0.1 }
    noise.seed: per_sample
  sweep:
    gains.controller.K1: { log_grid: [0.5, 2, 2] }
  record: [rmse, convergence_time, saturation_fraction, chattering, energy, status, bound_ok, envelope]
)";

/// The bytes of DIR/results.sqlite (with the envelope's series), DIR/results.csv and DIR/envelope.csv.
std::string Results(const fs::path& dir) {
  return ReadAll(dir / "results.sqlite") + "\n--\n" + ReadAll(dir / "results.csv") + "\n--\n" +
         ReadAll(dir / "envelope.csv");
}

/// Exit code 2 and exactly one line on stderr that contains `needle`.
void CheckBadInput(const uuvsmc::test::CliResult& r, const std::string& needle) {
  BOOST_TEST_CONTEXT("stderr: " << r.err) {
    BOOST_TEST(r.exit_code == 2);
    BOOST_TEST(uuvsmc::test::CountLines(r.err) == 1);
    BOOST_TEST(r.err.find(needle) != std::string::npos);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_heavier_plant_tracks_a_depth_step_worse) {
  // pool-heading-depth starts 1 m above its depth set-point. The controller's model keeps the nominal mass, so on a
  // plant with 30 % more rigid-body mass the same commanded heave force gives less acceleration (a = F/m) and the
  // vehicle closes the depth error more slowly: over the first 3 s (the approach) the depth RMSE grows with the
  // plant's mass; the heading, driven by the yaw inertia (not perturbed), is not what moves.
  const uc::CampaignSpec spec = uc::ParseCampaignYaml(
      "campaign:\n  name: mass\n  base: {scenario: pool-heading-depth, integrator: rk4, t_end: 3}\n  samples: 1\n"
      "  seed: 1\n  sweep:\n    plant.mass: {list: [0.7, 1.0, 1.3]}\n  record: [rmse]\n",
      "test", {});
  const uuvsmc::app::Experiment base = uc::BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = uc::SweepPoints(spec);
  std::vector<double> rmse_z;
  for (std::int64_t i = 0; i < 3; ++i) {
    const uuvsmc::app::Experiment ex = uc::SampleExperiment(spec, base, uc::SampleValues(spec, base, points, i));
    // The plant really is the perturbed one: its mass is the nominal one times the factor (the nominal unchanged).
    BOOST_TEST(ex.PlantParams().mass == base.vehicle.vehicle.params.mass * points[static_cast<std::size_t>(i)][0],
               boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ex.vehicle.vehicle.params.mass == base.vehicle.vehicle.params.mass);
    const nlohmann::json row = uc::RunSample(spec, base, points, i);
    const std::vector<std::string> columns = uc::Columns(spec);
    BOOST_REQUIRE(columns[4] == "status");
    BOOST_REQUIRE(columns[10] == "rmse_z");
    BOOST_REQUIRE(row[4] == "ok");
    rmse_z.push_back(row[10].get<double>());
  }
  BOOST_TEST(rmse_z[0] < rmse_z[1]);
  BOOST_TEST(rmse_z[1] < rmse_z[2]);
}

BOOST_AUTO_TEST_CASE(an_eta0_sample_is_the_initial_state_of_the_run) {
  const uc::CampaignSpec spec = uc::ParseCampaignYaml(std::string(kSmoke), "test", {});
  const uuvsmc::app::Experiment base = uc::BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = uc::SweepPoints(spec);
  const std::vector<double> v = uc::SampleValues(spec, base, points, 3);
  // eta0[5] is the 4th vary entry, drawn in degrees from uniform [-30, 30] with the stream of its path.
  const double psi_deg = v[3];
  BOOST_TEST(psi_deg == -30.0 + 60.0 * uc::Uniform01(7, 3, uc::FieldStream("eta0[5]")));
  uuvsmc::app::Experiment ex = uc::SampleExperiment(spec, base, v);
  ex.scenario.t_end = 0.01;
  const uuvsmc::app::ExperimentResult r = uuvsmc::app::RunExperiment(ex);  // the full log
  BOOST_REQUIRE(!r.run.log.empty());
  BOOST_TEST(r.run.log.front().eta[5] == psi_deg * std::numbers::pi / 180.0);
  BOOST_TEST(r.run.log.front().eta[4] == base.scenario.eta0[4]);  // an unvaried DOF keeps the base value
}

BOOST_AUTO_TEST_CASE(results_are_byte_identical_for_threads_and_merged_shards, *boost::unit_test::label("slow")) {
  ScratchDir dir("campaign_hash");
  Write(dir.path() / "c.yaml", kSmoke);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out one --threads 1", dir.path()).exit_code == 0);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out two --threads 2", dir.path()).exit_code == 0);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out s0 --shard 0/2", dir.path()).exit_code == 0);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out s1 --shard 1/2 --threads 2", dir.path()).exit_code == 0);
  const uuvsmc::test::CliResult merged = RunCli("campaign merge s0 s1 --out merged", dir.path());
  BOOST_REQUIRE(merged.exit_code == 0);
  const std::string one = Results(dir.path() / "one");
  BOOST_TEST(one.size() > 1000u);
  BOOST_TEST((Results(dir.path() / "two") == one));
  BOOST_TEST((Results(dir.path() / "merged") == one));
  BOOST_TEST((Results(dir.path() / "s0") != one));  // a shard alone holds half of the rows
  BOOST_TEST(uuvsmc::test::CountLines(ReadAll(dir.path() / "one" / "envelope.csv")) == 201);  // header + 200 buckets
  // Eight rows, in index order, with the columns documented.
  const std::string csv = ReadAll(dir.path() / "one" / "results.csv");
  BOOST_TEST(uuvsmc::test::CountLines(csv) == 9);
  BOOST_TEST(csv.rfind("idx,point,k,plant.added_mass,plant.mass,current.offset[0],eta0[5],gains.observer.beta1,"
                       "noise.seed,gains.controller.K1,status,fail_time,message,fail_state,rmse_x",
                       0) == 0);
  // summary.json: the counts of what the store holds.
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(dir.path() / "one" / "summary.json"));
  BOOST_TEST(summary["samples"] == 8);
  BOOST_TEST(summary["failures"] == 0);
  BOOST_TEST(summary["worst"].size() == 5u);
}

BOOST_AUTO_TEST_CASE(an_interrupted_campaign_resumes_to_the_same_result, *boost::unit_test::label("slow")) {
  ScratchDir dir("campaign_resume");
  std::string text = kSmoke;
  text.replace(text.find("t_end: 2"), 8, "t_end: 20");
  text.replace(text.find("samples: 4"), 10, "samples: 40");
  Write(dir.path() / "c.yaml", text);
  const pid_t pid = ::fork();
  BOOST_REQUIRE(pid >= 0);
  if (pid == 0) {
    ::chdir(dir.path().c_str());
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(UUVSMC_CLI_PATH, "uuvsmc", "campaign", "c.yaml", "--out", "cut", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the store holds some committed rows, then interrupt.
  const fs::path store = dir.path() / "cut" / "store.sqlite";
  std::int64_t rows = 0;
  for (int i = 0; i < 6000 && rows < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(store)) continue;
    try {
      uc::Database db(store, false);
      rows = static_cast<std::int64_t>(db.ReadRows(uc::Columns(uc::ParseCampaignYaml(text, "t", {})).size()).size());
    } catch (const std::exception&) {  // the store is being created
    }
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  BOOST_REQUIRE(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 130);
  BOOST_TEST(!fs::exists(dir.path() / "cut" / "results.csv"));  // nothing but the store after an interrupt
  {
    uc::Database db(store, false);
    const std::size_t kept = db.ReadRows(uc::Columns(uc::ParseCampaignYaml(text, "t", {})).size()).size();
    BOOST_TEST_MESSAGE("rows stored at the interrupt: " << kept);
    BOOST_REQUIRE(kept >= 3u);
    BOOST_REQUIRE(kept < 80u);  // really interrupted mid-way
  }
  const uuvsmc::test::CliResult resumed = RunCli("campaign c.yaml --out cut --resume", dir.path());
  BOOST_REQUIRE(resumed.exit_code == 0);
  BOOST_TEST(resumed.out.find("resumed)") != std::string::npos);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out whole --threads 2", dir.path()).exit_code == 0);
  BOOST_TEST((Results(dir.path() / "cut") == Results(dir.path() / "whole")));
}

BOOST_AUTO_TEST_CASE(a_replayed_worst_sample_reproduces_its_metrics, *boost::unit_test::label("slow")) {
  ScratchDir dir("campaign_replay");
  Write(dir.path() / "c.yaml", kSmoke);
  BOOST_REQUIRE(RunCli("campaign c.yaml --out run --threads 2", dir.path()).exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(dir.path() / "run" / "summary.json"));
  for (std::size_t w = 0; w < 2; ++w) {
    const nlohmann::json& worst = summary["worst"][w];
    const std::string command = worst["command"].get<std::string>();
    BOOST_REQUIRE(command.rfind("uuvsmc simulate ", 0) == 0);
    const uuvsmc::test::CliResult replay = RunCli(command.substr(7), dir.path());
    BOOST_REQUIRE(replay.exit_code == 0);
    const nlohmann::json m = nlohmann::json::parse(replay.out);
    const nlohmann::json& row = worst["row"];
    const char* const dof[6] = {"x", "y", "z", "phi", "theta", "psi"};
    for (int i = 0; i < 6; ++i) {
      BOOST_TEST(m["tracking"]["rmse"][i].get<double>() == row[std::string("rmse_") + dof[i]].get<double>());
      BOOST_TEST(m["tracking"]["convergence_time"][i] == row[std::string("convergence_time_") + dof[i]]);
    }
    BOOST_TEST(m["thrust"]["saturation_fraction"].get<double>() == row["saturation_fraction"].get<double>());
    BOOST_TEST(m["thrust"]["energy"].get<double>() == row["energy"].get<double>());
    double chattering = 0.0;
    for (const auto& tv : m["thrust"]["total_variation_per_s"]) chattering = std::max(chattering, tv.get<double>());
    BOOST_TEST(chattering == row["chattering"].get<double>());
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_exit_2_with_one_line) {
  ScratchDir dir("campaign_bad");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = kSmoke;
    t.replace(t.find(from), from.size(), to);
    Write(dir.path() / "bad.yaml", t);
    return RunCli("campaign bad.yaml --out o", dir.path());
  };
  CheckBadInput(with("eta0[5]:", "eta0[9]:"), "campaign.vary = eta0[9]: one of plant.{mass,");
  CheckBadInput(with("plant.mass:", "plant.volume:"), "plant.volume");
  CheckBadInput(with("uniform: [0.7, 1.3]", "uniform: [1.3, 0.7]"), "campaign.vary.plant.mass.uniform");
  CheckBadInput(with("relative_normal: 0.1", "normal: {mean: 1, std: -1}"), "gains.observer.beta1.normal.std = -1");
  CheckBadInput(with("log_grid: [0.5, 2, 2]", "log_grid: [0, 2, 2]"), "0 < a < b");
  CheckBadInput(with("log_grid: [0.5, 2, 2]", "grid: [0.5, 2, 0]"), "campaign.sweep.gains.controller.K1.grid[2] = 0");
  CheckBadInput(with("samples: 4", "samples: 0"), "campaign.samples = 0");
  CheckBadInput(with("samples: 4", "samples: -3"), "campaign.samples = -3");
  CheckBadInput(with("record: [rmse,", "record: [rsme,"), "campaign.record[0] = rsme: one of status, rmse");
  CheckBadInput(with("noise.seed: per_sample", "noise.seed: {uniform: [1, 2]}"), "per_sample");
  Write(dir.path() / "c.yaml", kSmoke);
  CheckBadInput(RunCli("campaign c.yaml --out o --shard 2/2", dir.path()), "--shard = 2/2");
  CheckBadInput(RunCli("campaign c.yaml --out o --shard 1", dir.path()), "--shard = 1");
  CheckBadInput(RunCli("campaign c.yaml --out o --threads 0", dir.path()), "--threads = 0");
  // A directory made by another campaign file is refused by --resume (and a store is never overwritten).
  BOOST_REQUIRE(RunCli("campaign c.yaml --out made", dir.path()).exit_code == 0);
  std::string other = kSmoke;
  other.replace(other.find("seed: 7"), 7, "seed: 8");
  Write(dir.path() / "other.yaml", other);
  CheckBadInput(RunCli("campaign other.yaml --out made --resume", dir.path()), "--resume = made: a directory of this "
                                                                                "campaign file");
  CheckBadInput(RunCli("campaign c.yaml --out made", dir.path()), "pass --resume");
  BOOST_TEST(!fs::exists(dir.path() / "o"));  // nothing written by a refused command
}
