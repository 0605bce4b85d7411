// The Python module `uuvsmc._uuvsmc` (pybind11; docs/python.md): the exception types and translators, and the
// conversions shared by the bindings of sim.cpp and analysis.cpp.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <filesystem>
#include <string>

#include "common.hpp"
#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"

namespace uuvsmc::python {

namespace {

/// The one line the CLI prints after "uuvsmc: " (cli/exit_codes.hpp OneLine).
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

// Never destroyed: a Python object must not be released after the interpreter has finalised.
py::object& SimulationErrorType() {
  static auto* type = new py::object();
  return *type;
}

py::object& InputErrorType() {
  static auto* type = new py::object();
  return *type;
}

std::string OptionText(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value)) return py::str(value).cast<std::string>();  // refused by the parsers
  // Integers (int, numpy integers: anything with __index__) in decimal.
  if (PyIndex_Check(value.ptr()) != 0) {
    return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()))).cast<std::string>();
  }
  // Other numbers (float, numpy floats) as the Python float's repr, shortest round-trip.
  return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
}

std::string DictToYaml(const py::handle& mapping) {
  const py::module_ json = py::module_::import("json");
  return json.attr("dumps")(mapping, py::arg("allow_nan") = false).cast<std::string>();
}

scenario::Scenario ScenarioOf(const py::handle& s) {
  if (py::isinstance<scenario::Scenario>(s)) return s.cast<scenario::Scenario>();
  if (py::isinstance<py::str>(s) || py::isinstance(s, py::module_::import("os").attr("PathLike"))) {
    const std::string name = py::str(py::module_::import("os").attr("fspath")(s)).cast<std::string>();
    // As the CLI's SCENARIO (cli/cmd_simulate.cpp ResolveScenario).
    const std::filesystem::path path(name);
    if (path.extension() == ".yaml" || path.extension() == ".yml") return io::LoadScenarioYaml(path, "SCENARIO");
    return scenario::FindBuiltinScenario(name);
  }
  if (py::isinstance<py::dict>(s)) return io::ParseScenarioYaml(DictToYaml(s), "scenario dict");
  throw py::type_error("scenario: a uuvsmc.Scenario, a built-in name, a .yaml/.yml path or a dict");
}

void RaiseSimulationError(const std::string& message, double time, const double* state, const std::string& code) {
  py::object error = SimulationErrorType()(message);
  error.attr("time") = py::float_(time);
  py::array_t<double> s(12);
  for (int i = 0; i < 12; ++i) s.mutable_at(i) = state[i];
  error.attr("state") = s;
  error.attr("code") = py::str(code);
  PyErr_SetObject(SimulationErrorType().ptr(), error.ptr());
  throw py::error_already_set();
}

}  // namespace uuvsmc::python

PYBIND11_MODULE(_uuvsmc, m) {
  namespace py = pybind11;
  using namespace uuvsmc::python;
  m.doc() = "uuvsmc: UUV trajectory tracking with super-twisting sliding-mode control (C++ core; docs/python.md).";
  m.attr("__version__") = uuvsmc::build_info::kVersion;

  InputErrorType() = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "uuvsmc.InputError",
      "Bad input (a ValueError): str(e) is the one line `uuvsmc` prints after 'uuvsmc: ' for the same input;\n"
      ".field, .value and .allowed are its parts.",
      PyExc_ValueError, nullptr));
  SimulationErrorType() = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "uuvsmc.SimulationError",
      "A run failed numerically (a RuntimeError): .time (s) and .state (the 12-vector [eta; v_r] where it stopped)\n"
      "and .code (euler_singularity, non_finite, diverged, integrator_failure).",
      PyExc_RuntimeError, nullptr));
  m.attr("InputError") = InputErrorType();
  m.attr("SimulationError") = SimulationErrorType();

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const uuvsmc::InputError& e) {
      py::object error = InputErrorType()(OneLine(e.what()));
      error.attr("field") = e.field();
      error.attr("value") = e.value();
      error.attr("allowed") = e.allowed();
      PyErr_SetObject(InputErrorType().ptr(), error.ptr());
    } catch (const uuvsmc::IoError& e) {
      PyErr_SetString(PyExc_OSError, OneLine(e.what()).c_str());
    }
  });

  BindSimulation(m);
  BindAnalysis(m);
}
