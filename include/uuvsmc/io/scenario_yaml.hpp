/// @file
/// Scenarios from YAML (docs/scenarios.md). Keys (all optional except name): base (a built-in scenario to start
/// from), name, description, angle_unit (deg | rad, default deg: applies to the angles of eta0, v_r0's rates,
/// reference.center and noise_sigma), reference {kind: helix | setpoint, center[6], radius, omega, descent_rate},
/// current and disturbance {offset[6], amplitude[6], frequency[6], phase[6], phase2[6] (rad), product},
/// noise_sigma[12], eta0[6], v_r0[6], t_end, dt, observer_substeps, controller, observer.
/// Unknown keys, wrong lengths and non-numbers throw InputError naming the key path.
#pragma once

#include <filesystem>
#include <string>

#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::io {

[[nodiscard]] scenario::Scenario ParseScenarioYaml(const std::string& text, const std::string& source);
[[nodiscard]] scenario::Scenario LoadScenarioYaml(const std::filesystem::path& path);

}  // namespace uuvsmc::io
