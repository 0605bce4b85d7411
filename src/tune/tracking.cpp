// The tracking objective of the gain synthesis (docs/tuning.md): one closed-loop run of a scenario with RK4, one
// step per control period (fixed work, deterministic), and its normalised cost.
#include "tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/metrics/online.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/registry/registry.hpp"

namespace uuvsmc::tune {
namespace {

/// The terms of the tracking objective, online (O(1) memory whatever the horizon): every kTrackingLogStride-th
/// control sample, the sums in the order the decimated log's were taken, so the terms are those of that log bit
/// for bit. The thrust terms come from metrics::OnlineMetricsSink with the same stride.
class TrackingTermsSink {
 public:
  TrackingTermsSink(const model::ThrusterLayout& layout, const TrackingWeights& weights)
      : layout_(&layout), weights_(&weights), thrust_(metrics::MetricsOptions{}, false, kTrackingLogStride) {}

  /// The objective reads no attitude quaternion (sim::ReadsQuaternion).
  static constexpr bool kReadsQuaternion = false;

  void Begin(const sim::RunInfo& info) {
    sample_period_ = info.dt * kTrackingLogStride;
    sums_ = TrackingSums<double>{};
    thrust_.Begin(info);
  }
  void OnSample(const sim::SampleView& view) noexcept {
    thrust_.OnSample(view);
    if (view.k % kTrackingLogStride != 0) return;
    const sim::LogRow& row = view.row;
    sums_.Add(row.t, row.error, model::Allocate(*layout_, row.tau_command).u_command, *layout_,
              weights_->saturation_width, sample_period_);
  }
  void End(const sim::RunStatus& status) noexcept { thrust_.End(status); }

  [[nodiscard]] long samples() const noexcept { return thrust_.samples(); }
  /// @pre samples() > 0.
  [[nodiscard]] TrackingTerms Terms() const {
    TrackingTerms t;
    const double n = static_cast<double>(samples());
    for (int i = 0; i < kDof; ++i) t.rmse[i] = std::sqrt(sums_.e2[i] / n);
    t.itse = sums_.te2;
    t.smooth_saturation = sums_.smooth / n;
    const metrics::ThrustMetrics thrust = thrust_.metrics().thrust;
    t.total_variation = model::ThrustSum(thrust.total_variation_per_s);
    t.saturation_fraction = thrust.saturation_fraction;
    return t;
  }

 private:
  const model::ThrusterLayout* layout_;
  const TrackingWeights* weights_;
  metrics::OnlineMetricsSink thrust_;
  double sample_period_{0.0};
  TrackingSums<double> sums_;
};
static_assert(sim::LogSink<TrackingTermsSink>);

}  // namespace

TrackingEvaluator::TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights,
                                     const model::VehicleParams& vehicle, model::ThrusterLayout layout)
    : scenario_(std::move(scenario)), weights_(weights), vehicle_(vehicle), layout_(std::move(layout)) {
  scenario_.Validate();
  (void)sim::CheckRunLength(scenario_.t_end, scenario_.dt, scenario_.observer_substeps, "scenario.t_end",
                            "scenario.observer_substeps");
  if (registry::FindObserver(scenario_.default_observer) == nullptr) {
    throw InputError("observer", scenario_.default_observer, "one of " + registry::Names(registry::Observers(), ", "));
  }
  options_.integrator = sim::IntegratorKind::kRk4;
  options_.rk4_substeps = 1;
}

TrackingEvaluator::TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights,
                                     const model::VehicleParams& nominal, const model::VehicleParams& plant,
                                     model::ThrusterLayout layout)
    : TrackingEvaluator(std::move(scenario), weights, nominal, std::move(layout)) {
  plant_.emplace(plant);
}

std::optional<TrackingTerms> TrackingEvaluator::Simulate(const control::FstsmcGains& gains) {
  return smoothing_.active() ? SimulateOwnLoop(gains) : SimulateExact(gains);
}

std::optional<TrackingTerms> TrackingEvaluator::SimulateExact(const control::FstsmcGains& gains) {
  ++simulations_;
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  registry::GainSet set = gains_;  // a copy per run: Simulate runs on several threads
  set.fstsmc = gains;
  TrackingTermsSink sink(layout_, weights_);
  const sim::RunResult run =
      plant_ ? registry::RunClosedLoop("fstsmc", scenario_.default_observer, set, scenario_, vehicle_, *plant_,
                                       layout_, options_, sim::SinkRef(sink))
             : registry::RunClosedLoop("fstsmc", scenario_.default_observer, set, scenario_, vehicle_, layout_,
                                       options_, sim::SinkRef(sink));
  if (!run.status.ok() || sink.samples() == 0) return std::nullopt;
  TrackingTerms t = sink.Terms();
  if (!(t.rmse.allFinite() && t.itse.allFinite() && std::isfinite(t.total_variation))) return std::nullopt;
  return t;
}

std::optional<TrackingTerms> SimulateTracking(const scenario::Scenario& s, const control::FstsmcGains& gains,
                                              const TrackingWeights& w) {
  const registry::VehicleEntry& paper = *registry::FindVehicle(registry::kDefaultVehicle);
  TrackingEvaluator evaluator(s, w, paper.params(), paper.layout());
  return evaluator.Simulate(gains);
}

double TrackingCost(const TrackingTerms& t, const TrackingTerms& ref, const TrackingWeights& w) {
  // Every term over its reference value; a reference term that is zero (e.g. an error that starts and stays at
  // zero) is left out rather than divided by.
  const auto ratio = [](double v, double r) { return r > 0.0 ? v / r : 0.0; };
  double pos = 0.0, ang = 0.0, conv = 0.0;
  for (int i = 0; i < 3; ++i) pos += ratio(t.rmse[i], ref.rmse[i]) / 3.0;
  for (int i = 3; i < kDof; ++i) ang += ratio(t.rmse[i], ref.rmse[i]) / 3.0;
  for (int i = 0; i < kDof; ++i) conv += ratio(t.itse[i], ref.itse[i]) / 6.0;
  return w.position * pos + w.angle * ang + w.convergence * conv +
         w.chattering * ratio(t.total_variation, ref.total_variation) +
         w.saturation * ratio(t.smooth_saturation, ref.smooth_saturation);
}

void InitialTrackingError(const scenario::Scenario& s, Vector6* e0, Vector6* e0_dot) {
  const signals::Reference ref = s.reference->Evaluate(0.0);
  *e0 = PoseError(s.eta0, ref.eta_d);
  // ė̂(0) as the controller forms it at t = 0: every observer starts with v̂_f(0) = 0 [Paper, Eq. (35)].
  model::KinematicsTerms kin;
  if (model::ComputeKinematics(s.eta0, s.v_r0, &kin) == StepStatus::kOk) {
    *e0_dot = kin.j * s.v_r0 - ref.eta_d_dot;
  } else {
    *e0_dot = -ref.eta_d_dot;
  }
}

}  // namespace uuvsmc::tune
