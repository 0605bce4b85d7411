#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <utility>
#include <ostream>

#include "cli/app.hpp"
#include "cli/parse.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/limits.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::cli {

const char* VersionString() { return build_info::kVersion; }

namespace {

scenario::Scenario ResolveScenario(const std::string& name) {
  const std::filesystem::path path(name);
  if (path.extension() == ".yaml" || path.extension() == ".yml") return io::LoadScenarioYaml(path, "SCENARIO");
  return scenario::FindBuiltinScenario(name);
}

std::string FormatVector(const Vector6& v) {
  return fmt::format("[{:.4g}, {:.4g}, {:.4g}, {:.4g}, {:.4g}, {:.4g}]", v[0], v[1], v[2], v[3], v[4], v[5]);
}

}  // namespace

app::Experiment BuildExperiment(const SimulateArgs& args) {
  return BuildExperiment(args, ResolveScenario(args.scenario), std::nullopt);
}

app::Experiment BuildExperiment(const SimulateArgs& args, scenario::Scenario scenario,
                                std::optional<registry::GainSet> gains) {
  app::Experiment ex;
  ex.scenario = std::move(scenario);
  // A name given as an option is checked here, under its flag; one from a file was checked by its parser.
  if (!args.controller.empty() && registry::FindController(args.controller) == nullptr) {
    throw InputError("--controller", args.controller, "one of " + registry::Names(registry::Controllers(), ", "));
  }
  if (!args.observer.empty() && registry::FindObserver(args.observer) == nullptr) {
    throw InputError("--observer", args.observer, "one of " + registry::Names(registry::Observers(), ", "));
  }
  ex.controller = args.controller.empty() ? ex.scenario.default_controller : args.controller;
  ex.observer = args.observer.empty() ? ex.scenario.default_observer : args.observer;
  if (gains || !args.gains.empty()) {
    ex.gains = gains ? std::move(*gains) : io::LoadGainsYaml(args.gains, "--gains");
    // A gains file names its controller and observer types; explicit options win, else the file decides.
    if (args.controller.empty() && ex.gains.controller_given) ex.controller = ex.gains.controller_type;
    if (args.observer.empty() && ex.gains.observer_given) ex.observer = ex.gains.observer_type;
  }
  const registry::IntegratorEntry* integrator = registry::FindIntegrator(args.integrator);
  if (integrator == nullptr) {
    throw InputError("--integrator", args.integrator, "one of " + registry::Names(registry::Integrators(), ", "));
  }
  ex.options.integrator = integrator->kind;
  if (args.attitude == "quaternion") {
    ex.options.attitude = sim::AttitudeKind::kQuaternion;
  } else if (!args.attitude.empty() && args.attitude != "euler") {
    throw InputError("--attitude", args.attitude, "one of euler, quaternion");
  }
  if (!args.rtol.empty()) ex.options.rtol = ParseDouble("--rtol", args.rtol, 1e-14, 0.1, "a number in [1e-14, 0.1]");
  if (!args.atol.empty()) ex.options.atol = ParseDouble("--atol", args.atol, 1e-16, 1.0, "a number in [1e-16, 1]");
  namespace limits = scenario::limits;
  if (!args.dt.empty()) {
    ex.scenario.dt = ParseDouble("--dt", args.dt, limits::kDtMin, limits::kDtMax, limits::kDtAllowed);
  }
  if (!args.t_end.empty()) {
    ex.scenario.t_end = ParseDouble("--t-end", args.t_end, std::numeric_limits<double>::denorm_min(),
                                    limits::kTEndMax, limits::kTEndAllowed);
  }
  if (ex.scenario.t_end < ex.scenario.dt) {
    // Blame what the user passed: --t-end if given, else --dt (the scenario itself has t_end >= dt).
    if (args.t_end.empty()) {
      throw InputError("--dt", FormatValue(ex.scenario.dt),
                       "a control period of at most the horizon (t_end = " + FormatValue(ex.scenario.t_end) +
                           " s of scenario " + ex.scenario.name + ")");
    }
    throw InputError("--t-end", FormatValue(ex.scenario.t_end),
                     "a horizon of at least one control period (dt = " + FormatValue(ex.scenario.dt) + " s)");
  }
  if (!args.seed.empty()) {
    ex.options.seed = ParseUnsigned("--seed", args.seed, 0, UINT64_MAX, "an unsigned 64-bit integer");
  }
  if (!args.observer_substeps.empty()) {
    ex.scenario.observer_substeps =
        static_cast<int>(ParseUnsigned("--observer-substeps", args.observer_substeps,
                                       limits::kObserverSubstepsMin, limits::kObserverSubstepsMax,
                                       limits::kObserverSubstepsAllowed));
  }
  app::ResolveVehicles(ex, args.vehicle, args.plant_vehicle);
  ex.Validate();
  // The shared run-length limits (sim::CheckRunLength), naming what the user wrote: the flag when one was given.
  (void)sim::CheckRunLength(ex.scenario.t_end, ex.scenario.dt, ex.scenario.observer_substeps,
                            !args.t_end.empty() ? "--t-end" : !args.dt.empty() ? "--dt" : "scenario.t_end",
                            !args.observer_substeps.empty() ? "--observer-substeps" : "scenario.observer_substeps");
  return ex;
}

int RunSimulateCommand(const SimulateArgs& args, std::ostream& out, std::ostream& err) {
  const app::Experiment ex = BuildExperiment(args);
  int csv_every = 10;
  if (!args.csv_every.empty()) {
    csv_every = static_cast<int>(ParseUnsigned("--csv-every", args.csv_every, 1, 1000000, "an integer >= 1"));
  }
  if (args.log_sliding && args.out.empty()) {
    throw InputError("--log-sliding", "given", "only with --out DIR (the columns go to DIR/trajectory.csv)");
  }
  std::filesystem::path out_dir;
  if (!args.out.empty()) {
    // Checked (created, probed, removed again) before the run, so an unwritable --out is found at once.
    out_dir = args.out;
    io::CheckOutputTarget(out_dir, io::OutputKind::kDirectory, "--out", {"trajectory.csv", "metrics.json"});
  }

  // No full log: the metrics online, trajectory.csv streamed to --out (memory independent of the horizon).
  const app::ExperimentResult result =
      out_dir.empty() ? app::RunExperimentOnline(ex)
                      : app::RunExperimentToDirectory(ex, out_dir, csv_every, args.log_sliding);
  const auto& status = result.run.status;
  if (!status.ok()) {
    err << fmt::format("uuvsmc: run failed ({}) at t = {:.6g} s: {}; state = [{}]\n", sim::ToString(status.code),
                       status.t, status.message,
                       fmt::format("{:.6g}", fmt::join(status.state.data(), status.state.data() + 12, ", ")));
    return 1;
  }

  if (out_dir.empty()) {
    out << io::MetricsJson(app::Describe(ex), result.metrics, ex.metrics, result.run);
    return 0;
  }
  out << fmt::format("{} / {} / {}: RMSE {} (m, deg); wall {:.3f} s; wrote {}\n", ex.scenario.name, ex.controller,
                     ex.observer, FormatVector(result.metrics.tracking.rmse), result.run.wall_time_s,
                     out_dir.string());
  return 0;
}

int RunScenariosCommand(std::ostream& out) {
  for (const scenario::Scenario& s : scenario::BuiltinScenarios()) {
    out << fmt::format("{:<22} {} [controller {}, observer {}, t_end {} s, dt {} s]\n", s.name, s.description,
                       s.default_controller, s.default_observer, s.t_end, s.dt);
  }
  return 0;
}

int RunVehiclesCommand(std::ostream& out) {
  for (const registry::VehicleEntry& v : registry::Vehicles()) {
    const model::VehicleParams params = v.params();
    out << fmt::format("{:<16} {:>2} thrusters  {:>8} kg  {}\n", v.name, v.layout().size(), params.mass,
                       v.description);
  }
  return 0;
}

}  // namespace uuvsmc::cli
