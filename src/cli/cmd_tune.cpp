// `uuvsmc tune [--tune controller|observer|both] [--objective bound|tracking] [--constraints certify|audit]
// [--scenario NAME] [--margin X] [--out FILE] [--max-iter N] [--max-time S] [--write-best] [--free-m] [--threads N]
// [--quiet] [--history]` (docs/tuning.md): Ipopt gain synthesis under Theorem 2's conditions (and the ESHSMO's under Theorem 1);
// the run's outcome is classified, the returned point re-checked (tracking constraints by simulation, verify), and
// the file written only when the run is accepted (or with --write-best, its header saying what it is).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "uuvsmc/app/certify_defaults.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/tune_history.hpp"
#include "uuvsmc/io/tune_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/observer_tune.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::cli {

namespace {

/// The gains file of `gains` with a controller section only (no observer section: `simulate --gains` keeps the
/// scenario's observer and `verify --gains` checks it in controller scope), written by io::GainsToYaml.
std::string ControllerOnlyYaml(const control::FstsmcGains& gains, const std::string& header) {
  io::GainsFile file;
  file.controller_type = "fstsmc";
  file.fstsmc = gains;
  file.controller_given = true;  // and observer_given false: no observer section
  const std::string text = header + io::GainsToYaml(file);
  // Round trip: what is written must parse back to exactly these gains, with no observer section.
  const io::GainsFile back = io::ParseGainsYaml(text);
  if (back.observer_given || back.fstsmc.m != gains.m || back.fstsmc.C != gains.C || back.fstsmc.K1 != gains.K1 ||
      back.fstsmc.K2 != gains.K2 || back.fstsmc.K3 != gains.K3 || back.fstsmc.K4 != gains.K4) {
    throw std::runtime_error("the gains YAML does not round-trip");
  }
  return text;
}

/// Writes the run's files as one transaction: the gains file (when `gains` is given) and, with --history, its history
/// document beside it (FILE.history.json, for every outcome; docs/tuning.md "History"). Without --history exactly the
/// one-file transaction of the gains file.
void WriteTuneFiles(const TuneArgs& args, const std::filesystem::path& out_path, const std::optional<std::string>& gains,
                    const io::TuneHistoryRun& run) {
  if (!args.history) {
    if (!gains) return;
    io::OutputSet outputs(out_path, io::OutputKind::kFile);
    outputs.Add({}, *gains);
    outputs.Commit();
    return;
  }
  const std::string history = io::TuneHistoryJson(run);
  const std::filesystem::path history_path(io::TuneHistoryPath(out_path.string()));
  if (!gains) {
    io::OutputSet outputs(history_path, io::OutputKind::kFile);
    outputs.Add({}, history);
    outputs.Commit();
    return;
  }
  // Both in the gains file's folder: each staged complete there, then renamed into place together.
  const std::filesystem::path dir = out_path.has_parent_path() ? out_path.parent_path() : std::filesystem::path(".");
  io::OutputSet outputs(dir, io::OutputKind::kDirectory);
  outputs.Add(out_path.filename(), *gains);
  outputs.Add(history_path.filename(), history);
  outputs.Commit();
}

// ---------------------------------------------------------------------------------------------------------------
// Observer gains (docs/tuning.md "Observer gains"): `--tune observer` (the ESHSMO's β₁…β₃ with the paper's
// controller gains) and `--tune both` (the controller solve first, then the observer with its C).

/// A gains file with both sections (FSTSMC and ESHSMO), round-tripped like ControllerOnlyYaml.
std::string ControllerAndObserverYaml(const control::FstsmcGains& gains, const observer::EshsmoGains& eshsmo,
                                      const std::string& header) {
  io::GainsFile file;
  file.controller_type = "fstsmc";
  file.fstsmc = gains;
  file.observer_type = "eshsmo";
  file.eshsmo = eshsmo;
  file.controller_given = true;
  file.observer_given = true;
  const std::string text = header + io::GainsToYaml(file);
  const io::GainsFile back = io::ParseGainsYaml(text);
  if (!back.observer_given || back.observer_type != "eshsmo" || back.eshsmo.beta1 != eshsmo.beta1 ||
      back.eshsmo.beta2 != eshsmo.beta2 || back.eshsmo.beta3 != eshsmo.beta3 || back.eshsmo.l1 != eshsmo.l1 ||
      back.eshsmo.l2 != eshsmo.l2 || back.fstsmc.C != gains.C || back.fstsmc.K4 != gains.K4 ||
      back.fstsmc.m != gains.m) {
    throw std::runtime_error("the gains YAML does not round-trip");
  }
  return text;
}

int RunObserverTune(const TuneArgs& args, const tune::TuneOptions& o, const io::ResolvedVehicle& vehicle,
                    bool tune_controller, const std::filesystem::path& out_path,
                    const tune::ProgressCallback& progress, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<tune::TuneResult> controller;
  control::FstsmcGains controller_gains = o.start;  // --tune observer: the paper's controller gains
  if (tune_controller) {
    out << io::TuneHeaderText(o);
    controller = tune::Tune(o, progress);
    out << io::TuneResultText(o, *controller);
    out << io::TuneOutcomeText(*controller);
    controller_gains = controller->gains;
  }
  tune::ObserverTuneOptions ob;
  ob.controller = controller_gains;
  ob.margin = o.margins.eigen;
  if (!args.max_iter.empty()) ob.max_iter = *o.max_iter;
  if (o.max_time) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ob.max_time = std::max(1e-3, *o.max_time - spent);  // what the controller solve left
  }
  // δ, e2_0 and the rest of certify mode's assumptions as `uuvsmc verify` derives them for this file.
  std::array<std::string, 10> provenance;
  ob.assumptions = app::DeriveCertifyDefaults(model::Vehicle(o.vehicle), vehicle.vehicle.name, o.scenario,
                                              controller_gains, &provenance);
  ob.assumptions.provenance.assign(provenance.begin(), provenance.end());
  ob.Validate();
  out << fmt::format("uuvsmc tune: observer ESHSMO under Theorem 1 (certify mode), objective sum of Y, scenario {}, "
                     "margin {}, controller gains {}\n",
                     o.scenario.name, o.margins.eigen, tune_controller ? "tuned above" : "the paper's");
  out << "vehicle: " << vehicle.vehicle.name << " (" << vehicle.source << "); scenario: " << o.scenario.name
      << "; certify assumptions derived from them:\n";
  for (const std::string& line : provenance) out << "  " << line << "\n";
  const tune::ObserverTuneResult r = tune::TuneObserver(ob, progress);
  out << io::TuneObserverResultText(r);
  const tune::TuneResult* c = controller ? &*controller : nullptr;
  const bool accepted = r.accepted() && (c == nullptr || c->accepted());
  io::TuneHistoryRun history{tune_controller ? &o : nullptr, o.scenario.name, "ipopt", c, &r, "", accepted};
  if (!accepted) {
    std::string written;
    std::optional<std::string> gains;
    if (args.write_best) {
      gains = ControllerAndObserverYaml(controller_gains, r.gains,
                                        io::TuneObserverFileHeader(r, c, "the best point of a run that is "
                                                                         "not accepted (--write-best)"));
      written = out_path.string();
      history.gains_file = written;
    }
    WriteTuneFiles(args, out_path, gains, history);
    err << io::TuneObserverNotAcceptedLine(r, c, written);
    return 1;
  }
  history.gains_file = out_path.string();
  WriteTuneFiles(args, out_path,
                 ControllerAndObserverYaml(controller_gains, r.gains,
                                           io::TuneObserverFileHeader(r, c, tune_controller
                                                                                ? "FSTSMC and ESHSMO gains (tuned "
                                                                                  "together)"
                                                                                : "ESHSMO gains tuned under Theorem 1 "
                                                                                  "with the paper's FSTSMC gains")),
                 history);
  out << io::TuneObserverWrittenLine(r, out_path.string());
  return 0;
}

