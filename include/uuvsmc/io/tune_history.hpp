/// @file
/// The history document of `uuvsmc tune --history` (docs/tuning.md "History"; drawn by `uuvsmc report`,
/// docs/report.md "What the page shows"): one JSON file beside the gains file (`FILE.history.json` for `--out FILE`)
/// with every Ipopt iteration of each solve (the fields of the progress line, tune::IterationInfo), the outcome and
/// every check of the returned point, the start, returned and paper gains, and the tracking terms.
#pragma once

#include <string>

#include "uuvsmc/tune/observer_tune.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::io {

/// The value of the document's "kind" member (how `uuvsmc report` recognises the file).
inline constexpr const char* kTuneHistoryKind = "uuvsmc tune history";

/// The history file of a gains file: PATH + ".history.json".
[[nodiscard]] std::string TuneHistoryPath(const std::string& gains_path);

/// What one `uuvsmc tune` run did, for TuneHistoryJson.
struct TuneHistoryRun {
  const tune::TuneOptions* options{nullptr};  ///< the controller solve's options (objective, constraints); nullptr: none
  std::string scenario;                       ///< the scenario tuned on
  std::string method{"ipopt"};                       ///< ipopt, robust or pso
  const tune::TuneResult* controller{nullptr};             ///< the controller solve (nullptr for --tune observer)
  const tune::ObserverTuneResult* observer{nullptr};       ///< the observer solve (--tune observer|both)
  std::string gains_file;                                  ///< the gains file written beside it ("" if none)
  bool accepted{false};                                    ///< the run's verdict (exit code 0)
};

/// The history document (JSON text, 2-space indent, final newline):
/// {"kind", "version": 1, "build", "method", "objective", "constraints", "scenario", "accepted", "gains_file",
///  "controller": {"outcome", "outcome_reason", "ipopt_status", "accepted", "iterations", "projection_iterations",
///    "evaluations", "wall_time_s", "objective_start", "objective_final", "checks": [{"holds", "text"}],
///    "history": [{"phase" (projection | solve), "iteration", "objective", "constraint_violation",
///      "dual_infeasibility", "step", "elapsed_s", "evaluations"}],
///    "gains": {"start", "returned", "paper": {"m", "C", "K1", "K2", "K3", "K4"}},
///    "tracking": {"paper", "start", "returned": {"rmse", "itse", "total_variation", "smooth_saturation",
///      "saturation_fraction"}} (tracking objective only)},
///  "observer": {the same outcome, checks and history members, "gains": {"start", "returned", "paper": {"beta1",
///    "beta2", "beta3", "l1", "l2"}}, "y_start", "y_final"}}
/// with "controller" or "observer" absent when that solve did not run. Non-finite numbers are null.
[[nodiscard]] std::string TuneHistoryJson(const TuneHistoryRun& run);

}  // namespace uuvsmc::io
