// Whole closed-loop runs, as `uuvsmc simulate` / `uuvsmc reproduce` run them (sim::RunClosedLoop with the
// paper's vehicle, layout and gains, the log kept at every sample): paper-s1 150 s at 1 kHz with RK4 (one RK4
// step per period), with CVODE at the reproduction's tolerances (SimOptions defaults: Adams, rtol 1e-8,
// atol 1e-10) and with ARKODE's ERKStep at the same tolerances, and paper-s2 with ESHSMO-FSTSMC at its
// reproduction settings (CVODE, observer at 1e-4 s), with ARKODE and with RK4.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "support/alloc_hook.hpp"
#include "support/bench_common.hpp"
#include "support/fixtures.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::bench {
namespace {

enum class ObserverChoice { kNone, kEshsmo };

/// The whole runs are timed over 150 s at 1 kHz (the benchmark's definition, fixed so that numbers stay comparable),
/// not over the scenarios' current default horizon (200 s, docs/reproduction.md).
constexpr double kBenchmarkHorizon = 150.0;

/// log_every = 0: the reproduction's log of every sample (SimOptions default 1); otherwise one row every
/// `log_every` samples, to separate the cost of the log from that of the simulation.
void BM_Run(benchmark::State& state, const char* scenario_name, sim::IntegratorKind integrator,
            ObserverChoice observer_choice, int log_every) {
  scenario::Scenario scenario = scenario::FindBuiltinScenario(scenario_name);
  scenario.t_end = kBenchmarkHorizon;
  sim::SimOptions options;  // the reproduction's settings (app/reproduce.cpp changes only the integrator)
  options.integrator = integrator;
  if (log_every > 0) options.log_every = log_every;
  const long periods = sim::detail::NumberOfPeriods(scenario.t_end, scenario.dt);
  sim::IntegratorStats stats;
  std::int64_t allocations = 0;
  std::string failure;
  for (auto _ : state) {
    control::Fstsmc controller(PaperVehicle(), control::FstsmcGains{});
    const std::int64_t before = HeapAllocationCount();
    sim::RunResult run;
    if (observer_choice == ObserverChoice::kEshsmo) {
      observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
      run = sim::RunClosedLoop(scenario, PaperVehicle(), PaperLayout(), controller, obs, options);
    } else {
      observer::NoObserver obs;
      run = sim::RunClosedLoop(scenario, PaperVehicle(), PaperLayout(), controller, obs, options);
    }
    allocations = HeapAllocationCount() - before;
    stats = run.stats;
    benchmark::DoNotOptimize(run.log.data());
    if (!run.status.ok()) failure = run.status.message;
    state.PauseTiming();
    run = sim::RunResult{};  // the 150 001-row log is freed outside the timing
    state.ResumeTiming();
  }
  if (!failure.empty()) {
    ReportFailure(std::string(scenario_name) + ": " + failure);
    state.SkipWithError("the run failed (see stderr)");
    return;
  }
  const double n = static_cast<double>(periods);
  state.counters["control_periods"] = n;
  state.counters["steps_per_period"] = static_cast<double>(stats.steps) / n;
  state.counters["rhs_per_period"] = static_cast<double>(stats.rhs_evals) / n;
  state.counters["error_test_failures"] = static_cast<double>(stats.error_test_failures);
  // Allocations of the whole run: setup, the reserved log, CVODE's memory. A per-period allocation would show as
  // ≥ control_periods here.
  state.counters["heap_allocs_per_run"] = static_cast<double>(allocations);
  state.counters["heap_allocs_per_period"] = static_cast<double>(allocations) / n;
}

constexpr auto kRk4 = sim::IntegratorKind::kRk4;
constexpr auto kCvode = sim::IntegratorKind::kCvode;
constexpr auto kArkode = sim::IntegratorKind::kArkode;
constexpr auto kNone = ObserverChoice::kNone;
constexpr auto kEshsmo = ObserverChoice::kEshsmo;
/// One row per second instead of per millisecond: the simulation without (almost all of) the log.
constexpr int kSparseLog = 1000;

BENCHMARK_CAPTURE(BM_Run, paper_s1_rk4, "paper-s1", kRk4, kNone, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s1_cvode, "paper-s1", kCvode, kNone, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s1_arkode, "paper-s1", kArkode, kNone, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s2_eshsmo_cvode, "paper-s2", kCvode, kEshsmo, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s2_eshsmo_arkode, "paper-s2", kArkode, kEshsmo, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s2_eshsmo_rk4, "paper-s2", kRk4, kEshsmo, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s1_rk4_sparse_log, "paper-s1", kRk4, kNone, kSparseLog)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Run, paper_s1_cvode_sparse_log, "paper-s1", kCvode, kNone, kSparseLog)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uuvsmc::bench
