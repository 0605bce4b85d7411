// The uuvsmc subcommands other than verify (which is declared in commands.hpp).
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::cli {

/// Raw option text of `uuvsmc simulate`; every value is validated in RunSimulateCommand.
struct SimulateArgs {
  std::string scenario;
  std::string controller;  // empty: the scenario's default
  std::string observer;
  std::string gains;
  std::string integrator{"cvode"};
  std::string attitude;  // empty: euler (the default)
  std::string rtol;
  std::string atol;
  std::string dt;
  std::string t_end;
  std::string seed;
  std::string observer_substeps;
  std::string csv_every;
  std::string out;
  bool log_sliding{false};  // --log-sliding: trajectory.csv gets the controller's sliding variable s_1…s_6
  std::string vehicle;        // empty: the scenario's, else paper
  std::string plant_vehicle;  // empty: the scenario's, else the nominal vehicle
};

[[nodiscard]] const char* VersionString();

/// The experiment `uuvsmc simulate` runs for `args` (the scenario, names, options and vehicles resolved and
/// validated; nothing run). @throws InputError naming the option or file field, as the command reports it.
[[nodiscard]] app::Experiment BuildExperiment(const SimulateArgs& args);
/// The same with the scenario already resolved (args.scenario unused) and, when `gains` holds a set, the gains
/// (args.gains unused; else args.gains is read as the command does): what the Python module calls for a Scenario
/// or Gains object, so that it builds exactly the CLI's experiment.
[[nodiscard]] app::Experiment BuildExperiment(const SimulateArgs& args, scenario::Scenario scenario,
                                              std::optional<registry::GainSet> gains);
int RunSimulateCommand(const SimulateArgs& args, std::ostream& out, std::ostream& err);
int RunScenariosCommand(std::ostream& out);
/// `uuvsmc vehicles`: the built-in vehicles, one line each (name, thrusters, mass, description).
int RunVehiclesCommand(std::ostream& out);
/// `uuvsmc reproduce [--out DIR] [--quick] [--no-report]`: progress per run on `err`; DIR/report.html unless
/// no_report (docs/report.md).
int RunReproduceCommand(const std::string& out_dir, bool quick, bool no_report, std::ostream& out, std::ostream& err);

/// Raw option text of `uuvsmc report` (docs/report.md).
struct ReportArgs {
  std::string path;     ///< a simulate, reproduce or campaign folder, or a verify --json file
  std::string out;      ///< empty: PATH/report.html (a folder) or PATH with .html (a file)
  std::string figures;  ///< empty: none; else every figure as DIR/ID.svg and DIR/ID.png
};

/// `uuvsmc report PATH [--out FILE.html] [--figures DIR]`: one self-contained HTML page, written atomically.
/// @throws InputError (exit 2) for a PATH that is no known output, a truncated or damaged file in it, an --out
///         of the wrong kind or in a missing directory, --figures without Chromium; IoError (exit 4) when a file
///         cannot be read or written.
int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli
