/// @file
/// One registry per kind (docs/architecture.md "Registry"): controllers, observers, integrators, vehicles and
/// reference paths, each entry with its name (the CLI and file word), a one-line description for help text and,
/// for the gains kinds, the field table of its gains and its factory. The built-in controllers and observers are
/// registered once each, in src/registry/builtin.hpp; everything else here (the lists, the lookups, the
/// closed-loop dispatch) is built from those registrations.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/registry/fields.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/log_sinks.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::registry {

/// A controller or observer kind.
struct GainsKind {
  std::string_view name;         ///< e.g. "fstsmc"
  std::string_view description;  ///< one line for help text
  std::span<const GainField> fields;  ///< its gains' fields, in the order a gains file writes them
  void (*validate)(const GainSet&) = nullptr;  ///< validates this kind's gains in the set (@throws InputError)
};

struct IntegratorEntry {
  std::string_view name;
  std::string_view description;
  sim::IntegratorKind kind;
};

struct VehicleEntry {
  std::string_view name;
  std::string_view description;
  model::VehicleParams (*params)() = nullptr;
  model::ThrusterLayout (*layout)() = nullptr;
};

/// A reference-path kind of the scenario file (`reference.kind`, scenario/path.hpp; built by io::ParseScenarioYaml).
struct PathEntry {
  std::string_view name;
  std::string_view description;
  std::string_view keys;  ///< the keys of its `reference` mapping besides kind, for help text
};

/// The registries, in the order the CLI lists them (the first is the default where a default is by order).
[[nodiscard]] std::span<const GainsKind> Controllers() noexcept;
[[nodiscard]] std::span<const GainsKind> Observers() noexcept;
[[nodiscard]] std::span<const IntegratorEntry> Integrators() noexcept;
[[nodiscard]] std::span<const VehicleEntry> Vehicles() noexcept;
[[nodiscard]] std::span<const PathEntry> Paths() noexcept;

/// The entry named `name`, or nullptr.
[[nodiscard]] const GainsKind* FindController(std::string_view name) noexcept;
[[nodiscard]] const GainsKind* FindObserver(std::string_view name) noexcept;
[[nodiscard]] const IntegratorEntry* FindIntegrator(std::string_view name) noexcept;
[[nodiscard]] const VehicleEntry* FindVehicle(std::string_view name) noexcept;
[[nodiscard]] const PathEntry* FindPath(std::string_view name) noexcept;
[[nodiscard]] const IntegratorEntry* FindIntegrator(sim::IntegratorKind kind) noexcept;

/// The names of a registry joined by `separator`, e.g. Names(Controllers(), ", ") == "fstsmc, stismc, pid".
template <class Entry>
[[nodiscard]] std::string Names(std::span<const Entry> entries, std::string_view separator) {
  std::string out;
  for (const Entry& e : entries) {
    if (!out.empty()) out += separator;
    out += e.name;
  }
  return out;
}

/// The vehicle every built-in experiment runs unless told otherwise: the paper's platform [Paper, Table 1].
inline constexpr std::string_view kDefaultVehicle = "paper";

/// Runs the closed loop (sim::RunClosedLoop) with the controller kind `controller` and the observer kind
/// `observer`, each built by its registration's factory from its gains in `gains` and the vehicle.
/// @throws InputError naming "--controller" / "--observer" for an unknown kind, and as sim::RunClosedLoop.
[[nodiscard]] sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer,
                                           const GainSet& gains, const scenario::Scenario& scenario,
                                           const model::Vehicle& vehicle, const model::ThrusterLayout& layout,
                                           const sim::SimOptions& options);

/// The same run with its samples handed to `sink` (sim::SinkRef wraps any sim::LogSink); RunResult::log is empty.
[[nodiscard]] sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer,
                                           const GainSet& gains, const scenario::Scenario& scenario,
                                           const model::Vehicle& vehicle, const model::ThrusterLayout& layout,
                                           const sim::SimOptions& options, sim::SinkRef sink);

/// Model mismatch (docs/vehicles.md "Model mismatch"): the controller and the observer are built from `nominal`,
/// the plant integrates `plant` (its M also gives the logged τ_MD = M⁻¹τ_E and the sink's RunInfo). The thruster
/// layout is the one allocation and τ_applied = B u use. With plant = nominal these are the runs above, bit for bit.
[[nodiscard]] sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer,
                                           const GainSet& gains, const scenario::Scenario& scenario,
                                           const model::Vehicle& nominal, const model::Vehicle& plant,
                                           const model::ThrusterLayout& layout, const sim::SimOptions& options);
[[nodiscard]] sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer,
                                           const GainSet& gains, const scenario::Scenario& scenario,
                                           const model::Vehicle& nominal, const model::Vehicle& plant,
                                           const model::ThrusterLayout& layout, const sim::SimOptions& options,
                                           sim::SinkRef sink);

}  // namespace uuvsmc::registry
