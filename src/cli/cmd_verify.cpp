// `uuvsmc verify [--gains FILE] [--vehicle NAME|FILE] [--scenario NAME|FILE] [--json]` (docs/verification.md). A
// gains file with no observer section, or with observer `none`, describes a loop with measured state: only
// Theorem 2 (controller scope) is evaluated. L_k and M_D are derived from the vehicle and the scenario
// (verify::DeriveAssumptions) and the report says so.
#include <filesystem>
#include <ostream>
#include <string>

#include "commands.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/io/verify_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/assumptions.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::cli {

namespace {

/// `--scenario NAME|FILE`: a .yaml/.yml file, else a built-in scenario (an unknown name names the flag).
scenario::Scenario LoadScenarioArgument(const std::string& name_or_file) {
  const std::filesystem::path path(name_or_file);
  if (path.extension() == ".yaml" || path.extension() == ".yml") return io::LoadScenarioYaml(path, "--scenario");
  try {
    return scenario::FindBuiltinScenario(name_or_file);
  } catch (const InputError& e) {
    throw InputError("--scenario", name_or_file, e.allowed());  // the flag the user wrote
  }
}

}  // namespace

int RunVerifyCommand(const std::string& gains_path_or_empty, const std::string& vehicle_or_empty,
                     const std::string& scenario_name_or_file, bool json, std::ostream& out, std::ostream& err) {
  control::FstsmcGains controller;
  observer::EshsmoGains observer;
  std::string source = "the paper's gains (Sec. 5.2–5.3; docs/equations.md §5.2, §6.1)";
  verify::VerifyOptions options;
  if (!gains_path_or_empty.empty()) {
    const io::GainsFile file = io::LoadGainsYaml(gains_path_or_empty, "--gains");
    if (file.controller_type != "fstsmc") {
      throw InputError("controller.type", file.controller_type, "verify checks the FSTSMC proof: fstsmc");
    }
    const bool measured_state = !file.observer_given || file.observer_type == "none";
    if (!measured_state && file.observer_type != "eshsmo") {
      throw InputError("observer.type", file.observer_type,
                       "verify checks the ESHSMO proof: eshsmo (or none / no observer section: Theorem 2 only)");
    }
    controller = file.fstsmc;
    observer = file.eshsmo;
    if (measured_state) options.scope = verify::VerifyScope::kController;
    source = "gains from " + gains_path_or_empty;
  }
  // The vehicle by the rule of `simulate`/`tune` (--vehicle, else the scenario's, else paper); L_k and M_D from it
  // and the scenario, for every vehicle the paper's included (docs/verification.md "Vehicle-derived assumptions").
  const scenario::Scenario scenario = LoadScenarioArgument(scenario_name_or_file);
  const io::ResolvedVehicle vehicle = app::ResolveNominalVehicle(scenario, vehicle_or_empty);
  const verify::DerivedAssumptions derived =
      verify::DeriveAssumptions(model::Vehicle(vehicle.vehicle.params), scenario);
  options.assumptions = derived.assumptions;
  const io::VerifyContext context{vehicle.vehicle.name, vehicle.source, scenario.name, derived.provenance};
  source += "; vehicle " + vehicle.vehicle.name + " (" + vehicle.source + ")";
  const verify::VerifyReport report = verify::RunVerification(controller, observer, options);
  out << (json ? io::VerifyReportJson(report, options, gains_path_or_empty, context)
               : io::VerifyReportText(report, options, source, context));
  (void)err;
  return report.all_hold ? 0 : 1;
}

}  // namespace uuvsmc::cli
