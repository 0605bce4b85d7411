// The tracking objective of the gain synthesis (docs/tuning.md): one closed-loop run of a scenario with RK4, one
// step per control period (fixed work, deterministic), and its normalised cost.
#include "tracking.hpp"

#include <algorithm>
#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/registry/registry.hpp"

namespace uuvsmc::tune {
namespace {

TrackingTerms TermsOf(const sim::RunResult& run, const model::ThrusterLayout& layout, double dt,
                      const TrackingWeights& w) {
  TrackingTerms t;
  const std::vector<sim::LogRow>& log = run.log;
  const double n = static_cast<double>(log.size());
  const double u_max = layout.max_thrust();
  double smooth = 0.0;
  for (const sim::LogRow& row : log) {
    for (int i = 0; i < kDof; ++i) {
      const double e2 = row.error[i] * row.error[i];
      t.rmse[i] += e2;
      t.itse[i] += row.t * e2 * dt;  // ∫ t e² dt, rectangle rule on the control samples
    }
    // Smooth count of saturated samples: σ((max|B⁺τ_cmd| − u_max)/w_σ), σ(x) = 1/(1 + e^(−x)).
    const double peak = (layout.pseudo_inverse() * row.tau_command).cwiseAbs().maxCoeff();
    smooth += 1.0 / (1.0 + std::exp(-(peak - u_max) / w.saturation_width));
  }
  for (int i = 0; i < kDof; ++i) t.rmse[i] = std::sqrt(t.rmse[i] / n);
  t.smooth_saturation = smooth / n;
  const metrics::ThrustMetrics thrust = metrics::ComputeThrust(log, dt);
  t.total_variation = thrust.total_variation_per_s.sum();
  t.saturation_fraction = thrust.saturation_fraction;
  return t;
}

}  // namespace

TrackingEvaluator::TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights)
    : scenario_(std::move(scenario)),
      weights_(weights),
      vehicle_(registry::FindVehicle(registry::kDefaultVehicle)->params()),
      layout_(registry::FindVehicle(registry::kDefaultVehicle)->layout()) {
  scenario_.Validate();
  if (registry::FindObserver(scenario_.default_observer) == nullptr) {
    throw InputError("observer", scenario_.default_observer, "one of " + registry::Names(registry::Observers(), ", "));
  }
  options_.integrator = sim::IntegratorKind::kRk4;
  options_.rk4_substeps = 1;
  // Every 5th control sample is logged (an odd stride keeps period-2 chattering visible in the total variation);
  // this cuts the log of a 150 s run from 91 MB to 18 MB per run (docs/tuning.md).
  options_.log_every = kTrackingLogStride;
}

std::optional<TrackingTerms> TrackingEvaluator::Simulate(const control::FstsmcGains& gains) {
  ++simulations_;
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  registry::GainSet set = gains_;  // a copy per run: Simulate runs on several threads
  set.fstsmc = gains;
  const sim::RunResult run =
      registry::RunClosedLoop("fstsmc", scenario_.default_observer, set, scenario_, vehicle_, layout_, options_);
  if (!run.status.ok() || run.log.empty()) return std::nullopt;
  TrackingTerms t = TermsOf(run, layout_, scenario_.dt * kTrackingLogStride, weights_);
  if (!(t.rmse.allFinite() && t.itse.allFinite() && std::isfinite(t.total_variation))) return std::nullopt;
  return t;
}

std::optional<TrackingTerms> SimulateTracking(const scenario::Scenario& s, const control::FstsmcGains& gains,
                                              const TrackingWeights& w) {
  TrackingEvaluator evaluator(s, w);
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
  const signals::Reference ref = s.reference.Evaluate(0.0);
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
