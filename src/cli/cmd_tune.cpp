// `uuvsmc tune [--objective bound|tracking] [--constraints certify|audit] [--scenario NAME] [--margin X] [--out FILE] [--max-iter N] [--free-m]
// [--threads N] [--quiet]` (docs/tuning.md): Ipopt gain synthesis under Theorem 2's conditions; the returned point
// is re-checked by verify (certify mode's Theorem 2 proven; audit mode in controller scope with --constraints audit)
// and written only if it passes.
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/tune_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::cli {

namespace {

/// The gains file of `gains` with a controller section only (no observer section: `simulate --gains` keeps the
/// scenario's observer and `verify --gains` checks it in controller scope), written by io::GainsToYaml.
std::string ControllerOnlyYaml(const control::FstsmcGains& gains) {
  io::GainsFile file;
  file.controller_type = "fstsmc";
  file.fstsmc = gains;
  file.controller_given = true;  // and observer_given false: no observer section
  const std::string text =
      "# uuvsmc tune: FSTSMC gains satisfying Theorem 2's conditions (controller scope)\n" + io::GainsToYaml(file);
  // Round trip: what is written must parse back to exactly these gains, with no observer section.
  const io::GainsFile back = io::ParseGainsYaml(text);
  if (back.observer_given || back.fstsmc.m != gains.m || back.fstsmc.C != gains.C || back.fstsmc.K1 != gains.K1 ||
      back.fstsmc.K2 != gains.K2 || back.fstsmc.K3 != gains.K3 || back.fstsmc.K4 != gains.K4) {
    throw std::runtime_error("the gains YAML does not round-trip");
  }
  return text;
}

}  // namespace

int RunTuneCommand(const TuneArgs& args, std::ostream& out, std::ostream& err) {
  tune::TuneOptions o;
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
  {
    const std::filesystem::path path(args.scenario);
    if (path.extension() == ".yaml" || path.extension() == ".yml") {
      o.scenario = io::LoadScenarioYaml(path, "--scenario");
    } else {
      try {
        o.scenario = scenario::FindBuiltinScenario(args.scenario);
      } catch (const InputError& e) {
        throw InputError("--scenario", args.scenario, e.allowed());  // the flag the user wrote
      }
    }
  }
  // The vehicle's constants of the bounds (L_k, M_D; docs/verification.md "Vehicle-derived assumptions") are the
  // constraints' and the final verify's assumptions, as `verify --vehicle` derives them.
  const io::ResolvedVehicle vehicle = app::ResolveNominalVehicle(o.scenario, args.vehicle);
  o.vehicle = vehicle.vehicle.params;
  o.layout = vehicle.vehicle.layout;
  const verify::DerivedAssumptions derived = verify::DeriveAssumptions(model::Vehicle(o.vehicle), o.scenario);
  o.verify.assumptions = derived.assumptions;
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
  if (!args.ipopt_print_level.empty()) {
    o.ipopt_print_level = static_cast<int>(
        ParseUnsigned("--ipopt-print-level", args.ipopt_print_level, 0, 12, "an integer in [0, 12]"));
  }
  if (!args.thrust_fraction.empty()) {
    o.thrust_fraction = ParseDouble("--thrust-fraction", args.thrust_fraction, 1e-6, 1.0, "a fraction in [1e-6, 1]");
  }
  o.free_m = args.free_m;
  const std::filesystem::path out_path(args.out.empty() ? std::string("tuned_gains.yaml") : args.out);
  o.Validate();
  // Checked (probed in its directory) before the solve; a device node, FIFO or directory is refused, never replaced.
  io::CheckOutputTarget(out_path, io::OutputKind::kFile, "--out");

  out << io::TuneHeaderText(o);
  out << io::TuneAssumptionsText(vehicle.vehicle.name, vehicle.source, o, derived.provenance);
  const tune::ProgressCallback progress = [&](const tune::IterationInfo& i) {
    if (args.quiet) return;
    out << io::TuneProgressLine(i);
    out.flush();
  };
  const tune::TuneResult r = tune::Tune(o, progress);

  out << io::TuneResultText(o, r);
  if (!r.verified) {
    err << io::TuneVerifyFailureLine(r);
    return 1;
  }
  io::OutputSet outputs(out_path, io::OutputKind::kFile);
  outputs.Add({}, ControllerOnlyYaml(r.gains));
  outputs.Commit();
  out << io::TuneWrittenLine(r, out_path.string());
  return 0;
}

}  // namespace uuvsmc::cli
