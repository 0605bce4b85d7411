// One control period: the library's (BM_ControlStep), a naive transcription of the same equations
// (BM_ControlStepNaive), and the transcendental calls the period needs, alone (BM_TranscendentalFloor). The three
// are in this one binary so that their ratios are measured side by side in one run (scripts/bench.sh).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "support/alloc_hook.hpp"
#include "support/bench_common.hpp"
#include "support/fixtures.hpp"
#include "support/naive_control.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/bluerov2_heavy.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace uuvsmc::bench {
namespace {

/// The naive and the library period must agree to this relative difference (‖a − b‖∞ ≤ tol · max(‖a‖∞, ‖b‖∞)
/// for each output vector at each step). Both evaluate the same equations in double precision in a different
/// order (numeric against closed-form J⁻¹, R as a product of three rotations, C(ν)ν through the full matrix), so
/// they differ by round-off, ~1e-15 relative per step; 1e-9 leaves six orders of magnitude for its growth over
/// the 4095 chained steps and is far below any modelling difference (a wrong sign or factor gives ≳ 1e-3).
constexpr double kEquivalenceTolerance = 1e-9;

/// The naive period, on dynamic-size vectors converted from the samples once (not timed).
struct NaiveSample {
  Eigen::VectorXd eta, v_r, eta_d, eta_d_dot, eta_d_ddot;
};

class NaiveControlPeriod {
 public:
  NaiveControlPeriod()
      : model_(model::VehicleParams::Paper()),
        observer_(model_, observer::EshsmoGains{}),
        controller_(model_, control::FstsmcGains{}),
        allocator_(PaperLayout()),
        tau_applied_(Eigen::VectorXd::Zero(6)) {}

  void Reset(const NaiveSample& first) {
    observer_.Reset(first.eta, first.v_r);
    controller_.Reset(observer_.v_f_hat_dot());
    tau_applied_ = Eigen::VectorXd::Zero(6);
  }

  void Step(const NaiveSample& s) {
    observer_.Step(s.eta, s.v_r, tau_applied_, kSampleDt);
    tau_command_ = controller_.Compute(s.eta, s.v_r, s.eta_d, s.eta_d_dot, s.eta_d_ddot, observer_.v_f_hat(),
                                       observer_.tau_md_hat(), observer_.v_f_hat_dot(), kSampleDt);
    allocator_.Allocate(tau_command_, &u_, &tau_applied_);
  }

  const Eigen::VectorXd& tau_command() const { return tau_command_; }
  const Eigen::VectorXd& u() const { return u_; }
  const Eigen::VectorXd& tau_applied() const { return tau_applied_; }
  const naive::Observer& observer() const { return observer_; }

 private:
  naive::Model model_;
  naive::Observer observer_;
  naive::Controller controller_;
  naive::Allocator allocator_;
  Eigen::VectorXd tau_command_, u_, tau_applied_;
};

/// The arguments of the transcendental calls of one period, recorded from the library's own run: the angles of
/// the measured η (FSTSMC) and of the estimate η̂ the observer step starts from (ESHSMO), and s (FSTSMC's two
/// signed powers per DOF).
struct FloorInput {
  std::array<double, 3> angles_eta;
  std::array<double, 3> angles_eta_hat;
  std::array<double, 6> s;
  std::array<double, 6> wrap_args;  ///< the arguments of the 6 angle wraps: η − η̂ (ESHSMO), η − η_d (FSTSMC)
};

struct SharedData {
  std::vector<NaiveSample> naive_samples;
  std::vector<FloorInput> floor_inputs;
  double max_relative_difference{0.0};
  bool equivalent{false};
};

double RelativeDifference(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double scale = std::max(a.lpNorm<Eigen::Infinity>(), b.lpNorm<Eigen::Infinity>());
  const double diff = (a - b).lpNorm<Eigen::Infinity>();
  if (diff == 0.0) return 0.0;
  return scale > 0.0 ? diff / scale : INFINITY;
}

/// A run-time value the compiler cannot fold: read once through a volatile. (Not DoNotOptimize(double&): with
/// GCC, Google Benchmark 1.7.1's "+m,r" constraint can hand back garbage for a floating-point lvalue —
/// google/benchmark#903, GCC PR 92597 — which turned these exponents into denormals.)
double Opaque(double value) {
  volatile double v = value;
  return v;
}

/// sin and cos of one angle in one call, as GCC emits for the library's paired std::sin/std::cos (glibc's
/// sincos); written out so that the floor does not depend on the compiler fusing the pair.
void SinCos(double x, double* s, double* c) { ::sincos(x, s, c); }

/// Converts the samples, runs the library and the naive period side by side over all of them and checks that
/// every output agrees to kEquivalenceTolerance; records the floor inputs. Once per process.
SharedData MakeShared() {
  SharedData d;
  const std::vector<Sample>& samples = RealisticSamples();
  d.naive_samples.reserve(samples.size());
  for (const Sample& s : samples) {
    d.naive_samples.push_back({s.eta, s.v_r, s.ref.eta_d, s.ref.eta_d_dot, s.ref.eta_d_ddot});
  }
  LibraryControlPeriod lib(PaperVehicle(), PaperLayout());
  NaiveControlPeriod naive;
  lib.Reset(samples[0]);
  naive.Reset(d.naive_samples[0]);
  d.floor_inputs.reserve(samples.size());
  double worst = 0.0;
  std::string worst_what = "none";
  for (std::size_t k = 1; k < samples.size(); ++k) {
    FloorInput f{};
    for (int i = 0; i < 3; ++i) {
      f.angles_eta[static_cast<std::size_t>(i)] = samples[k].eta[3 + i];
      f.angles_eta_hat[static_cast<std::size_t>(i)] = lib.observer().eta_hat()[3 + i];
      f.wrap_args[static_cast<std::size_t>(i)] = samples[k].eta[3 + i] - lib.observer().eta_hat()[3 + i];
      f.wrap_args[static_cast<std::size_t>(3 + i)] = samples[k].eta[3 + i] - samples[k].ref.eta_d[3 + i];
    }
    if (lib.Step(samples[k]) != StepStatus::kOk) {
      ReportFailure("library control period failed at sample " + std::to_string(k));
      return d;
    }
    naive.Step(d.naive_samples[k]);
    for (int i = 0; i < 6; ++i) f.s[static_cast<std::size_t>(i)] = lib.controller().s()[i];
    d.floor_inputs.push_back(f);
    const std::pair<const char*, double> diffs[] = {
        {"tau_command", RelativeDifference(lib.tau_command(), naive.tau_command())},
        {"u", RelativeDifference(lib.allocation().u, naive.u())},
        {"tau_applied", RelativeDifference(lib.allocation().tau_applied, naive.tau_applied())},
        {"v_f_hat", RelativeDifference(lib.estimate().v_f_hat, naive.observer().v_f_hat())},
        {"tau_md_hat", RelativeDifference(lib.estimate().tau_md_hat, naive.observer().tau_md_hat())},
        {"v_f_hat_dot", RelativeDifference(lib.estimate().v_f_hat_dot, naive.observer().v_f_hat_dot())},
    };
    for (const auto& [what, diff] : diffs) {
      if (!(diff <= worst)) {
        worst = diff;
        worst_what = std::string(what) + " at sample " + std::to_string(k);
      }
    }
  }
  d.max_relative_difference = worst;
  d.equivalent = worst <= kEquivalenceTolerance;
  if (!d.equivalent) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%.3g (%s) > %.3g", worst, worst_what.c_str(), kEquivalenceTolerance);
    ReportFailure("naive and library control periods differ: max relative difference " + std::string(buf));
  }
  return d;
}

const SharedData& Shared() {
  static const SharedData kData = MakeShared();
  return kData;
}

void SetAllocationCounter(benchmark::State& state, std::int64_t allocations) {
  state.counters["heap_allocs_per_step"] =
      benchmark::Counter(static_cast<double>(allocations) / static_cast<double>(std::max<std::int64_t>(
                                                                  1, static_cast<std::int64_t>(state.iterations()))));
}

/// The fixture: realistic samples, their naive copies and the floor inputs (shared, built and checked once), and
/// the period objects (built in SetUp, outside the timing).
class ControlFixture : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State& /*state*/) override {
    samples_ = &RealisticSamples();
    shared_ = &Shared();
  }

 protected:
  const std::vector<Sample>* samples_{nullptr};
  const SharedData* shared_{nullptr};
};

/// The library's control period on `vehicle` and `layout` over the samples (cycled; reset at the first, 1 in 4095
/// iterations); returns false when a period failed.
bool TimeControlPeriods(benchmark::State& state, const std::vector<Sample>& samples, const model::Vehicle& vehicle,
                        const model::ThrusterLayout& layout) {
  LibraryControlPeriod period(vehicle, layout);
  period.Reset(samples[0]);
  std::size_t k = 1;
  bool ok = true;
  const std::int64_t allocations_before = HeapAllocationCount();
  for (auto _ : state) {
    const StepStatus status = period.Step(samples[k]);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(period.allocation());
    ok = ok && status == StepStatus::kOk;
    if (++k == samples.size()) {
      k = 1;
      period.Reset(samples[0]);
    }
  }
  SetAllocationCounter(state, HeapAllocationCount() - allocations_before);
  return ok;
}

BENCHMARK_DEFINE_F(ControlFixture, BM_ControlStep)(benchmark::State& state) {
  const bool ok = TimeControlPeriods(state, *samples_, PaperVehicle(), PaperLayout());
  state.counters["naive_max_rel_diff"] = shared_->max_relative_difference;
  if (!ok) {
    ReportFailure("BM_ControlStep: a control period failed");
    state.SkipWithError("a control period failed");
  }
}
BENCHMARK_REGISTER_F(ControlFixture, BM_ControlStep);

/// The same period on the BlueROV2 Heavy (registry vehicle "bluerov2-heavy": 8 thrusters with asymmetric limits;
/// docs/vehicles.md), over the same samples: its cost beside the paper vehicle's. The samples are the paper vehicle's
/// states, so the saturation pattern differs; the arithmetic per period is what is timed.
BENCHMARK_DEFINE_F(ControlFixture, BM_ControlStepBlueRov2)(benchmark::State& state) {
  static const model::Vehicle vehicle(model::VehicleParams::BlueRov2Heavy());
  static const model::ThrusterLayout layout = model::BlueRov2HeavyThrusters();
  if (!TimeControlPeriods(state, *samples_, vehicle, layout)) {
    ReportFailure("BM_ControlStepBlueRov2: a control period failed");
    state.SkipWithError("a control period failed");
  }
}
BENCHMARK_REGISTER_F(ControlFixture, BM_ControlStepBlueRov2);

BENCHMARK_DEFINE_F(ControlFixture, BM_ControlStepNaive)(benchmark::State& state) {
  const std::vector<NaiveSample>& samples = shared_->naive_samples;
  NaiveControlPeriod period;
  period.Reset(samples[0]);
  std::size_t k = 1;
  const std::int64_t allocations_before = HeapAllocationCount();
  for (auto _ : state) {
    period.Step(samples[k]);
    benchmark::DoNotOptimize(period.tau_applied().data());
    benchmark::ClobberMemory();
    if (++k == samples.size()) {
      k = 1;
      period.Reset(samples[0]);
    }
  }
  SetAllocationCounter(state, HeapAllocationCount() - allocations_before);
  state.counters["naive_max_rel_diff"] = shared_->max_relative_difference;
  if (!shared_->equivalent) state.SkipWithError("naive and library periods differ (see stderr)");
}
BENCHMARK_REGISTER_F(ControlFixture, BM_ControlStepNaive);

