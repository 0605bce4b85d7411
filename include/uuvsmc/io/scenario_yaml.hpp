/// @file
/// Scenarios from YAML (docs/scenarios.md). Keys (all optional except name): base (a built-in scenario to start
/// from), name, description, angle_unit (deg | rad, default deg: applies to the angles of eta0, v_r0's rates,
/// the reference's poses and headings, a table's angles, and noise_sigma), reference {kind: one of
/// registry::Paths() — helix | setpoint | line | waypoints | lawnmower | table — and that kind's keys
/// (registry::PathEntry::keys, docs/scenarios.md "Reference paths")},
/// current and disturbance {offset[6], amplitude[6], frequency[6], phase[6], phase2[6] (rad), product},
/// noise_sigma[12], eta0[6], v_r0[6], t_end, dt, observer_substeps, controller, observer, vehicle, nominal_vehicle,
/// plant_vehicle (each a built-in vehicle name or a vehicle YAML file; LoadScenarioYaml joins a relative path to the
/// scenario file's folder) and plant_perturbation {mass, inertia, added_mass, linear_damping, quadratic_damping}
/// (relative changes r > −1; docs/vehicles.md).
/// Unknown keys, wrong lengths and non-numbers throw InputError naming the key path; so do a key given twice (at
/// any depth), a key that is not a plain name, a second YAML document, a string that is not UTF-8, a controller or
/// observer that is not registered, and a value outside the limits of scenario/limits.hpp (dt in [1e-6, 1] s as for
/// `--dt`; the pitch of eta0 and reference.center checked in the unit written: |theta| < 89 deg).
#pragma once

#include <filesystem>
#include <string>

#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::io {

/// `base_dir`: the folder a relative `reference.file` (kind table) is read from (the scenario file's folder).
[[nodiscard]] scenario::Scenario ParseScenarioYaml(const std::string& text, const std::string& source,
                                                   const std::filesystem::path& base_dir = {});
/// Reads the file with io::ReadInputFile (a regular, non-empty UTF-8 file of at most 1 MiB) and parses it.
/// @throws InputError (field, path, …) when it cannot be read — `field` is what the user wrote: "SCENARIO" for
/// `simulate`, "--scenario" for `tune` — and as ParseScenarioYaml otherwise.
[[nodiscard]] scenario::Scenario LoadScenarioYaml(const std::filesystem::path& path,
                                                  const std::string& field = "SCENARIO");

/// The scenario as a complete YAML file (every key, `angle_unit: rad`, numbers in shortest round-trip form, the
/// reference as its path's ReferencePath::ToYaml): ParseScenarioYaml of it gives the same scenario, bit for bit, for
/// every built-in path kind (`uuvsmc show scenario NAME`).
[[nodiscard]] std::string ScenarioToYaml(const scenario::Scenario& scenario);

}  // namespace uuvsmc::io
