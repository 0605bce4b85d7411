// Shared pieces of the Python module `uuvsmc._uuvsmc` (docs/python.md): the wrapped value types and the
// conversions between Python objects and the library's inputs.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::python {

namespace py = pybind11;

/// A vehicle as Python holds it: the resolved vehicle and, when it came from a built-in name or a file, that name
/// or path (handed to the CLI's resolution as `--vehicle` would be, so that the run records the same source).
struct PyVehicle {
  io::ResolvedVehicle vehicle;
  std::string spec;  ///< the name or path it was resolved from; empty for a vehicle built from a dict
};

/// A gains set with the path of the file it was read from (empty when built from a dict or keywords).
struct PyGains {
  registry::GainSet gains;
  std::string path;
};

/// The text of an option value as the CLI would receive it: a str as given, an int in decimal, a float in
/// shortest round-trip form (repr), so the CLI's strict parsers see exactly the number Python holds.
std::string OptionText(const py::handle& value);

/// A dict (or any JSON-serialisable mapping) as YAML text: JSON is YAML, so the library's own parsers read it and
/// report its errors under the same field paths as for a file.
std::string DictToYaml(const py::handle& mapping);

/// The scenario of a `scenario` argument: a Scenario object, a built-in name or a .yaml/.yml path (as the CLI's
/// SCENARIO), or a dict.
scenario::Scenario ScenarioOf(const py::handle& scenario);

/// Raises uuvsmc.SimulationError(message) with .time, .state (12,) and .code set.
[[noreturn]] void RaiseSimulationError(const std::string& message, double time, const double* state,
                                       const std::string& code);

/// The module's exception types, created once in PYBIND11_MODULE.
py::object& SimulationErrorType();
py::object& InputErrorType();

void BindSimulation(py::module_& m);  // sim.cpp: Scenario, Gains, Vehicle, simulate, SimulationResult
void BindAnalysis(py::module_& m);    // analysis.cpp: verify, tune, campaign

}  // namespace uuvsmc::python
