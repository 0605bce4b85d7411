#include "uuvsmc/app/experiment.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/metrics/online.hpp"
#include "uuvsmc/sim/log_sinks.hpp"
#include "uuvsmc/registry/registry.hpp"

namespace uuvsmc::app {

void Experiment::Validate() const {
  const registry::GainsKind* controller_kind = registry::FindController(controller);
  if (controller_kind == nullptr) {
    throw InputError("--controller", controller, "one of " + registry::Names(registry::Controllers(), ", "));
  }
  const registry::GainsKind* observer_kind = registry::FindObserver(observer);
  if (observer_kind == nullptr) {
    throw InputError("--observer", observer, "one of " + registry::Names(registry::Observers(), ", "));
  }
  scenario.Validate();
  options.Validate();
  metrics.Validate();
  controller_kind->validate(gains);
  observer_kind->validate(gains);
  vehicle.vehicle.params.Validate();
  if (plant_vehicle) plant_vehicle->vehicle.params.Validate();
  plant_perturbation.Validate();
}

model::VehicleParams Experiment::PlantParams() const {
  const model::VehicleParams& base = plant_vehicle ? plant_vehicle->vehicle.params : vehicle.vehicle.params;
  return plant_perturbation.any() ? plant_perturbation.Apply(base) : base;
}

io::ResolvedVehicle ResolveNominalVehicle(const scenario::Scenario& s, const std::string& vehicle_flag) {
  if (!vehicle_flag.empty()) return io::ResolveVehicle(vehicle_flag, "--vehicle");
  if (!s.nominal_vehicle.empty()) return io::ResolveVehicle(s.nominal_vehicle, "nominal_vehicle");
  if (!s.vehicle.empty()) return io::ResolveVehicle(s.vehicle, "vehicle");
  return io::ResolveVehicle(std::string(registry::kDefaultVehicle), "vehicle");
}

void ResolveVehicles(Experiment& ex, const std::string& vehicle_flag, const std::string& plant_vehicle_flag) {
  const scenario::Scenario& s = ex.scenario;
  ex.vehicle = ResolveNominalVehicle(s, vehicle_flag);
  ex.plant_vehicle.reset();
  if (!plant_vehicle_flag.empty()) {
    ex.plant_vehicle = io::ResolveVehicle(plant_vehicle_flag, "--plant-vehicle");
  } else if (!s.plant_vehicle.empty()) {
    ex.plant_vehicle = io::ResolveVehicle(s.plant_vehicle, "plant_vehicle");
  }
  ex.plant_perturbation = s.plant_perturbation;
  (void)ex.PlantParams();  // a perturbation that makes the plant invalid is found here, before any work
}

metrics::RunMetrics LogMetrics(const Experiment& ex, const model::Vehicle& plant, const sim::RunResult& run) {
  metrics::RunMetrics m;
  const auto& log = run.log;
  if (log.empty()) return m;
  m.tracking = metrics::ComputeTracking(log, ex.metrics);
  m.thrust = metrics::ComputeThrust(log, ex.scenario.dt);
  // The plant's M, as the loop's logged τ_MD and the online sink's RunInfo.
  if (ex.observer != "none") m.observer = metrics::ComputeObserver(log, plant.mass_matrix());
  return m;
}

ExperimentResult RunExperiment(const Experiment& ex) {
  ex.Validate();
  const model::Vehicle nominal(ex.vehicle.vehicle.params);
  const model::Vehicle plant(ex.PlantParams());
  const model::ThrusterLayout& layout = ex.vehicle.vehicle.layout;
  ExperimentResult result;
  result.run = ex.mismatch() ? registry::RunClosedLoop(ex.controller, ex.observer, ex.gains, ex.scenario, nominal,
                                                       plant, layout, ex.options)
                             : registry::RunClosedLoop(ex.controller, ex.observer, ex.gains, ex.scenario, nominal,
                                                       layout, ex.options);
  result.metrics = LogMetrics(ex, plant, result.run);
  return result;
}

namespace {

/// Runs ex with the online metrics and, when given, a second sink; result.run.log stays empty.
ExperimentResult RunOnline(const Experiment& ex, std::optional<sim::SinkRef> also) {
  ex.Validate();
  const model::Vehicle nominal(ex.vehicle.vehicle.params);
  const model::Vehicle plant(ex.PlantParams());
  const model::ThrusterLayout& layout = ex.vehicle.vehicle.layout;
  metrics::OnlineMetricsSink online(ex.metrics, ex.observer != "none", ex.options.log_every);
  ExperimentResult result;
  const auto run = [&](sim::SinkRef sink) {
    return ex.mismatch() ? registry::RunClosedLoop(ex.controller, ex.observer, ex.gains, ex.scenario, nominal, plant,
                                                   layout, ex.options, sink)
                         : registry::RunClosedLoop(ex.controller, ex.observer, ex.gains, ex.scenario, nominal,
                                                   layout, ex.options, sink);
  };
  if (also) {
    sim::TeeSink<metrics::OnlineMetricsSink, sim::SinkRef> tee(online, *also);
    result.run = run(sim::SinkRef(tee));
  } else {
    result.run = run(sim::SinkRef(online));
  }
  if (online.samples() > 0) result.metrics = online.metrics();
  return result;
}

}  // namespace

ExperimentResult RunExperimentOnline(const Experiment& ex) { return RunOnline(ex, std::nullopt); }
ExperimentResult RunExperimentOnline(const Experiment& ex, sim::SinkRef also) { return RunOnline(ex, also); }

ExperimentResult RunExperimentToDirectory(const Experiment& ex, const std::filesystem::path& dir, int csv_every,
                                          bool log_sliding) {
  // One transaction (io::OutputSet): trajectory.csv is streamed into the staging directory while the run goes,
  // metrics.json staged after it, and both moved into place only when both are complete. A run that fails, or a
  // write that fails, leaves the previous outputs as they were.
  const std::filesystem::path csv_path = dir / "trajectory.csv";
  io::OutputSet outputs(dir, io::OutputKind::kDirectory);
  const std::filesystem::path staged_csv = outputs.BeginStaged("trajectory.csv");
  ExperimentResult result;
  {
    std::ofstream csv(staged_csv, std::ios::binary | std::ios::trunc);
    if (!csv) throw IoError::FromErrno(csv_path.string(), "write", errno);
    sim::StreamingCsvLog stream(csv, csv_every, log_sliding);
    result = RunOnline(ex, sim::SinkRef(stream));
    csv.close();
    if (!result.run.status.ok()) return result;  // the set is discarded: nothing new is written
    if (!stream.ok() || !csv) throw IoError::FromErrno(csv_path.string(), "write", errno);
  }
  outputs.FinishStaged("trajectory.csv");
  outputs.Add("metrics.json", io::MetricsJson(Describe(ex), result.metrics, ex.metrics, result.run));
  outputs.Commit();
  return result;
}

namespace {

/// Whether the vehicle has the paper's parameters and thruster layout, value for value (the facts the paper's
/// readings state: W = B = m g, the B matrix of Table 1).
bool IsPapersVehicle(const io::VehicleFile& v) {
  const model::VehicleParams p = model::VehicleParams::Paper();
  const model::VehicleParams& q = v.params;
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  return q.mass == p.mass && q.inertia_cg == p.inertia_cg && q.r_g == p.r_g && q.r_b == p.r_b &&
         q.weight == p.weight && q.buoyancy == p.buoyancy && q.added_mass == p.added_mass &&
         q.linear_damping == p.linear_damping && q.quadratic_damping == p.quadratic_damping &&
         v.layout.size() == layout.size() && v.layout.configuration() == layout.configuration() &&
         v.layout.min_thrust() == layout.min_thrust() && v.layout.max_thrust() == layout.max_thrust();
}

}  // namespace

std::string ReadingsSummary(const Experiment& ex) {
  std::string out;
  out += "eta(0) angles read as degrees (docs/equations.md §8.1, register 12)\n";
  out += fmt::format("T_end = {} s, control period dt = {} s, observer sub-steps = {} (register 13)\n",
                     ex.scenario.t_end, ex.scenario.dt, ex.scenario.observer_substeps);
  // The paper's readings of its vehicle (registers 10, 11, 14) only for the paper's vehicle (the built-in, or a
  // file with its numbers: `show vehicle paper` loaded back reads the same); any other vehicle's facts come from
  // the vehicle that ran.
  const io::ResolvedVehicle& nominal = ex.vehicle;
  if (IsPapersVehicle(nominal.vehicle)) {
    out += "M_A, D_L, D_N positive in Eq. (8); W = B = m g (register 10, 11)\n";
    out += "thruster matrix B rebuilt from Table 1, positive angle toward starboard (register 14)\n";
  } else {
    const model::VehicleParams& p = nominal.vehicle.params;
    out += fmt::format("vehicle {} ({}): W = {} N, B = {} N (m g = {} N); M_A, D_L, D_N positive in Eq. (8) as the "
                       "vehicle gives them\n",
                       nominal.vehicle.name, nominal.source, p.weight, p.buoyancy, p.mass * p.gravity);
    out += fmt::format("thruster matrix B of vehicle {}: {} thrusters (docs/vehicles.md)\n", nominal.vehicle.name,
                       nominal.vehicle.layout.size());
  }
  if (ex.mismatch()) {
    const model::VehicleParams plant = ex.PlantParams();
    out += fmt::format("plant: vehicle {}{}: W = {} N, B = {} N (model mismatch, docs/vehicles.md)\n",
                       ex.plant_vehicle ? ex.plant_vehicle->vehicle.name : nominal.vehicle.name,
                       ex.plant_perturbation.any() ? " perturbed" : "", plant.weight, plant.buoyancy);
  }
  out += "observer input: applied (saturated) wrench B sat(B+ tau) (register 18)\n";
  out += fmt::format("metrics: RMSE over the whole run; convergence band {} (alt {}) of |e(0)|; steady state = mean "
                     "over the last {} of the run (register 15)\n",
                     ex.metrics.settling_band, ex.metrics.settling_band_alt, ex.metrics.steady_state_fraction);
  if (ex.controller == "fstsmc") {
    // K₂ as run: the paper's reading (register 1) when it is the paper's, else what the gains file gave.
    const Vector6& k2 = ex.gains.fstsmc.K2;
    const bool papers = k2 == control::FstsmcGains{}.K2;
    out += fmt::format("K2 = diag({}) ({}); tau_MD = M0^-1 tau_D (register 6)\n",
                       fmt::join(k2.data(), k2.data() + 6, ","),
                       papers ? "register 1" : "from the gains, not the paper's reading of register 1");
  }
  if (ex.observer != "none" && (ex.controller == "fstsmc" || ex.controller == "stismc")) {
    // The derivative of v̂_f enters (41) and STISMC's law (not PID's): its mode as the controller's gains say.
    const bool stismc = ex.controller == "stismc";
    const auto mode = stismc ? ex.gains.stismc.vf_dot_mode : ex.gains.fstsmc.vf_dot_mode;
    const double time_constant =
        stismc ? ex.gains.stismc.vf_dot_filter_time_constant : ex.gains.fstsmc.vf_dot_filter_time_constant;
    const std::string mode_name = mode == control::VfDotMode::kLiteral ? "literal"
                                  : mode == control::VfDotMode::kFiltered
                                      ? fmt::format("filtered (time constant {} s)", time_constant)
                                      : "omit";
    out += fmt::format("d/dt v_f_hat in (41): {} (register 9), fed as the {} of the observer's sub-steps\n",
                       mode_name,
                       ex.options.vf_dot_feed == sim::SimOptions::VfDotFeed::kPeriodAverage
                           ? "period average"
                           : "last right-hand side");
  }
  if (ex.controller == "stismc") out += "STISMC is a reconstruction (docs/baselines.md §3)\n";
  if (ex.observer == "ffteso") out += "FFTESO is a reconstruction (docs/baselines.md §4)\n";
  return out;
}

io::RunDescription Describe(const Experiment& ex) {
  io::RunDescription desc;
  desc.scenario = ex.scenario.name;
  desc.controller = ex.controller;
  desc.observer = ex.observer;
  desc.integrator = registry::FindIntegrator(ex.options.integrator)->name;
  desc.dt = ex.scenario.dt;
  desc.t_end = ex.scenario.t_end;
  desc.rtol = ex.options.rtol;
  desc.atol = ex.options.atol;
  desc.observer_substeps = ex.scenario.observer_substeps;
  desc.seed = ex.options.seed;
  desc.attitude = ex.options.attitude == sim::AttitudeKind::kQuaternion ? "quaternion" : "euler";
  registry::GainSet used = ex.gains;  // record the types that ran, whatever the file said, and both sections
  used.controller_type = ex.controller;
  used.observer_type = ex.observer;
  used.controller_given = true;
  used.observer_given = true;
  desc.gains_yaml = io::GainsToYaml(used);
  desc.readings = ReadingsSummary(ex);
  desc.resolved_scenario = ex.scenario;
  desc.gains = used;
  desc.options = ex.options;
  desc.vehicle = ex.vehicle;
  if (ex.mismatch()) {
    io::ResolvedVehicle plant = ex.plant_vehicle ? *ex.plant_vehicle : ex.vehicle;
    plant.vehicle.params = ex.PlantParams();
    desc.plant_vehicle = plant;
    desc.plant_perturbation = ex.plant_perturbation;
  }
  return desc;
}

RunFiles MakeRunFiles(const Experiment& ex, const ExperimentResult& result, int csv_every) {
  RunFiles files;
  files.trajectory_csv =
      io::TrajectoryCsv(result.run.log, csv_every, ex.options.attitude == sim::AttitudeKind::kQuaternion);
  files.metrics_json = io::MetricsJson(Describe(ex), result.metrics, ex.metrics, result.run);
  return files;
}

void AddRunOutputs(io::OutputSet& outputs, const std::filesystem::path& folder, const Experiment& ex,
                   const ExperimentResult& result, int csv_every) {
  // Both documents are built before either is staged: a formatter that throws stages nothing.
  const RunFiles files = MakeRunFiles(ex, result, csv_every);
  outputs.Add(folder / "trajectory.csv", files.trajectory_csv);
  outputs.Add(folder / "metrics.json", files.metrics_json);
}

void WriteRunOutputs(const std::filesystem::path& dir, const Experiment& ex, const ExperimentResult& result,
                     int csv_every) {
  io::OutputSet outputs(dir, io::OutputKind::kDirectory);
  AddRunOutputs(outputs, {}, ex, result, csv_every);
  outputs.Commit();
}

}  // namespace uuvsmc::app
