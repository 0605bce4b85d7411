// Internal: the tracking objective's simulator, set up once (vehicle, thruster layout, scenario, options) and run
// once per evaluation.
#pragma once

#include <atomic>
#include <limits>
#include <optional>
#include <vector>

#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/run_types.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

/// Sample stride of the tracking terms: every kTrackingLogStride-th control period (an odd stride keeps period-2
/// chattering visible in the total variation; docs/tuning.md).
inline constexpr int kTrackingLogStride = 5;

/// The per-sample sums of the tracking terms, for a scalar type S (double in the objective's sink, Dual in its
/// exact gradient): Σe², Σ t e² Δt_s (ITSE, rectangle rule on the samples) and the smooth count of saturated
/// samples Σσ(excess/w_σ), σ(x) = 1/(1 + e^(−x)), with the excess of the command u = B_W⁺τ_cmd over its range,
/// max_i max(u_i − max_i, min_i − u_i) (for symmetric equal limits ±u_max it is max_i |u_i| − u_max bit for bit:
/// each term is |u_i| − u_max, and rounding x − u_max is monotone in x).
template <class S>
struct TrackingSums {
  Vec6<S> e2{Vec6<S>::Zero()};
  Vec6<S> te2{Vec6<S>::Zero()};
  S smooth{0.0};

  template <class U>
  void Add(double t, const Vec6<S>& error, const U& u_command, const model::ThrusterLayout& layout,
           double saturation_width, double sample_period) noexcept {
    for (int i = 0; i < kDof; ++i) {
      const S ei2 = error[i] * error[i];
      e2[i] += ei2;
      te2[i] += t * ei2 * sample_period;  // ∫ t e² dt, rectangle rule on the control samples
    }
    const auto max = [](const S& a, const S& b) { return a < b ? b : a; };  // std::max's choice
    const ThrusterVector& lo = layout.min_thrust();
    const ThrusterVector& hi = layout.max_thrust();
    S excess = ScalarOps<S>::Constant(-std::numeric_limits<double>::infinity());
    for (Eigen::Index i = 0; i < u_command.size(); ++i) {
      const S ui = u_command[i];
      excess = max(excess, max(S(ui - hi[i]), S(lo[i] - ui)));
    }
    smooth += 1.0 / (1.0 + ScalarOps<S>::Exp(S(-excess / saturation_width)));
  }
};

/// How the tracking objective's gradient is computed (TuneOptions::gradient).
class TrackingEvaluator {
 public:
  /// Simulates `vehicle` (plant and nominal model) with `layout`.
  /// @throws InputError from scenario.Validate() or the vehicle's, or naming "observer" when the scenario's default observer is not
  ///         a registered kind.
  TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights, const model::VehicleParams& vehicle,
                    model::ThrusterLayout layout);
  /// Model mismatch (robust tuning, docs/tuning.md "Robust objectives"): the controller and the observer use
  /// `nominal`, the plant integrates `plant` (registry::RunClosedLoop's two-vehicle form).
  TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights, const model::VehicleParams& nominal,
                    const model::VehicleParams& plant, model::ThrusterLayout layout);
  /// One run of FSTSMC with `gains` and the scenario's default observer (paper's observer gains), through the
  /// registry's dispatch (registry::RunClosedLoop); nullopt when the gains are invalid or the run fails.
  /// Thread-safe: the members are only read.
  [[nodiscard]] std::optional<TrackingTerms> Simulate(const control::FstsmcGains& gains);
  /// The terms at `gains` and their Jacobian with respect to the variables `variables` (indices into x of
  /// VariablesOf: log-gains, m) by forward-mode AD through the same discretised loop (RK4, one step per control
  /// period, FSTSMC, allocation with clipping, the tracking sums; docs/tuning.md "Exact gradient"): ⌈n/kDualLanes⌉
  /// runs, spread over `threads`. nullopt when the gains are invalid or the run fails.
  /// @throws InputError ("--gradient") when the scenario has an observer or measurement noise (not differentiated).
  [[nodiscard]] std::optional<TrackingJacobian> SimulateWithGradient(const control::FstsmcGains& gains,
                                                                     const std::vector<int>& variables,
                                                                     int threads);
  /// True when SimulateWithGradient can differentiate this scenario (observer none, no measurement noise).
  [[nodiscard]] bool Differentiable() const noexcept;
  [[nodiscard]] int simulations() const noexcept { return simulations_.load(); }

 private:
  scenario::Scenario scenario_;
  TrackingWeights weights_;
  model::Vehicle vehicle_;
  std::optional<model::Vehicle> plant_;  ///< the plant's vehicle under model mismatch
  model::ThrusterLayout layout_;
  sim::SimOptions options_;
  registry::GainSet gains_;  ///< the paper's observer gains; the controller's are set per run
  std::atomic<int> simulations_{0};  ///< Simulate is called from several threads (finite differences)
};

}  // namespace uuvsmc::tune
