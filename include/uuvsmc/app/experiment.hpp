/// @file
/// One experiment by name: a scenario, a controller and an observer chosen by their CLI names, gains, and
/// simulator options → the run and its metrics. This is what `uuvsmc simulate` and `uuvsmc reproduce` call, and
/// what the verification suite re-runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/sim/log_sinks.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::app {

struct Experiment {
  scenario::Scenario scenario;
  std::string controller{"fstsmc"};  ///< a controller kind (registry::Controllers())
  std::string observer{"none"};      ///< an observer kind (registry::Observers())
  registry::GainSet gains;           ///< the paper's gains unless a file was given
  sim::SimOptions options;
  metrics::MetricsOptions metrics;
  /// The nominal vehicle: the controller's and observer's model, and its thruster layout is the allocation's
  /// (default: the built-in `paper`).
  io::ResolvedVehicle vehicle;
  /// The plant's vehicle when it is not the nominal one (model mismatch, docs/vehicles.md); its thrusters are not
  /// used (allocation and τ_applied = B u are the nominal layout's).
  std::optional<io::ResolvedVehicle> plant_vehicle;
  /// Applied to the plant's parameters (plant_vehicle, else the nominal vehicle's).
  model::VehiclePerturbation plant_perturbation;

  /// The parameters the plant integrates: plant_vehicle's (else the nominal's) with plant_perturbation applied.
  [[nodiscard]] model::VehicleParams PlantParams() const;
  /// Whether the plant differs from the nominal model (a plant vehicle or a perturbation is given).
  [[nodiscard]] bool mismatch() const noexcept { return plant_vehicle.has_value() || plant_perturbation.any(); }
  /// @throws InputError for an unknown controller/observer name or invalid scenario, gains, options or vehicles.
  void Validate() const;
};

/// Sets ex.vehicle, ex.plant_vehicle and ex.plant_perturbation from the scenario's vehicle keys and the command
/// line (docs/vehicles.md "In a scenario"): nominal = `vehicle_flag`, else scenario.nominal_vehicle, else
/// scenario.vehicle, else `paper`; plant = `plant_vehicle_flag`, else scenario.plant_vehicle, else the nominal one
/// (no plant_vehicle); the perturbation is the scenario's. Empty flags are not given.
/// @throws InputError naming the flag or the scenario key for an unknown name or an unreadable, invalid file.
void ResolveVehicles(Experiment& ex, const std::string& vehicle_flag, const std::string& plant_vehicle_flag);

/// The nominal vehicle alone, by the rule of ResolveVehicles (what `tune` simulates).
[[nodiscard]] io::ResolvedVehicle ResolveNominalVehicle(const scenario::Scenario& scenario,
                                                        const std::string& vehicle_flag);

struct ExperimentResult {
  sim::RunResult run;
  metrics::RunMetrics metrics;
};

/// The metrics of a run's log (tracking, thrust, and the observer's when one ran, with the plant's M as the loop
/// logs τ_MD): what RunExperiment computes after its run, for runs made another way (the Python controller). An
/// empty log leaves them default.
[[nodiscard]] metrics::RunMetrics LogMetrics(const Experiment& experiment, const model::Vehicle& plant,
                                             const sim::RunResult& run);

/// Runs the experiment with its vehicles (the paper's by default: registry::Vehicles() entry "paper"), through the
/// registry's closed-loop dispatch (registry::RunClosedLoop; the two-vehicle form when ex.mismatch()).
/// @throws InputError from Validate(); numerical failures are reported in run.status, never thrown.
[[nodiscard]] ExperimentResult RunExperiment(const Experiment& experiment);

/// The same run without a log: the metrics are computed online (metrics::OnlineMetricsSink, bit for bit those of
/// RunExperiment), so memory does not grow with the horizon; run.log is empty.
/// @throws InputError from Validate(); numerical failures are reported in run.status, never thrown.
[[nodiscard]] ExperimentResult RunExperimentOnline(const Experiment& experiment);
/// The online run with a second sink fed the same samples (sim::TeeSink; the metrics are unchanged).
/// @throws InputError from Validate(); numerical failures are reported in run.status, never thrown.
[[nodiscard]] ExperimentResult RunExperimentOnline(const Experiment& experiment, sim::SinkRef also);

/// The online run with trajectory.csv streamed to DIR as it is computed (sim::StreamingCsvLog, every csv_every-th
/// sample; byte-identical to WriteRunOutputs' file): memory does not grow with the horizon. The CSV goes to a
/// temporary name in DIR; after a completed run metrics.json is written atomically, then the CSV renamed into
/// place. A failed run writes nothing (the temporary is removed); DIR must exist. `log_sliding` adds the columns
/// s_1…s_6 of the controller's sliding variable (docs/outputs.md; NaN for PID); off, the file is as before.
/// @throws InputError from Validate(); IoError naming DIR/trajectory.csv or DIR/metrics.json when a write fails.
[[nodiscard]] ExperimentResult RunExperimentToDirectory(const Experiment& experiment,
                                                        const std::filesystem::path& dir, int csv_every,
                                                        bool log_sliding = false);

/// The paper readings an experiment relies on, one line each (printed in every report). The vehicle lines are the
/// paper's registers 10, 11 and 14 only for the paper's vehicle (parameters and layout equal to the built-in
/// `paper`'s, from whatever source); for any other, its name, source, W, B and thruster count, and under model
/// mismatch the plant's W and B.
[[nodiscard]] std::string ReadingsSummary(const Experiment& experiment);

/// What a report records of the experiment: identity, integrator settings, gains (YAML) and readings.
[[nodiscard]] io::RunDescription Describe(const Experiment& experiment);

/// The two files of a run folder as text: trajectory.csv (every csv_every-th sample) and metrics.json.
struct RunFiles {
  std::string trajectory_csv;
  std::string metrics_json;
};
[[nodiscard]] RunFiles MakeRunFiles(const Experiment& experiment, const ExperimentResult& result, int csv_every);

/// Stages FOLDER/trajectory.csv (every csv_every-th sample) and FOLDER/metrics.json (FOLDER relative to the
/// target of `outputs`, empty for the target itself) in `outputs`; nothing is in place before outputs.Commit().

void AddRunOutputs(io::OutputSet& outputs, const std::filesystem::path& folder, const Experiment& experiment,
                   const ExperimentResult& result, int csv_every);

/// Writes DIR/trajectory.csv (every csv_every-th sample) and DIR/metrics.json as one transaction
/// (io::OutputSet): both or neither replace the previous ones; creates DIR.
void WriteRunOutputs(const std::filesystem::path& dir, const Experiment& experiment, const ExperimentResult& result,
                     int csv_every);

}  // namespace uuvsmc::app
