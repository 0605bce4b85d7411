// uuvsmc_bench_accuracy: what each plant integrator buys for its work on the benchmarked runs. Not a benchmark
// (no Google Benchmark, no repetitions) and not a test: it prints one Markdown table per scenario with, for each
// integrator setting, the integrator steps and right-hand sides per control period, the CPU time of the run, and
// the largest deviation over all samples from a reference run, RK4 with h = 1e-5 s (100 steps per 1 ms period).
//
//   build-bench/benchmarks/uuvsmc_bench_accuracy            # paper-s1 (FSTSMC) and paper-s2 (ESHSMO-FSTSMC)
//
// The runs are those of bm_runs.cpp (sim::RunClosedLoop, the paper's vehicle, layout and gains, the log of every
// sample), with rtol swept for the two adaptive SUNDIALS integrators. Takes about a minute.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace {

using uuvsmc::sim::IntegratorKind;

struct Setting {
  const char* name;
  IntegratorKind kind;
  double rtol;
  int rk4_substeps;
};

struct Outcome {
  uuvsmc::sim::RunResult run;
  double cpu_s{0.0};
};

Outcome Run(const uuvsmc::scenario::Scenario& scenario, bool eshsmo, const Setting& setting) {
  static const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  static const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  uuvsmc::sim::SimOptions options;  // the reproduction's settings, but for the integrator
  options.integrator = setting.kind;
  options.rk4_substeps = setting.rk4_substeps;
  if (setting.rtol > 0.0) {
    options.rtol = setting.rtol;
    options.atol = setting.rtol * 1e-2;  // the SimOptions default ratio (1e-8, 1e-10)
  }
  uuvsmc::control::Fstsmc controller(vehicle, uuvsmc::control::FstsmcGains{});
  Outcome out;
  const std::clock_t start = std::clock();
  if (eshsmo) {
    uuvsmc::observer::Eshsmo obs(vehicle, uuvsmc::observer::EshsmoGains{});
    out.run = uuvsmc::sim::RunClosedLoop(scenario, vehicle, layout, controller, obs, options);
  } else {
    uuvsmc::observer::NoObserver obs;
    out.run = uuvsmc::sim::RunClosedLoop(scenario, vehicle, layout, controller, obs, options);
  }
  out.cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return out;
}

int Report(const char* scenario_name, bool eshsmo, const std::vector<Setting>& settings) {
  uuvsmc::scenario::Scenario scenario = uuvsmc::scenario::FindBuiltinScenario(scenario_name);
  scenario.t_end = 150.0;  // the benchmarks' horizon (bm_runs.cpp), not the scenario's default
  const Outcome reference = Run(scenario, eshsmo, {"RK4, h = 1e-5 s", IntegratorKind::kRk4, 0.0, 100});
  if (!reference.run.status.ok()) {
    std::fprintf(stderr, "%s: reference run failed: %s\n", scenario_name, reference.run.status.message.c_str());
    return 1;
  }
  const double periods = static_cast<double>(reference.run.log.size() - 1);
  std::printf("\n%s%s, %.0f control periods; reference RK4 h = 1e-5 s (%.1f s CPU)\n\n", scenario_name,
              eshsmo ? " with ESHSMO (observer sub-steps as the scenario sets them)" : " (FSTSMC, no observer)",
              periods, reference.cpu_s);
  std::printf("| integrator | steps / period | RHS / period | error-test failures | CPU | max position error "
              "| max angle error | max velocity error |\n|---|---|---|---|---|---|---|---|\n");
  for (const Setting& setting : settings) {
    const Outcome o = Run(scenario, eshsmo, setting);
    if (!o.run.status.ok() || o.run.log.size() != reference.run.log.size()) {
      std::printf("| %s | failed: %s | | | | | | |\n", setting.name, o.run.status.message.c_str());
      continue;
    }
    double position = 0.0;
    double angle = 0.0;
    double velocity = 0.0;
    for (std::size_t k = 0; k < o.run.log.size(); ++k) {
      const uuvsmc::sim::LogRow& a = o.run.log[k];
      const uuvsmc::sim::LogRow& b = reference.run.log[k];
      position = std::max(position, (a.eta.head<3>() - b.eta.head<3>()).cwiseAbs().maxCoeff());
      angle = std::max(angle, (a.eta.tail<3>() - b.eta.tail<3>()).cwiseAbs().maxCoeff());
      velocity = std::max(velocity, (a.v_r - b.v_r).cwiseAbs().maxCoeff());
    }
    std::printf("| %s | %.3f | %.2f | %ld | %.0f ms | %.2g m | %.2g rad | %.2g m/s |\n", setting.name,
                static_cast<double>(o.run.stats.steps) / periods, static_cast<double>(o.run.stats.rhs_evals) / periods,
                o.run.stats.error_test_failures, 1e3 * o.cpu_s, position, angle, velocity);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main() {
  const std::vector<Setting> adaptive = {
      {"CVODE Adams, rtol 1e-6", IntegratorKind::kCvode, 1e-6, 1},
      {"CVODE Adams, rtol 1e-8 (default)", IntegratorKind::kCvode, 1e-8, 1},
      {"CVODE Adams, rtol 1e-10", IntegratorKind::kCvode, 1e-10, 1},
      {"ARKODE ERKStep, rtol 1e-6", IntegratorKind::kArkode, 1e-6, 1},
      {"ARKODE ERKStep, rtol 1e-8 (default)", IntegratorKind::kArkode, 1e-8, 1},
      {"ARKODE ERKStep, rtol 1e-10", IntegratorKind::kArkode, 1e-10, 1},
  };
  std::vector<Setting> s1 = adaptive;
  s1.push_back({"RK4, one step per period", IntegratorKind::kRk4, 0.0, 1});
  std::vector<Setting> s2 = adaptive;
  s2.push_back({"RK4, one step per observer sub-step", IntegratorKind::kRk4, 0.0, 1});
  int rc = Report("paper-s1", false, s1);
  rc |= Report("paper-s2", true, s2);
  return rc;
}
