// The pieces of a control period and of the plant, one by one, on the realistic samples: plant right-hand side,
// f(ν, η), J(η) with J⁻¹ and J̇, allocation, the ESHSMO step and the FSTSMC law alone, the reference trajectory.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "support/alloc_hook.hpp"
#include "support/bench_common.hpp"
#include "support/fixtures.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::bench {
namespace {

/// Runs `body(sample)` over the samples in order; reports heap allocations per call.
template <class Body>
void OverSamples(benchmark::State& state, Body&& body) {
  const std::vector<Sample>& samples = RealisticSamples();
  std::size_t k = 0;
  const std::int64_t allocations_before = HeapAllocationCount();
  for (auto _ : state) {
    body(samples[k]);
    if (++k == samples.size()) k = 0;
  }
  const double calls = static_cast<double>(state.iterations() > 0 ? state.iterations() : 1);
  state.counters["heap_allocs_per_call"] =
      static_cast<double>(HeapAllocationCount() - allocations_before) / calls;
}

void BM_PlantDerivative(benchmark::State& state, const char* scenario_name) {
  const scenario::Scenario& s = scenario::FindBuiltinScenario(scenario_name);
  const sim::PlantModel plant(PaperVehicle(), s.current, s.disturbance);
  Vector12 x_dot;
  OverSamples(state, [&](const Sample& smp) {
    Vector12 x;
    x << smp.eta, smp.v_r;
    const StepStatus status = plant.Derivative(smp.t, x, smp.tau_applied, &x_dot);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(x_dot);
  });
}
// paper-s1: no current, no disturbance (the signals' sines are skipped); paper-s2: both signals are evaluated
// at every call (2 + 12 sines).
BENCHMARK_CAPTURE(BM_PlantDerivative, paper_s1, "paper-s1");
BENCHMARK_CAPTURE(BM_PlantDerivative, paper_s2, "paper-s2");

void BM_VehicleF(benchmark::State& state) {
  const model::Vehicle& vehicle = PaperVehicle();
  OverSamples(state, [&](const Sample& smp) {
    const Vector6 f = vehicle.F(smp.v_r, smp.eta);  // f(ν, η) = C(ν)ν + D(ν)ν + g(η)
    benchmark::DoNotOptimize(f);
  });
}
BENCHMARK(BM_VehicleF);

void BM_Kinematics(benchmark::State& state) {
  model::KinematicsTerms kin;
  OverSamples(state, [&](const Sample& smp) {
    const StepStatus status = model::ComputeKinematics(smp.eta, smp.v_r, &kin);  // J, J⁻¹, J̇ together
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(kin);
  });
}
BENCHMARK(BM_Kinematics);

void BM_Jacobian(benchmark::State& state) {
  Matrix6 j;
  OverSamples(state, [&](const Sample& smp) {
    const StepStatus status = model::Jacobian(smp.eta, &j);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(j);
  });
}
BENCHMARK(BM_Jacobian);

void BM_JacobianInverse(benchmark::State& state) {
  OverSamples(state, [&](const Sample& smp) {
    const Matrix6 j_inv = model::JacobianInverse(smp.eta);
    benchmark::DoNotOptimize(j_inv);
  });
}
BENCHMARK(BM_JacobianInverse);

void BM_JacobianDerivative(benchmark::State& state) {
  Matrix6 j_dot;
  OverSamples(state, [&](const Sample& smp) {
    const StepStatus status = model::JacobianDerivative(smp.eta, smp.v_r, &j_dot);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(j_dot);
  });
}
BENCHMARK(BM_JacobianDerivative);

void BM_Allocate(benchmark::State& state) {
  const model::ThrusterLayout& layout = PaperLayout();
  // The commanded wrench that produced each sample's applied wrench is not logged; B⁺ of the applied one scaled
  // by 1.5 gives commands that saturate in the transient, as the real ones do.
  OverSamples(state, [&](const Sample& smp) {
    const model::Allocation a = model::Allocate(layout, 1.5 * smp.tau_applied);
    benchmark::DoNotOptimize(a);
  });
}
BENCHMARK(BM_Allocate);

void BM_EshsmoStep(benchmark::State& state) {
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  const std::vector<Sample>& samples = RealisticSamples();
  obs.Reset(samples[0].eta, samples[0].v_r);
  bool ok = true;
  OverSamples(state, [&](const Sample& smp) {
    const StepStatus status = obs.Step(smp.eta, smp.v_r, smp.tau_applied, kSampleDt);
    ok = ok && status == StepStatus::kOk;
    benchmark::DoNotOptimize(obs.estimate());
  });
  if (!ok) {
    ReportFailure("BM_EshsmoStep: a step failed");
    state.SkipWithError("a step failed");
  }
}
BENCHMARK(BM_EshsmoStep);

void BM_FstsmcCompute(benchmark::State& state) {
  control::Fstsmc controller(PaperVehicle(), control::FstsmcGains{});
  signals::ControlInput in;
  const std::vector<Sample>& samples = RealisticSamples();
  in.eta = samples[0].eta;
  in.v_r = samples[0].v_r;
  in.ref = samples[0].ref;
  controller.Reset(in);
  Vector6 tau;
  bool ok = true;
  OverSamples(state, [&](const Sample& smp) {
    in.t = smp.t;
    in.eta = smp.eta;
    in.v_r = smp.v_r;
    in.ref = smp.ref;
    const StepStatus status = controller.Compute(in, kSampleDt, &tau);
    ok = ok && status == StepStatus::kOk;
    benchmark::DoNotOptimize(tau);
  });
  if (!ok) {
    ReportFailure("BM_FstsmcCompute: a computation failed");
    state.SkipWithError("a computation failed");
  }
}
BENCHMARK(BM_FstsmcCompute);

void BM_ReferenceEvaluate(benchmark::State& state) {
  const scenario::ReferencePath& helix = *scenario::FindBuiltinScenario("paper-s1").reference;
  OverSamples(state, [&](const Sample& smp) {
    const signals::Reference ref = helix.Evaluate(smp.t);  // η_d, η̇_d, η̈_d of Eq. (54)
    benchmark::DoNotOptimize(ref);
  });
}
BENCHMARK(BM_ReferenceEvaluate);

}  // namespace
}  // namespace uuvsmc::bench
