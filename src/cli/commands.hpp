// Entry points of `uuvsmc verify` and `uuvsmc tune` (the other subcommands are declared in app.hpp), called by
// main.cpp.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::cli {

/// Raw option text of `uuvsmc verify`; every value is validated in RunVerifyCommand.
struct VerifyArgs {
  std::string gains;                 // empty: the paper's gains
  std::string vehicle;               // empty: the scenario's, else paper
  std::string scenario{"paper-s2"};  // built-in name or YAML file
  bool json{false};
  std::string mode;         // empty: certify
  std::string assume;       // --assume FILE (certify mode)
  std::string certificate;  // --certificate FILE.json (certify mode)
};

/// `uuvsmc verify [--mode certify|audit] [--gains FILE] [--vehicle V] [--scenario S] [--assume FILE]
/// [--certificate FILE.json] [--json]`.
///
/// audit (docs/verification.md): every hypothesis of the paper's proofs for the gains, as a table or, with json,
///   { "all_hold": bool, "scope": "full" | "controller", "checks": [ … ], "bounds": [ … ], … };
/// exit 0 when every required check in scope holds, 1 otherwise. L_k and M_D come from
/// verify::DeriveAssumptions(vehicle, scenario), printed with their provenance.
///
/// certify (the default; docs/certify.md): Theorem 1 (with an observer) and Theorem 2, each proven / refuted /
/// inconclusive with its conditions, bounds and inverse margins (io/certify_report.hpp); the assumptions from
/// --assume > the gains file's `assumptions:` > the scenario file's > derived from the vehicle and scenario, each
/// printed with its provenance; exit 0 proven, 1 refuted, 3 inconclusive. `--certificate FILE.json` writes every
/// proven condition's certificate atomically (checked before any work: a missing directory is bad input).
///
/// A gains file with no observer section, or observer `none`, describes a loop with measured state: Theorem 2
/// only (audit: controller scope).
/// @throws InputError (exit code 2) for a bad mode, an unreadable or invalid gains or assumptions file, a
///         controller that is not fstsmc or an observer that is neither eshsmo nor none, --assume or
///         --certificate in audit mode, an output target of the wrong kind; IoError (exit code 4) when the
///         certificate cannot be written.
int RunVerifyCommand(const VerifyArgs& args, std::ostream& out, std::ostream& err);

/// The certify mode of RunVerifyCommand (cmd_certify.cpp), after the mode is checked.
int RunCertifyMode(const VerifyArgs& args, std::ostream& out);

/// Raw option text of `uuvsmc tune`; every value is validated in RunTuneCommand.
struct TuneArgs {
  std::string objective{"tracking"};
  std::string constraints{"certify"};  // certify (Theorem 2 of certify mode) | audit (the paper's split)
  std::string scenario;  // empty: paper-s1 (--tune controller), paper-s2 (observer, both)
  std::string margin;    // empty: 1e-3
  std::string out;       // empty: tuned_gains.yaml
  std::string max_iter;  // empty: the library default
  std::string threads;   // empty: 2
  std::string gradient;  // empty: exact where the scenario allows it, else forward
  std::string ipopt_print_level;  // empty: 0
  std::string thrust_fraction;    // empty: the paper gains' smooth saturated fraction
  // The smooth surrogate (docs/tuning.md "Smooth surrogate"). Empty: the defaults (observer-free scenarios).
  std::string hessian;        // --hessian differences|gauss-newton|lbfgs (empty: TuneOptions::EffectiveHessian)
  std::string smoothing;      // --smoothing EPS (relative ε of ⌈s⌋^a; 0 with every width unset: the exact loop)
  std::string smooth_clip;    // --smooth-clip W (N)
  std::string smooth_tv;      // --smooth-tv D (N)
  std::string smooth_excess;  // --smooth-excess W (N)
  std::string vehicle;  // empty: the scenario's, else paper
  bool free_m{false};
  std::string fix;  // --fix KINDS: comma-separated gain kinds (C, K1..K4) held at the start; empty: none
  bool quiet{false};
  // Honest outcomes (docs/tuning.md "Outcomes"): a wall-clock limit, and writing the best point of a run that is
  // not accepted.
  std::string max_time;  // empty: no limit
  bool write_best{false};
  // The history document beside the gains file, FILE.history.json, for every outcome (docs/tuning.md "History").
  bool history{false};
  // Observer gains (docs/tuning.md "Observer gains"): which gains to tune.
  std::string target{"controller"};  // controller | observer | both
  // Robust tuning and the PSO baseline (cmd_tune_variants.cpp; docs/tuning.md "Robust objectives", "Global
  // baseline"). Empty: not given.
  std::string robust;          // --robust CAMPAIGN.yaml
  std::string robust_samples;  // --robust-samples N (default 8)
  std::string robust_holdout;  // --robust-holdout M (default 0)
  std::string risk;            // --risk mean|worst|cvar:ALPHA (default worst)
  std::string method;          // --method ipopt|pso (default ipopt)
  std::string evaluations;     // --evaluations N (pso; default 2000)
  std::string seed;            // --seed S (pso; default 1)
};

/// The options of a tune resolved from `args`: the TuneOptions, the vehicle and the assumptions derived from it.
struct ResolvedTune {
  tune::TuneOptions options;
  io::ResolvedVehicle vehicle;
  verify::DerivedAssumptions derived;
};

/// Every option of `args` validated and resolved as `uuvsmc tune` does (Python's tune() calls it too, so both accept
/// and refuse the same values with the same messages). `scenario` / `vehicle`, when given, replace args.scenario /
/// args.vehicle (objects a caller already holds). Ends with CheckTuneVariantArgs and TuneOptions::Validate.
/// @throws InputError for bad options.
[[nodiscard]] ResolvedTune ResolveTuneOptions(const TuneArgs& args, const scenario::Scenario* scenario = nullptr,
                                              const io::ResolvedVehicle* vehicle = nullptr);

/// `uuvsmc tune` (docs/tuning.md): a report on `out`, per-iteration progress on `err` (unless quiet); writes the
/// gains YAML only when the run is accepted (Ipopt converged and every re-checked constraint and the final verify
/// hold), or with write_best, then with a header saying what it is. @returns 0 accepted and written, 1 not accepted
/// (the outcome and the failed checks on `err`; nothing written without write_best).
/// @throws InputError for bad options (exit code 2, nothing written); IoError when the file cannot be written
///         (exit code 4).
int RunTuneCommand(const TuneArgs& args, std::ostream& out, std::ostream& err);

/// Checks the options of robust tuning and the PSO baseline (each only with its mode). @throws InputError.
void CheckTuneVariantArgs(const TuneArgs& args);
/// Whether `args` ask for robust tuning or the PSO baseline instead of the nominal Ipopt solve.
[[nodiscard]] bool IsTuneVariant(const TuneArgs& args);
/// Runs robust tuning (--robust) or the PSO baseline (--method pso) with the options RunTuneCommand resolved,
/// prints its report (progress on `err`) and returns the result with its outcome and checks, which RunTuneCommand
/// judges as it judges Ipopt's nominal run. @throws InputError for bad options.
[[nodiscard]] tune::TuneResult RunTuneVariant(const TuneArgs& args, tune::TuneOptions options,
                                              const std::string& vehicle_line, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli
