// Python bindings of the simulation (docs/python.md): Scenario, Gains, Vehicle, simulate() and its result, and the
// adapter that runs a Python callable as the control law.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "cli/app.hpp"
#include "common.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/ffteso.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::python {

namespace {

// ------------------------------------------------------------------------------------------- the Python controller

/// A Python callable as the control law (control::Controller): Compute acquires the GIL, calls
/// law(t, eta, v_r, eta_d, deta_d, ddeta_d, estimate) with fresh numpy arrays (estimate: (3, 6), the rows v̂_f,
/// τ̂_MD, dv̂_f/dt) and reads τ (6,) back. Reset calls law.reset() when the callable has one. A Python exception
/// stops the run (kNonFinite) and is re-raised by simulate() after the loop; nothing escapes the noexcept calls.
class PyController {
 public:
  explicit PyController(py::object law) : law_(std::move(law)) {}
  ~PyController() {
    py::gil_scoped_acquire gil;
    law_ = py::object();
  }
  PyController(const PyController&) = delete;
  PyController& operator=(const PyController&) = delete;

  void Reset(const control::ControlInput& /*first*/) noexcept {
    try {
      py::gil_scoped_acquire gil;
      if (py::hasattr(law_, "reset")) law_.attr("reset")();
    } catch (...) {
      if (!error_) error_ = std::current_exception();
    }
  }

  StepStatus Compute(const control::ControlInput& in, double /*dt*/, Vector6* tau_out) noexcept {
    if (error_) return StepStatus::kNonFinite;
    try {
      py::gil_scoped_acquire gil;
      const auto vec = [](const Vector6& v) { return py::array_t<double>(6, v.data()); };
      py::array_t<double> estimate({3, 6});
      auto e = estimate.mutable_unchecked<2>();
      for (int i = 0; i < 6; ++i) {
        e(0, i) = in.estimate.v_f_hat[i];
        e(1, i) = in.estimate.tau_md_hat[i];
        e(2, i) = in.estimate.v_f_hat_dot[i];
      }
      const py::object tau = law_(in.t, vec(in.eta), vec(in.v_r), vec(in.ref.eta_d), vec(in.ref.eta_d_dot),
                                  vec(in.ref.eta_d_ddot), estimate);
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(tau);
      if (!a || a.ndim() != 1 || a.shape(0) != 6) {
        throw py::value_error("controller: the control law must return 6 numbers (tau, N and N*m), got " +
                              py::repr(tau).cast<std::string>());
      }
      Vector6 out;
      for (int i = 0; i < 6; ++i) out[i] = a.at(i);
      if (!out.allFinite()) return StepStatus::kNonFinite;
      *tau_out = out;
      return StepStatus::kOk;
    } catch (...) {
      error_ = std::current_exception();
      return StepStatus::kNonFinite;
    }
  }

  /// The exception the callable raised (or null).
  [[nodiscard]] const std::exception_ptr& error() const noexcept { return error_; }

 private:
  py::object law_;
  std::exception_ptr error_;
};
static_assert(control::Controller<PyController>);

/// The experiment's run with `law` as the controller and the experiment's observer, as app::RunExperiment
/// (the same vehicles, log and metrics). Called without the GIL.
app::ExperimentResult RunWithPythonController(const app::Experiment& ex, PyController& law) {
  ex.Validate();
  const model::Vehicle nominal(ex.vehicle.vehicle.params);
  const model::Vehicle plant(ex.PlantParams());
  const model::ThrusterLayout& layout = ex.vehicle.vehicle.layout;
  std::variant<observer::NoObserver, observer::Eshsmo, observer::Ffteso> obs;
  if (ex.observer == "eshsmo") {
    obs.emplace<observer::Eshsmo>(nominal, ex.gains.eshsmo);
  } else if (ex.observer == "ffteso") {
    obs.emplace<observer::Ffteso>(nominal, ex.gains.ffteso);
  }
  app::ExperimentResult result;
  result.run = std::visit(
      [&](auto& o) { return sim::RunClosedLoop(ex.scenario, plant, layout, law, o, ex.options); }, obs);
  result.metrics = app::LogMetrics(ex, plant, result.run);
  return result;
}

/// A (6, 6) numpy copy of an Eigen matrix (row-major in Python, as printed).
py::array_t<double> Matrix6Array(const Matrix6& a) {
  py::array_t<double> out({6, 6});
  auto o = out.mutable_unchecked<2>();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) o(i, j) = a(i, j);
  }
  return out;
}

struct VehicleModel {
  explicit VehicleModel(const model::VehicleParams& params) : vehicle(params) {}
  model::Vehicle vehicle;
};

// ------------------------------------------------------------------------------------------------ the result type

/// One run: the experiment as it ran, its full log (one row per control sample) and metrics.json's text.
struct SimulationResult {
  app::Experiment experiment;
  app::ExperimentResult result;
  std::string metrics_json;
  bool python_controller{false};
};

/// A read-only numpy view of one LogRow member over the whole log: shape (N,) or (N, cols), row stride
/// sizeof(LogRow), base the result object (no copy).
py::array LogView(const py::object& self, std::size_t offset, py::ssize_t cols, const py::dtype& dtype,
                  py::ssize_t item) {
  const auto& r = self.cast<const SimulationResult&>();
  const auto& log = r.result.run.log;
  const auto n = static_cast<py::ssize_t>(log.size());
  if (n == 0) {  // a run with keep_log=False: empty arrays of the documented shape
    return cols == 0 ? py::array(dtype, {py::ssize_t{0}}, {item}) : py::array(dtype, {py::ssize_t{0}, cols}, {cols * item, item});
  }
  const char* base = reinterpret_cast<const char*>(log.data()) + offset;
  constexpr auto row = static_cast<py::ssize_t>(sizeof(sim::LogRow));
  py::array a = cols == 0 ? py::array(dtype, {n}, {row}, base, self)
                          : py::array(dtype, {n, cols}, {row, item}, base, self);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

template <class Member>
std::size_t OffsetOf(Member sim::LogRow::*member) {
  static const sim::LogRow probe;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*member)) -
                                  reinterpret_cast<const char*>(&probe));
}

std::size_t ThrustOffset() {
  static const sim::LogRow probe;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(probe.u.data()) -
                                  reinterpret_cast<const char*>(&probe));
}

/// The vehicle of a `vehicle` / `plant_vehicle` argument: a name or path goes to the CLI's resolution as its flag
/// would; a Vehicle built from a dict replaces the resolved one after.
struct VehicleArg {
  std::string flag;
  std::optional<io::ResolvedVehicle> replace;
};

VehicleArg VehicleArgOf(const py::handle& v, const char* what) {
  VehicleArg out;
  if (v.is_none()) return out;
  if (py::isinstance<PyVehicle>(v)) {
    const auto& pv = v.cast<const PyVehicle&>();
    if (pv.spec.empty()) {
      out.replace = pv.vehicle;
    } else {
      out.flag = pv.spec;
    }
    return out;
  }
  if (py::isinstance<py::str>(v) || py::isinstance(v, py::module_::import("os").attr("PathLike"))) {
    out.flag = py::str(py::module_::import("os").attr("fspath")(v)).cast<std::string>();
    return out;
  }
  throw py::type_error(std::string(what) + ": a uuvsmc.Vehicle, a built-in name or a .yaml/.yml path");
}

PyVehicle VehicleFromDict(const py::dict& d) {
  py::dict doc = d.contains("vehicle") ? d : py::dict(py::arg("vehicle") = d);
  PyVehicle v;
  v.vehicle.vehicle = io::ParseVehicleYaml(DictToYaml(doc), "vehicle dict");
  v.vehicle.source = "python dict";
  return v;
}

PyGains GainsFromMapping(const py::handle& d) { return PyGains{io::ParseGainsYaml(DictToYaml(d)), ""}; }

py::object SimulationResultObject(std::unique_ptr<SimulationResult> r) { return py::cast(std::move(r)); }

py::object Simulate(const py::object& scenario_arg, const py::object& controller, const py::object& observer,
                    const py::object& gains, const py::object& vehicle, const py::object& integrator,
                    const py::object& attitude, const py::object& rtol, const py::object& atol, const py::object& dt,
                    const py::object& t_end, const py::object& seed, const py::object& observer_substeps,
                    const py::object& plant_vehicle, bool keep_log) {
  // Everything Python is read here, with the GIL; the C++ work below runs without it.
  cli::SimulateArgs args;
  py::object law;
  if (!controller.is_none()) {
    if (py::isinstance<py::str>(controller)) {
      args.controller = controller.cast<std::string>();
    } else if (PyCallable_Check(controller.ptr()) != 0) {
      law = controller;
    } else {
      throw py::type_error("controller: a controller name (str) or a callable control law");
    }
  }
  if (!observer.is_none()) args.observer = py::str(observer).cast<std::string>();
  if (!integrator.is_none()) args.integrator = py::str(integrator).cast<std::string>();
  if (!attitude.is_none()) args.attitude = py::str(attitude).cast<std::string>();
  if (!rtol.is_none()) args.rtol = OptionText(rtol);
  if (!atol.is_none()) args.atol = OptionText(atol);
  if (!dt.is_none()) args.dt = OptionText(dt);
  if (!t_end.is_none()) args.t_end = OptionText(t_end);
  if (!seed.is_none()) args.seed = OptionText(seed);
  if (!observer_substeps.is_none()) args.observer_substeps = OptionText(observer_substeps);
  std::optional<registry::GainSet> gain_set;
  if (!gains.is_none()) {
    if (py::isinstance<PyGains>(gains)) {
      gain_set = gains.cast<const PyGains&>().gains;
    } else if (py::isinstance<py::dict>(gains)) {
      gain_set = GainsFromMapping(gains).gains;
    } else if (py::isinstance<py::str>(gains) || py::isinstance(gains, py::module_::import("os").attr("PathLike"))) {
      args.gains = py::str(py::module_::import("os").attr("fspath")(gains)).cast<std::string>();
    } else {
      throw py::type_error("gains: a uuvsmc.Gains, a dict or a gains YAML path");
    }
  }
  const VehicleArg nominal = VehicleArgOf(vehicle, "vehicle");
  const VehicleArg plant = VehicleArgOf(plant_vehicle, "plant_vehicle");
  args.vehicle = nominal.flag;
  args.plant_vehicle = plant.flag;
  scenario::Scenario scenario = ScenarioOf(scenario_arg);
  if (py::isinstance<py::str>(scenario_arg)) args.scenario = scenario_arg.cast<std::string>();

  auto out = std::make_unique<SimulationResult>();
  out->python_controller = static_cast<bool>(law);
  std::optional<PyController> py_law;
  if (law) py_law.emplace(law);
  {
    py::gil_scoped_release release;
    app::Experiment ex = cli::BuildExperiment(args, std::move(scenario), std::move(gain_set));
    if (nominal.replace || plant.replace) {
      if (nominal.replace) ex.vehicle = *nominal.replace;
      if (plant.replace) ex.plant_vehicle = *plant.replace;
      ex.Validate();
    }
    out->result = py_law     ? RunWithPythonController(ex, *py_law)
                  : keep_log ? app::RunExperiment(ex)
                             : app::RunExperimentOnline(ex);  // the CLI's run: metrics online, no log
    out->experiment = std::move(ex);
  }
  if (py_law && py_law->error()) std::rethrow_exception(py_law->error());
  const auto& status = out->result.run.status;
  if (!status.ok()) {
    // The CLI's line (cli/cmd_simulate.cpp), without its "uuvsmc: " prefix.
    RaiseSimulationError(fmt::format("run failed ({}) at t = {:.6g} s: {}; state = [{}]", sim::ToString(status.code),
                                     status.t, status.message,
                                     fmt::format("{:.6g}", fmt::join(status.state.data(), status.state.data() + 12, ", "))),
                         status.t, status.state.data(), sim::ToString(status.code));
  }
  {
    py::gil_scoped_release release;
    const app::Experiment& ex = out->experiment;
    if (out->python_controller) {
      // The description of the kind the experiment names would credit its gains; the law was Python's.
      io::RunDescription d = app::Describe(ex);
      nlohmann::json j = nlohmann::json::parse(io::MetricsJson(d, out->result.metrics, ex.metrics, out->result.run));
      j["controller"] = "python";
      j["experiment"]["gains"].erase("controller");
      j["settings"].erase("gains_yaml");
      out->metrics_json = j.dump(2);
    } else {
      out->metrics_json = io::MetricsJson(app::Describe(ex), out->result.metrics, ex.metrics, out->result.run);
    }
  }
  return SimulationResultObject(std::move(out));
}

}  // namespace

