/// @file
/// Scenarios: the reference trajectory, the ocean current, the injected disturbance, measurement noise, the
/// initial state and the horizon of one closed-loop run [Paper, Sec. 5], readings in docs/equations.md §8.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "uuvsmc/core/schedule.hpp"
#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/scenario/path.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace uuvsmc::scenario {

/// A 6-vector signal s_i(t) = offset_i + amplitude_i · sin(ω_i t + p_i) · [sin(ω_i t + q_i) if product],
/// the form of both the paper's current and its lumped disturbance [Paper, Sec. 5.3].
struct Signal6 {
  Vector6 offset{Vector6::Zero()};
  Vector6 amplitude{Vector6::Zero()};
  Vector6 frequency{Vector6::Zero()};  ///< ω_i, rad/s
  Vector6 phase{Vector6::Zero()};      ///< p_i, rad
  Vector6 phase2{Vector6::Zero()};     ///< q_i, rad (used when product)
  bool product{false};

  [[nodiscard]] Vector6 Evaluate(double t) const noexcept;
  void Validate(const std::string& prefix) const;
};

/// One closed-loop experiment. Every reading the paper leaves open is a field here, with the adopted value as
/// the built-in default, and every report prints it.
struct Scenario {
  std::string name;
  std::string description;
  /// The path the loop tracks (scenario/path.hpp), shared and immutable; a set-point at the origin by default.
  PathPtr reference{std::make_shared<const SetpointPath>(Vector6::Zero())};
  Signal6 current;      ///< v_f(t), inertial current (m/s), [Paper, Eqs. (6)–(7)]
  Signal6 disturbance;  ///< τ_E(t) = τ_D(t) in B (N, N·m), [Paper, Eq. (8)], docs/equations.md §3.3 item 2
  Vector12 noise_sigma{Vector12::Zero()};  ///< σ of η (m, rad) then v_r (m/s, rad/s), [Paper, Sec. 5.2]
  Vector6 eta0{Vector6::Zero()};           ///< η(0) (m, rad)
  Vector6 v_r0{Vector6::Zero()};           ///< v_r(0)
  double t_end{200.0};                     ///< s (not stated in the paper; docs/reproduction.md, register S7)
  double dt{1e-3};                         ///< control period, s
  int observer_substeps{1};                ///< observer steps per control period (docs/equations.md §5.2)
  std::string default_controller{"pid"};
  std::string default_observer{"none"};
  /// The vehicles the scenario names (docs/vehicles.md "In a scenario"), each a built-in name or a YAML file path
  /// (a relative path already joined to the scenario file's folder); empty: not named. `vehicle` is the plant and
  /// the nominal model at once; `nominal_vehicle` / `plant_vehicle` set one of them; the CLI flags override.
  std::string vehicle;
  std::string nominal_vehicle;
  std::string plant_vehicle;
  /// The plant = the plant vehicle with these fields scaled by (1 + r) (model::VehiclePerturbation).
  model::VehiclePerturbation plant_perturbation;
  /// An open-loop schedule of wrenches or thruster commands (docs/scenarios.md "Open-loop runs"), played back by
  /// the open_loop controller instead of a feedback law; empty: a closed-loop scenario.
  std::shared_ptr<const signals::Schedule> open_loop;

  /// @throws InputError naming the field (e.g. "scenario.t_end") for a non-finite, out-of-range value or no
  /// reference path (the path validated its own parameters when it was built).
  void Validate() const;
};

/// The built-in scenarios, in listing order.
[[nodiscard]] const std::vector<Scenario>& BuiltinScenarios();
/// @throws InputError naming "SCENARIO" when no built-in scenario has that name.
[[nodiscard]] const Scenario& FindBuiltinScenario(const std::string& name);

}  // namespace uuvsmc::scenario
