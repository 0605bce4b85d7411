/// @file
/// One experiment by name: a scenario, a controller and an observer chosen by their CLI names, gains, and
/// simulator options → the run and its metrics. This is what `uuvsmc simulate` and `uuvsmc reproduce` call, and
/// what the verification suite re-runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uuvsmc/io/output.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/registry/gain_set.hpp"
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
  /// @throws InputError for an unknown controller/observer name or invalid scenario, gains or options.
  void Validate() const;
};

struct ExperimentResult {
  sim::RunResult run;
  metrics::RunMetrics metrics;
};

/// Runs the experiment with the paper's vehicle and thruster layout (registry::Vehicles() entry "paper"), through
/// the registry's closed-loop dispatch (registry::RunClosedLoop).
/// @throws InputError from Validate(); numerical failures are reported in run.status, never thrown.
[[nodiscard]] ExperimentResult RunExperiment(const Experiment& experiment);

/// The same run without a log: the metrics are computed online (metrics::OnlineMetricsSink, bit for bit those of
/// RunExperiment), so memory does not grow with the horizon; run.log is empty.
/// @throws InputError from Validate(); numerical failures are reported in run.status, never thrown.
[[nodiscard]] ExperimentResult RunExperimentOnline(const Experiment& experiment);

/// The online run with trajectory.csv streamed to DIR as it is computed (sim::StreamingCsvLog, every csv_every-th
/// sample; byte-identical to WriteRunOutputs' file): memory does not grow with the horizon. The CSV goes to a
/// temporary name in DIR; after a completed run metrics.json is written atomically, then the CSV renamed into
/// place. A failed run writes nothing (the temporary is removed); DIR must exist. `log_sliding` adds the columns
/// s_1…s_6 of the controller's sliding variable (docs/outputs.md; NaN for PID); off, the file is as before.
/// @throws InputError from Validate(); IoError naming DIR/trajectory.csv or DIR/metrics.json when a write fails.
[[nodiscard]] ExperimentResult RunExperimentToDirectory(const Experiment& experiment,
                                                        const std::filesystem::path& dir, int csv_every,
                                                        bool log_sliding = false);

/// The paper readings an experiment relies on, one line each (printed in every report).
[[nodiscard]] std::string ReadingsSummary(const Experiment& experiment);

/// What a report records of the experiment: identity, integrator settings, gains (YAML) and readings.
[[nodiscard]] io::RunDescription Describe(const Experiment& experiment);

/// Stages FOLDER/trajectory.csv (every csv_every-th sample) and FOLDER/metrics.json (FOLDER relative to the
/// target of `outputs`, empty for the target itself) in `outputs`; nothing is in place before outputs.Commit().
void AddRunOutputs(io::OutputSet& outputs, const std::filesystem::path& folder, const Experiment& experiment,
                   const ExperimentResult& result, int csv_every);

/// Writes DIR/trajectory.csv (every csv_every-th sample) and DIR/metrics.json as one transaction
/// (io::OutputSet): both or neither replace the previous ones; creates DIR.
void WriteRunOutputs(const std::filesystem::path& dir, const Experiment& experiment, const ExperimentResult& result,
                     int csv_every);

}  // namespace uuvsmc::app