/// The end of a controller tune (Ipopt's, robust or PSO): the outcome and every check printed; exit 0 and the gains
/// file only when the run is accepted (converged and every re-check holds), otherwise exit 1 and the best point only
/// with --write-best, its header saying what it is (docs/tuning.md "Outcomes").
int FinishControllerTune(const TuneArgs& args, const tune::TuneOptions& o, const tune::TuneResult& r,
                         const std::filesystem::path& out_path, std::ostream& out, std::ostream& err);

/// --fix KINDS (docs/tuning.md "Fixed gains"): every gain of each listed kind held at its start value (lower = upper
/// bound). @throws InputError naming --fix: an unknown or repeated kind, nothing left free, or --tune observer
/// (whose controller gains are not tuned).
void FixGainKinds(const TuneArgs& args, tune::TuneOptions* o) {
  const auto& kKinds = tune::kGainKindNames;
  const std::string allowed = "a comma-separated list of distinct gain kinds from C, K1, K2, K3, K4";
  if (args.target == "observer") throw InputError("--fix", args.fix, "only with --tune controller or both");
  std::array<bool, tune::kGainsPerDof> fixed{};
  std::size_t begin = 0;
  while (begin <= args.fix.size()) {
    const std::size_t end = std::min(args.fix.find(',', begin), args.fix.size());
    const std::string kind = args.fix.substr(begin, end - begin);
    const auto it = std::find_if(kKinds.begin(), kKinds.end(), [&](const char* k) { return kind == k; });
    if (it == kKinds.end() || fixed[static_cast<std::size_t>(it - kKinds.begin())]) {
      throw InputError("--fix", args.fix, allowed);
    }
    fixed[static_cast<std::size_t>(it - kKinds.begin())] = true;
    begin = end + 1;
  }
  if (std::all_of(fixed.begin(), fixed.end(), [](bool f) { return f; }) && !o->free_m) {
    throw InputError("--fix", args.fix, "at least one gain kind left free (or --free-m)");
  }
  for (int j = 0; j < tune::kGainsPerDof; ++j) {
    if (fixed[static_cast<std::size_t>(j)]) o->bounds.Fix(j, o->start);
  }
}

}  // namespace