void BindSimulation(py::module_& m) {
  // ------------------------------------------------------------------------------------------------------- Scenario
  py::class_<scenario::Scenario>(m, "Scenario", R"doc(
A scenario: reference path, current, disturbance, noise, initial state, horizon and control period.

Scenario(name) is a built-in (uuvsmc.scenarios()); Scenario("file.yaml") reads a scenario file as
`uuvsmc simulate file.yaml` does; Scenario(dict) parses a mapping with the keys of a scenario file
(docs/scenarios.md). Bad input raises ValueError with the CLI's one-line message.)doc")
      .def(py::init([](const py::object& s) { return ScenarioOf(s); }), py::arg("source"),
           "A built-in name, a .yaml/.yml path or a dict with the keys of a scenario file.")
      .def_static("builtin_names", [] {
            std::vector<std::string> names;
            for (const scenario::Scenario& s : scenario::BuiltinScenarios()) names.push_back(s.name);
            return names;
          }, "The names of the built-in scenarios, in the order `uuvsmc scenarios` lists them.")
      .def_readonly("name", &scenario::Scenario::name, "Its name (a built-in's, or the file's `name`).")
      .def_readonly("description", &scenario::Scenario::description, "One line.")
      .def_readwrite("t_end", &scenario::Scenario::t_end, "Horizon, s (validated when a run starts).")
      .def_readwrite("dt", &scenario::Scenario::dt, "Control period, s (validated when a run starts).")
      .def_readwrite("observer_substeps", &scenario::Scenario::observer_substeps,
                     "Observer steps per control period.")
      .def_readonly("default_controller", &scenario::Scenario::default_controller,
                    "The controller a run uses when none is named.")
      .def_readonly("default_observer", &scenario::Scenario::default_observer,
                    "The observer a run uses when none is named.")
      .def_property_readonly("reference_kind", [](const scenario::Scenario& s) { return std::string(s.reference->kind()); },
                             "The reference path's kind (helix, setpoint, line, waypoints, lawnmower, table).")
      .def_property_readonly("eta0", [](const scenario::Scenario& s) { return py::array_t<double>(6, s.eta0.data()); },
                             "eta(0) (m, rad), a copy.")
      .def("reference", [](const scenario::Scenario& s, double t) {
            const signals::Reference r = s.reference->Evaluate(t);
            py::array_t<double> out({3, 6});
            auto o = out.mutable_unchecked<2>();
            for (int i = 0; i < 6; ++i) {
              o(0, i) = r.eta_d[i];
              o(1, i) = r.eta_d_dot[i];
              o(2, i) = r.eta_d_ddot[i];
            }
            return out;
          }, py::arg("t"), "The reference at time t (s): a (3, 6) array, rows eta_d, deta_d, ddeta_d (rad).")
      .def("to_yaml", &io::ScenarioToYaml, "The scenario as a complete, loadable YAML file (`uuvsmc show scenario`).")
      .def("__repr__", [](const scenario::Scenario& s) { return "<uuvsmc.Scenario " + s.name + ">"; });

  // ---------------------------------------------------------------------------------------------------------- Gains
  py::class_<PyGains>(m, "Gains", R"doc(
The gains of the controllers and observers (the gains file, docs/architecture.md "Gains file").

Gains() are the paper's values; Gains(dict) or Gains(controller={...}, observer={...}) parse the sections of a
gains file (keys as in `uuvsmc show gains`); Gains.from_yaml(path) reads a file as `--gains` does. Only the
sections given are recorded, so a set with a controller section alone keeps the scenario's observer.)doc")
      .def(py::init([](const py::object& mapping, const py::kwargs& kwargs) {
             if (!mapping.is_none() && kwargs.size() > 0) {
               throw py::type_error("Gains: a dict or keyword arguments, not both");
             }
             if (!mapping.is_none()) return GainsFromMapping(mapping);
             if (kwargs.size() > 0) return GainsFromMapping(kwargs);
             return PyGains{};
           }),
           py::arg("mapping") = py::none(), "The paper's gains, or the sections of a gains file as a dict/keywords.")
      .def_static("from_yaml", [](const std::string& path) { return PyGains{io::LoadGainsYaml(path, "--gains"), path}; },
                  py::arg("path"), "Reads a gains file (errors name `--gains`, as the CLI's).")
      .def_static("from_yaml_text", [](const std::string& text) { return PyGains{io::ParseGainsYaml(text), ""}; },
                  py::arg("text"), "Parses gains YAML text.")
      .def_property_readonly("controller_type", [](const PyGains& g) { return g.gains.controller_type; },
                             "The controller kind the set names (fstsmc, stismc, pid, open_loop).")
      .def_property_readonly("observer_type", [](const PyGains& g) { return g.gains.observer_type; },
                             "The observer kind the set names (eshsmo, ffteso, none).")
      .def_property_readonly("controller_given", [](const PyGains& g) { return g.gains.controller_given; },
                             "Whether a controller section was given.")
      .def_property_readonly("observer_given", [](const PyGains& g) { return g.gains.observer_given; },
                             "Whether an observer section was given.")
      .def_readonly("path", &PyGains::path, "The file it was read from ('' otherwise).")
      .def("to_yaml", [](const PyGains& g) { return io::GainsToYaml(g.gains); },
           "The set as gains YAML (what `uuvsmc simulate --gains` reads).")
      .def("__repr__", [](const PyGains& g) {
        return "<uuvsmc.Gains controller=" + g.gains.controller_type + " observer=" + g.gains.observer_type + ">";
      });

  // -------------------------------------------------------------------------------------------------------- Vehicle
  py::class_<PyVehicle>(m, "Vehicle", R"doc(
A vehicle: rigid-body, added-mass, damping and restoring parameters and its thruster layout (docs/vehicles.md).

Vehicle(name) is a built-in (uuvsmc.vehicles()), Vehicle("file.yaml") reads a vehicle file, Vehicle(dict) parses
the keys of a vehicle file's `vehicle` mapping.)doc")
      .def(py::init([](const py::object& v) {
             if (py::isinstance<py::dict>(v)) return VehicleFromDict(v.cast<py::dict>());
             const std::string spec = py::str(py::module_::import("os").attr("fspath")(v)).cast<std::string>();
             return PyVehicle{io::ResolveVehicle(spec, "--vehicle"), spec};
           }),
           py::arg("source"), "A built-in name, a .yaml/.yml path or a dict of a vehicle file's keys.")
      .def_static("builtin_names", [] {
            std::vector<std::string> names;
            for (const registry::VehicleEntry& v : registry::Vehicles()) names.emplace_back(v.name);
            return names;
          }, "The built-in vehicles' names.")
      .def_property_readonly("name", [](const PyVehicle& v) { return v.vehicle.vehicle.name; }, "Its name.")
      .def_property_readonly("source", [](const PyVehicle& v) { return v.vehicle.source; },
                             "'built-in', the file's path, or 'python dict'.")
      .def_property_readonly("mass", [](const PyVehicle& v) { return v.vehicle.vehicle.params.mass; }, "kg.")
      .def_property_readonly("thruster_count", [](const PyVehicle& v) { return v.vehicle.vehicle.layout.size(); },
                             "The number of thrusters of its layout (the columns of SimulationResult.thrust).")
      .def("mass_matrix", [](const PyVehicle& v) { return Matrix6Array(model::Vehicle(v.vehicle.vehicle.params).mass_matrix()); },
           "M = M_RB + M_A, (6, 6) [Paper, Eq. (9)].")
      .def("model", [](const PyVehicle& v) { return VehicleModel(v.vehicle.vehicle.params); },
           "The rigid-body model of the vehicle for a control law written in Python (mass_matrix, f).")
      .def("to_yaml", [](const PyVehicle& v) { return io::VehicleToYaml(v.vehicle.vehicle); },
           "The vehicle as a complete, loadable YAML file (`uuvsmc show vehicle`).")
      .def("__repr__", [](const PyVehicle& v) { return "<uuvsmc.Vehicle " + v.vehicle.vehicle.name + ">"; });

  // --------------------------------------------------------------------------------------- model pieces for a law
  py::class_<VehicleModel>(m, "VehicleModel", R"doc(
The model terms a control law needs (model/vehicle.hpp), for prototyping laws in Python: M, M^-1 and
f(v_r, eta) = C(v_r) v_r + D(v_r) v_r + g(eta) [Paper, Eq. (9)]. Vehicle(...).model() makes one.)doc")
      .def("mass_matrix", [](const VehicleModel& v) { return Matrix6Array(v.vehicle.mass_matrix()); },
           "M = M_RB + M_A, (6, 6).")
      .def("mass_matrix_inverse", [](const VehicleModel& v) { return Matrix6Array(v.vehicle.mass_matrix_inverse()); },
           "M^-1, (6, 6).")
      .def("f", [](const VehicleModel& v, const Vector6& v_r, const Vector6& eta) {
            const Vector6 f = v.vehicle.F(v_r, eta);
            return py::array_t<double>(6, f.data());
          }, py::arg("v_r"), py::arg("eta"), "f(v_r, eta) = C(v_r) v_r + D(v_r) v_r + g(eta), (6,).");
  m.def("kinematics", [](const Vector6& eta, const Vector6& v_r) {
        model::KinematicsTerms k;
        if (const StepStatus s = model::ComputeKinematics(eta, v_r, &k); s != StepStatus::kOk) {
          throw py::value_error(std::string("kinematics: ") + ToString(s));
        }
        return py::make_tuple(Matrix6Array(k.j), Matrix6Array(k.j_inv), Matrix6Array(k.j_dot));
      }, py::arg("eta"), py::arg("v_r"),
      "(J, J^-1, dJ/dt) at eta, v_r, each (6, 6) [Paper, Eq. (6)]; ValueError at |cos theta| <= 1e-3.");
  m.def("pose_error", [](const Vector6& eta, const Vector6& eta_d) {
        const Vector6 e = PoseError(eta, eta_d);
        return py::array_t<double>(6, e.data());
      }, py::arg("eta"), py::arg("eta_d"), "eta - eta_d with the three angles wrapped to (-pi, pi].");

  // ----------------------------------------------------------------------------------------------- SimulationResult
  auto result = py::class_<SimulationResult>(m, "SimulationResult", R"doc(
One closed-loop run: one row per control sample k = 0 ... N (t = k dt).

The time series are read-only numpy views into the result's own log (no copy: each array's .base is this
object; rows are strided by the log row's size, so they are not C-contiguous - np.ascontiguousarray copies).
Shapes: t (N+1,); eta, eta_d, error, v_r, v_f, v_f_hat, tau_md, tau_md_hat, tau_command, tau_applied (N+1, 6)
in SI with angles in rad; thrust (N+1, n_thrusters); saturated_mask (N+1,) uint16; q (N+1, 4). float64 unless
noted. metrics is metrics.json as a dict (the same numbers as `uuvsmc simulate`).)doc");
  const py::dtype f64 = py::dtype::of<double>();
  const auto field = [&](const char* name, std::size_t offset, py::ssize_t cols, const char* doc) {
    result.def_property_readonly(
        name, [offset, cols, f64](const py::object& self) { return LogView(self, offset, cols, f64, 8); }, doc);
  };
  field("t", OffsetOf(&sim::LogRow::t), 0, "Sample times, s: (N+1,).");
  field("eta", OffsetOf(&sim::LogRow::eta), 6, "True pose eta (m, rad): (N+1, 6).");
  field("eta_d", OffsetOf(&sim::LogRow::eta_d), 6, "Desired pose eta_d (m, rad): (N+1, 6).");
  field("error", OffsetOf(&sim::LogRow::error), 6, "eta - eta_d, angles wrapped (m, rad): (N+1, 6).");
  field("v_r", OffsetOf(&sim::LogRow::v_r), 6, "True body velocity relative to the water: (N+1, 6).");
  field("v_f", OffsetOf(&sim::LogRow::v_f), 6, "True current (inertial): (N+1, 6).");
  field("v_f_hat", OffsetOf(&sim::LogRow::v_f_hat), 6, "Observer's current estimate: (N+1, 6).");
  field("tau_md", OffsetOf(&sim::LogRow::tau_md), 6, "True lumped disturbance M^-1 tau_E: (N+1, 6).");
  field("tau_md_hat", OffsetOf(&sim::LogRow::tau_md_hat), 6, "Observer's disturbance estimate: (N+1, 6).");
  field("tau_command", OffsetOf(&sim::LogRow::tau_command), 6, "Commanded wrench (N, N m): (N+1, 6).");
  field("tau_applied", OffsetOf(&sim::LogRow::tau_applied), 6, "Applied wrench B u (N, N m): (N+1, 6).");
  field("q", OffsetOf(&sim::LogRow::q), 4, "Attitude quaternion [w, x, y, z]: (N+1, 4).");
  result.def_property_readonly(
      "thrust",
      [f64](const py::object& self) {
        const auto cols = static_cast<py::ssize_t>(self.cast<const SimulationResult&>().experiment.vehicle.vehicle.layout.size());
        return LogView(self, ThrustOffset(), cols, f64, 8);
      },
      "Thruster forces u held over each period (N): (N+1, n_thrusters).");
  result.def_property_readonly(
      "saturated_mask",
      [](const py::object& self) {
        return LogView(self, OffsetOf(&sim::LogRow::saturated_mask), 0, py::dtype::of<std::uint16_t>(), 2);
      },
      "Bit i set when thruster i was clipped: (N+1,) uint16.");
  result
      .def_property_readonly("metrics_json", [](const SimulationResult& r) { return r.metrics_json; },
                             "metrics.json's text, as `uuvsmc simulate --out` writes it.")
      .def_property_readonly("scenario", [](const SimulationResult& r) { return r.experiment.scenario; },
                             "The scenario as it ran (after dt / t_end overrides).")
      .def_property_readonly("controller", [](const SimulationResult& r) {
            return r.python_controller ? std::string("python") : r.experiment.controller;
          }, "The controller kind that ran ('python' for a callable).")
      .def_property_readonly("observer", [](const SimulationResult& r) { return r.experiment.observer; },
                             "The observer kind that ran.")
      .def_property_readonly("wall_time_s", [](const SimulationResult& r) { return r.result.run.wall_time_s; },
                             "Wall-clock time of the loop, s.")
      .def_property_readonly("integrator_stats", [](const SimulationResult& r) {
            const auto& s = r.result.run.stats;
            py::dict d;
            d["steps"] = s.steps;
            d["rhs_evals"] = s.rhs_evals;
            d["error_test_failures"] = s.error_test_failures;
            d["nonlinear_convergence_failures"] = s.nonlinear_convergence_failures;
            d["reinitialisations"] = s.reinitialisations;
            return d;
          }, "The integrator's cumulative work.")
      .def("trajectory_csv", [](const SimulationResult& r, int every) {
            if (every < 1) throw InputError("every", std::to_string(every), "an integer >= 1");
            return io::TrajectoryCsv(r.result.run.log, every,
                                     r.experiment.options.attitude == sim::AttitudeKind::kQuaternion);
          }, py::arg("every") = 10,
          "trajectory.csv's text (every `every`-th sample; angles in degrees), as `simulate --out` writes it.")
      .def("__len__", [](const SimulationResult& r) { return r.result.run.log.size(); }, "The number of samples.")
      .def("__repr__", [](const SimulationResult& r) {
        return "<uuvsmc.SimulationResult " + r.experiment.scenario.name + " / " +
               (r.python_controller ? std::string("python") : r.experiment.controller) + " / " +
               r.experiment.observer + ", " + std::to_string(r.result.run.log.size()) + " samples>";
      });

  m.def("simulate", &Simulate, py::arg("scenario"), py::arg("controller") = py::none(),
        py::arg("observer") = py::none(), py::arg("gains") = py::none(), py::arg("vehicle") = py::none(),
        py::arg("integrator") = "cvode", py::kw_only(), py::arg("attitude") = py::none(),
        py::arg("rtol") = py::none(), py::arg("atol") = py::none(), py::arg("dt") = py::none(),
        py::arg("t_end") = py::none(), py::arg("seed") = py::none(), py::arg("observer_substeps") = py::none(),
        py::arg("plant_vehicle") = py::none(), py::arg("keep_log") = true, R"doc(
Runs one closed-loop experiment, as `uuvsmc simulate` does for the same inputs (the same numbers).

scenario: a Scenario, a built-in name, a .yaml/.yml path or a dict. controller: a kind (fstsmc, stismc, pid,
open_loop; default the scenario's or the gains file's) or a callable control law
law(t, eta, v_r, eta_d, deta_d, ddeta_d, estimate) -> tau (6,), estimate a (3, 6) array of the rows v_f_hat,
tau_md_hat, dv_f_hat/dt (the slow prototyping path: the GIL is taken at every step; law.reset() is called before
the first step if it exists). observer: eshsmo, ffteso or none. gains: a Gains, a dict or a gains file path.
vehicle, plant_vehicle: a Vehicle, a built-in name or a vehicle file. integrator: cvode, arkode or rk4. The other
options are those of the CLI (attitude euler|quaternion, rtol, atol, dt, t_end, seed, observer_substeps).
keep_log=False runs as the CLI without --out does (metrics online, no log: the arrays are empty; the metrics are
the same bit for bit; memory does not grow with the horizon; a callable controller always keeps the log).

The GIL is released while C++ runs: several threads can simulate at once. Raises ValueError (uuvsmc.InputError)
with the CLI's message for bad input, uuvsmc.SimulationError when the run fails numerically.)doc");

  m.def("scenarios", [] {
    std::vector<std::string> names;
    for (const scenario::Scenario& s : scenario::BuiltinScenarios()) names.push_back(s.name);
    return names;
  }, "The names of the built-in scenarios.");
  m.def("vehicles", [] {
    std::vector<std::string> names;
    for (const registry::VehicleEntry& v : registry::Vehicles()) names.emplace_back(v.name);
    return names;
  }, "The names of the built-in vehicles.");
  m.def("controllers", [] {
    std::vector<std::string> names;
    for (const registry::GainsKind& k : registry::Controllers()) names.emplace_back(k.name);
    return names;
  }, "The controller kinds.");
  m.def("observers", [] {
    std::vector<std::string> names;
    for (const registry::GainsKind& k : registry::Observers()) names.emplace_back(k.name);
    return names;
  }, "The observer kinds.");
  m.def("integrators", [] {
    std::vector<std::string> names;
    for (const registry::IntegratorEntry& k : registry::Integrators()) names.emplace_back(k.name);
    return names;
  }, "The plant integrators.");
}

}  // namespace uuvsmc::python
