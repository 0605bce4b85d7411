/// @file
/// Vehicles from YAML (docs/vehicles.md): one top-level key `vehicle` with
///   name, description, mass, inertia (3 or 3×3), r_g[3], r_b[3], g, weight, buoyancy, added_mass (6 or 6×6),
///   linear_damping (6 or 6×6), quadratic_damping[6], thrusters: [{position[3], direction[3], min, max, weight}].
/// Reading validates everything and throws InputError naming the field path (`vehicle.thrusters[3].direction`),
/// the value and what is allowed; writing gives a complete file that reads back to the same doubles. A vehicle
/// on the command line or in a scenario is a built-in name (registry::Vehicles()) or such a file (ResolveVehicle).
#pragma once

#include <filesystem>
#include <string>

#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace uuvsmc::io {

/// What a vehicle file holds.
struct VehicleFile {
  std::string name;
  std::string description;
  model::VehicleParams params;
  model::ThrusterLayout layout{model::ThrusterLayout::Paper()};
};

/// A vehicle as a run uses it: the file's contents and where they came from.
struct ResolvedVehicle {
  VehicleFile vehicle{"paper", "", model::VehicleParams::Paper(), model::ThrusterLayout::Paper()};
  std::string source{"built-in"};  ///< "built-in", or the file's path as the user (or the scenario) gave it
};

/// Parses vehicle YAML text; `source` names the text in a message about the document itself.
/// @throws InputError naming the field: malformed YAML, a second document, a key given twice or not a plain name,
///         an unknown or missing key, a value of the wrong shape or not a number, and every check of
///         model::VehicleParams::Validate and model::ThrusterLayout (a zero or non-finite thruster direction,
///         min >= max, a layout that cannot actuate a DOF), each under its `vehicle.` path.
[[nodiscard]] VehicleFile ParseVehicleYaml(const std::string& text, const std::string& source);

/// Reads the file with io::ReadInputFile (a regular, non-empty UTF-8 file of at most 1 MiB) and parses it.
/// @throws InputError (field, path, …) when it cannot be read, else as ParseVehicleYaml.
[[nodiscard]] VehicleFile LoadVehicleYaml(const std::filesystem::path& path, const std::string& field);

/// The complete YAML text of `v`: every key, numbers in shortest round-trip form (a diagonal matrix as its six or
/// three diagonal entries), so ParseVehicleYaml(VehicleToYaml(v)) gives the same doubles.
[[nodiscard]] std::string VehicleToYaml(const VehicleFile& v);

/// The built-in vehicle `name` (registry::Vehicles()) as a VehicleFile, or nullopt-like failure:
/// @throws InputError (field, name, the built-in names) for an unknown name.
[[nodiscard]] VehicleFile BuiltinVehicle(const std::string& name, const std::string& field);

/// A built-in name or a YAML file (a name ending in .yaml or .yml); a relative file path is taken relative to
/// `base_dir` (the scenario file's folder; empty: the working directory). `field` is what the user wrote
/// (`--vehicle`, `vehicle`, `plant_vehicle`).
/// @throws InputError for an unknown name or a file that cannot be read or is invalid.
[[nodiscard]] ResolvedVehicle ResolveVehicle(const std::string& name_or_file, const std::string& field,
                                             const std::filesystem::path& base_dir = {});

}  // namespace uuvsmc::io