ResolvedTune ResolveTuneOptions(const TuneArgs& args, const scenario::Scenario* scenario,
                                const io::ResolvedVehicle* vehicle) {
  // Observer gains (docs/tuning.md "Observer gains"): which gains are tuned.
  if (args.target != "controller" && args.target != "observer" && args.target != "both") {
    throw InputError("--tune", args.target, "one of controller, observer, both");
  }
  const bool tune_observer = args.target != "controller";
  const std::string scenario_name = !args.scenario.empty() ? args.scenario : tune_observer ? "paper-s2" : "paper-s1";
  ResolvedTune resolved;
  tune::TuneOptions& o = resolved.options;
  if (args.objective == "bound") {
    o.objective = tune::Objective::kBound;
  } else if (args.objective == "tracking") {
    o.objective = tune::Objective::kTracking;
  } else {
    throw InputError("--objective", args.objective, "one of bound, tracking");
  }
  if (args.constraints == "certify") {
    o.constraints = tune::ConstraintSet::kCertify;
  } else if (args.constraints == "audit") {
    o.constraints = tune::ConstraintSet::kAudit;
  } else {
    throw InputError("--constraints", args.constraints, "one of certify, audit");
  }
  if (scenario != nullptr) {
    o.scenario = *scenario;
  } else {
    const std::filesystem::path path(scenario_name);
    if (path.extension() == ".yaml" || path.extension() == ".yml") {
      o.scenario = io::LoadScenarioYaml(path, "--scenario");
    } else {
      try {
        o.scenario = scenario::FindBuiltinScenario(scenario_name);
      } catch (const InputError& e) {
        throw InputError("--scenario", scenario_name, e.allowed());  // the flag the user wrote
      }
    }
  }
  // The vehicle's constants of the bounds (L_k, M_D; docs/verification.md "Vehicle-derived assumptions") are the
  // constraints' and the final verify's assumptions, as `verify --vehicle` derives them.
  resolved.vehicle = vehicle != nullptr ? *vehicle : app::ResolveNominalVehicle(o.scenario, args.vehicle);
  o.vehicle = resolved.vehicle.vehicle.params;
  o.layout = resolved.vehicle.vehicle.layout;
  resolved.derived = verify::DeriveAssumptions(model::Vehicle(o.vehicle), o.scenario);
  o.verify.assumptions = resolved.derived.assumptions;
  if (!args.margin.empty()) {
    o.margins = tune::Margins::All(ParseDouble("--margin", args.margin, 1e-12, 0.5, "a margin in [1e-12, 0.5]"));
  }
  if (!args.max_iter.empty()) {
    o.max_iter = static_cast<int>(ParseUnsigned("--max-iter", args.max_iter, 0, 10000, "an integer in [0, 10000]"));
  }
  if (!args.threads.empty()) {
    o.threads = static_cast<int>(ParseUnsigned("--threads", args.threads, 1, 64, "an integer in [1, 64]"));
  }
  if (!args.gradient.empty()) o.gradient = tune::ParseGradientMethod(args.gradient);
  if (!args.hessian.empty()) o.hessian = tune::ParseHessianMethod(args.hessian);
  if (!args.smoothing.empty() || !args.smooth_clip.empty() || !args.smooth_tv.empty() ||
      !args.smooth_excess.empty()) {
    // Unset widths keep their defaults (docs/tuning.md "Smooth surrogate").
    tune::TrackingSmoothing sm = tune::kDefaultSmoothing;
    const auto width = [](const char* field, const std::string& text, double hi, double* v) {
      if (!text.empty()) *v = ParseDouble(field, text, 0.0, hi, "0 (exact) or a width in (0, " + FormatValue(hi) + "]");
    };
    width("--smoothing", args.smoothing, 1.0, &sm.epsilon);
    width("--smooth-clip", args.smooth_clip, 1000.0, &sm.clip_width);
    width("--smooth-tv", args.smooth_tv, 1000.0, &sm.tv_delta);
    width("--smooth-excess", args.smooth_excess, 1000.0, &sm.excess_width);
    // `--smoothing 0` alone is the exact loop (every width 0).
    if (sm.epsilon == 0.0 && args.smooth_clip.empty() && args.smooth_tv.empty() && args.smooth_excess.empty()) {
      sm = tune::TrackingSmoothing{};
    }
    o.smoothing = sm;
  }
  if (!args.ipopt_print_level.empty()) {
    o.ipopt_print_level = static_cast<int>(
        ParseUnsigned("--ipopt-print-level", args.ipopt_print_level, 0, 12, "an integer in [0, 12]"));
  }
  if (!args.thrust_fraction.empty()) {
    o.thrust_fraction = ParseDouble("--thrust-fraction", args.thrust_fraction, 1e-6, 1.0, "a fraction in [1e-6, 1]");
  }
  o.free_m = args.free_m;
  if (!args.fix.empty()) FixGainKinds(args, &o);
  // Honest outcomes: the wall-clock limit (docs/tuning.md "Outcomes").
  if (!args.max_time.empty()) {
    o.max_time = ParseDouble("--max-time", args.max_time, 1e-3, 1e6, "a number of seconds in [0.001, 1e6]");
  }
  CheckTuneVariantArgs(args);
  o.Validate();
  return resolved;
}

int RunTuneCommand(const TuneArgs& args, std::ostream& out, std::ostream& err) {
  const ResolvedTune resolved = ResolveTuneOptions(args);
  const tune::TuneOptions& o = resolved.options;
  const io::ResolvedVehicle& vehicle = resolved.vehicle;
  const verify::DerivedAssumptions& derived = resolved.derived;
  const bool tune_controller = args.target != "observer";
  const bool tune_observer = args.target != "controller";
  const std::filesystem::path out_path(args.out.empty() ? std::string("tuned_gains.yaml") : args.out);
  // Checked (probed in its directory) before the solve; a device node, FIFO or directory is refused, never replaced.
  io::CheckOutputTarget(out_path, io::OutputKind::kFile, "--out");
  if (args.history) {
    io::CheckOutputTarget(io::TuneHistoryPath(out_path.string()), io::OutputKind::kFile, "--history");
  }
  if (IsTuneVariant(args)) {  // robust tuning or the PSO baseline (cmd_tune_variants.cpp), judged as Ipopt's run
    const tune::TuneResult r =
        RunTuneVariant(args, o, io::TuneAssumptionsText(vehicle.vehicle.name, vehicle.source, o, derived.provenance),
                       out, err);
    return FinishControllerTune(args, o, r, out_path, out, err);
  }

  // One progress line per Ipopt iteration on stderr (the report stays on stdout).
  const tune::ProgressCallback progress = [&](const tune::IterationInfo& i) {
    if (args.quiet) return;
    err << io::TuneProgressLine(i);
    err.flush();
  };
  if (tune_observer) return RunObserverTune(args, o, vehicle, tune_controller, out_path, progress, out, err);

  out << io::TuneHeaderText(o);
  out << io::TuneAssumptionsText(vehicle.vehicle.name, vehicle.source, o, derived.provenance);
  const tune::TuneResult r = tune::Tune(o, progress);

  out << io::TuneResultText(o, r);
  return FinishControllerTune(args, o, r, out_path, out, err);
}

namespace {

int FinishControllerTune(const TuneArgs& args, const tune::TuneOptions& o, const tune::TuneResult& r,
                         const std::filesystem::path& out_path, std::ostream& out, std::ostream& err) {
  out << io::TuneOutcomeText(r);
  const std::string what = "FSTSMC gains satisfying Theorem 2's conditions (controller scope)";
  io::TuneHistoryRun history{&o, o.scenario.name,
                             args.method == "pso" ? "pso" : (args.robust.empty() ? "ipopt" : "robust"), &r, nullptr,
                             "", r.accepted()};
  // Accepted: converged and every re-checked constraint holds; only then the success line. Otherwise exit 1, and
  // the best point only on request, its header saying what it is.
  if (!r.accepted()) {
    std::string written;
    std::optional<std::string> gains;
    if (args.write_best) {
      gains = ControllerOnlyYaml(r.gains, io::TuneFileHeader(r, "the best point of a run that is not "
                                                                "accepted (--write-best)"));
      written = out_path.string();
      history.gains_file = written;
    }
    WriteTuneFiles(args, out_path, gains, history);
    err << io::TuneNotAcceptedLine(r, written);
    if (!r.verified) err << io::TuneVerifyFailureLine(r, written);
    return 1;
  }
  history.gains_file = out_path.string();
  WriteTuneFiles(args, out_path, ControllerOnlyYaml(r.gains, io::TuneFileHeader(r, what)), history);
  out << io::TuneWrittenLine(r, out_path.string());
  return 0;
}

}  // namespace

}  // namespace uuvsmc::cli
