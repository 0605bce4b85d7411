#include "fixtures.hpp"

#include <string>

#include "bench_common.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::bench {
namespace {

std::vector<Sample> MakeSamples() {
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s2");
  s.dt = kSampleDt;
  s.t_end = static_cast<double>(kSampleCount - 1) * kSampleDt;
  sim::SimOptions options;
  options.integrator = sim::IntegratorKind::kRk4;  // the samples need realism, not CVODE's accuracy
  control::Fstsmc controller(PaperVehicle(), control::FstsmcGains{});
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  const sim::RunResult run = sim::RunClosedLoop(s, PaperVehicle(), PaperLayout(), controller, obs, options);
  std::vector<Sample> samples;
  if (!run.status.ok() || run.log.size() != static_cast<std::size_t>(kSampleCount)) {
    ReportFailure("the paper-s2 run that makes the benchmark samples failed: " + run.status.message + " (" +
                  std::to_string(run.log.size()) + " rows)");
  }
  samples.reserve(run.log.size());
  for (const sim::LogRow& row : run.log) {
    Sample smp;
    smp.t = row.t;
    smp.eta = row.eta;  // paper-s2 has no measurement noise: measured = true
    smp.v_r = row.v_r;
    smp.ref = s.reference->Evaluate(row.t);
    smp.tau_applied = row.tau_applied;
    samples.push_back(smp);
  }
  if (samples.empty()) {  // keep the benchmarks runnable; the failure is already recorded
    Sample smp;
    smp.eta = s.eta0;
    smp.ref = s.reference->Evaluate(0.0);
    samples.assign(static_cast<std::size_t>(kSampleCount), smp);
  }
  return samples;
}

}  // namespace

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

const model::ThrusterLayout& PaperLayout() {
  static const model::ThrusterLayout kLayout = model::ThrusterLayout::Paper();
  return kLayout;
}

const std::vector<Sample>& RealisticSamples() {
  static const std::vector<Sample> kSamples = MakeSamples();
  return kSamples;
}

LibraryControlPeriod::LibraryControlPeriod(const model::Vehicle& vehicle, const model::ThrusterLayout& layout)
    : layout_(layout), observer_(vehicle, observer::EshsmoGains{}), controller_(vehicle, control::FstsmcGains{}) {}

void LibraryControlPeriod::Reset(const Sample& first) noexcept {
  observer_.Reset(first.eta, first.v_r);
  in_.t = first.t;
  in_.eta = first.eta;
  in_.v_r = first.v_r;
  in_.ref = first.ref;
  in_.estimate = observer_.estimate();
  controller_.Reset(in_);
  tau_command_.setZero();
  allocation_ = model::Allocation{};
}

StepStatus LibraryControlPeriod::Step(const Sample& sample) noexcept {
  // ESHSMO with the newest measurement and the wrench applied over the period just ended [Paper, Eq. (12)].
  if (const StepStatus s = observer_.Step(sample.eta, sample.v_r, allocation_.tau_applied, kSampleDt);
      s != StepStatus::kOk) {
    return s;
  }
  in_.t = sample.t;
  in_.eta = sample.eta;
  in_.v_r = sample.v_r;
  in_.ref = sample.ref;
  in_.estimate = observer_.estimate();
  // FSTSMC [Paper, Eq. (41)].
  if (const StepStatus s = controller_.Compute(in_, kSampleDt, &tau_command_); s != StepStatus::kOk) return s;
  allocation_ = model::Allocate(layout_, tau_command_);  // u = sat(B⁺τ), τ_applied = B u [docs/equations.md §4.4]
  return StepStatus::kOk;
}

}  // namespace uuvsmc::bench
