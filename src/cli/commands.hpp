// Entry points of `uuvsmc verify` and `uuvsmc tune` (the other subcommands are declared in app.hpp), called by
// main.cpp.
#pragma once

#include <ostream>
#include <string>

namespace uuvsmc::cli {

/// `uuvsmc verify [--gains FILE] [--vehicle V] [--scenario S] [--json]`: every hypothesis of the paper's proofs for the gains in FILE (the
/// paper's gains when gains_path_or_empty is empty), as a table or, with json, as
///   { "all_hold": bool, "scope": "full" | "controller", "checks": [ { "id", "dof", "equation", "required", "holds", "value", "margin",
///     "certified", "certificate", "note" } ], "bounds": [ … ], … }
/// on `out`. A file with no observer section or observer `none` is checked in controller scope (Theorem 2 only).
/// @returns 0 when every required check in scope holds, 1 otherwise.
/// @throws InputError for an unreadable or invalid gains file, or one whose controller is not fstsmc or whose
///         observer is neither eshsmo nor none (the CLI maps it to exit code 2).
/// `vehicle_or_empty`: `--vehicle NAME|FILE` (empty: the scenario's vehicle, else paper), resolved (an unknown name
/// or a bad file is InputError); `scenario_name_or_file`: `--scenario` (default paper-s2). L_k and M_D come from
/// verify::DeriveAssumptions(vehicle, scenario); the report names the vehicle, its source and the scenario and
/// prints every constant with its provenance line.
int RunVerifyCommand(const std::string& gains_path_or_empty, const std::string& vehicle_or_empty,
                     const std::string& scenario_name_or_file, bool json, std::ostream& out, std::ostream& err);

/// Raw option text of `uuvsmc tune`; every value is validated in RunTuneCommand.
struct TuneArgs {
  std::string objective{"tracking"};
  std::string scenario{"paper-s1"};
  std::string margin;    // empty: 1e-3
  std::string out;       // empty: tuned_gains.yaml
  std::string max_iter;  // empty: the library default
  std::string threads;   // empty: 2
  std::string ipopt_print_level;  // empty: 0
  std::string thrust_fraction;    // empty: the paper gains' smooth saturated fraction
  std::string vehicle;  // empty: the scenario's, else paper
  bool free_m{false};
  bool quiet{false};
};

/// `uuvsmc tune` (docs/tuning.md): progress and a report on `out`; writes the controller-only gains YAML only
/// when the returned point passes verify in controller scope. @returns 0 written, 1 the point fails verify
/// (the failing checks and margins on `err`, nothing written).
/// @throws InputError for bad options (exit code 2, nothing written); IoError when the file cannot be written
///         (exit code 4).
int RunTuneCommand(const TuneArgs& args, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli
