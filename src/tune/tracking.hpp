// Internal: the tracking objective's simulator, set up once (vehicle, thruster layout, scenario, options) and run
// once per evaluation.
#pragma once

#include <atomic>
#include <optional>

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