/// The transcendental calls one period needs, alone: sin and cos of φ, θ, ψ at the measured η (J, J⁻¹, J̇, g in
/// FSTSMC) and at η̂ (J(η̂), g(η̂) in ESHSMO), 12 values from 6 sincos calls; and the two signed powers per DOF of
/// FSTSMC, |s_i|^((m−1)/m) and |s_i|^((m−2)/m), 12 pow calls. (GCC fuses each sin/cos pair of the library into
/// one sincos call; the floor calls sincos directly.) The library's period now needs 6 of the 12 pow (see
/// BM_LibmCallsOfLibraryPeriod, the stricter floor).
BENCHMARK_DEFINE_F(ControlFixture, BM_TranscendentalFloor)(benchmark::State& state) {
  const std::vector<FloorInput>& inputs = shared_->floor_inputs;
  const double a1 = Opaque(2.0 / 3.0);  // (m − 1)/m and (m − 2)/m for m = 3, run-time values as in Fstsmc
  const double a2 = Opaque(1.0 / 3.0);
  std::size_t k = 0;
  const std::int64_t allocations_before = HeapAllocationCount();
  for (auto _ : state) {
    const FloorInput& in = inputs[k];
    std::array<double, 24> out;
    for (std::size_t i = 0; i < 3; ++i) {
      SinCos(in.angles_eta[i], &out[2 * i], &out[2 * i + 1]);
      SinCos(in.angles_eta_hat[i], &out[6 + 2 * i], &out[6 + 2 * i + 1]);
    }
    for (std::size_t i = 0; i < 6; ++i) {
      out[12 + 2 * i] = std::pow(std::fabs(in.s[i]), a1);
      out[12 + 2 * i + 1] = std::pow(std::fabs(in.s[i]), a2);
    }
    benchmark::DoNotOptimize(out);
    if (++k == inputs.size()) k = 0;
  }
  SetAllocationCounter(state, HeapAllocationCount() - allocations_before);
}
BENCHMARK_REGISTER_F(ControlFixture, BM_TranscendentalFloor);

/// Not a target: the libm calls the library's period makes today, alone — 6 sincos (J(η̂) in ESHSMO, J/J⁻¹/J̇(η) in
/// FSTSMC; g reads R's third row, no calls of its own), 6 pow (one per DOF: q = |s_i|^(−1/m) gives both signed
/// powers, core/math.hpp SignedPowsOfM), and the 6 angle wraps of e_η done as WrapAngle does them (remainder only
/// for an argument outside (−π, π], none in these samples). The v̂̇_f filter gain is cached (no expm1). This is
/// BM_TranscendentalFloor with 6 pow instead of 12: the stricter floor, since the library shows 6 are enough.
BENCHMARK_DEFINE_F(ControlFixture, BM_LibmCallsOfLibraryPeriod)(benchmark::State& state) {
  const std::vector<FloorInput>& inputs = shared_->floor_inputs;
  const double neg_inv_m = Opaque(-1.0 / 3.0);  // −1/m for m = 3, a run-time value as in Fstsmc
  constexpr double kPi = std::numbers::pi;
  std::size_t k = 0;
  for (auto _ : state) {
    const FloorInput& in = inputs[k];
    std::array<double, 24> out;
    for (std::size_t i = 0; i < 3; ++i) {
      SinCos(in.angles_eta[i], &out[2 * i], &out[2 * i + 1]);
      SinCos(in.angles_eta_hat[i], &out[6 + 2 * i], &out[6 + 2 * i + 1]);
    }
    for (std::size_t i = 0; i < 6; ++i) {
      out[12 + i] = WrapAngle(in.wrap_args[i]);  // PoseError in ESHSMO (i < 3) and FSTSMC (i ≥ 3)
      out[18 + i] = std::pow(std::fabs(in.s[i]), neg_inv_m);
    }
    benchmark::DoNotOptimize(out);
    if (++k == inputs.size()) k = 0;
  }
  // How many of the samples' wraps take the remainder path at all (the claim above, checked).
  double outside = 0.0;
  for (const FloorInput& in : inputs) {
    for (const double x : in.wrap_args) outside += (x > -kPi && x <= kPi) ? 0.0 : 1.0;
  }
  state.counters["wraps_outside_pi"] = outside;
}
BENCHMARK_REGISTER_F(ControlFixture, BM_LibmCallsOfLibraryPeriod);

}  // namespace
}  // namespace uuvsmc::bench
