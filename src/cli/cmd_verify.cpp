// `uuvsmc verify [--mode certify|audit] [--gains FILE] [--vehicle NAME|FILE] [--scenario NAME|FILE] [--assume FILE]
// [--certificate FILE.json] [--json]` (docs/certify.md, docs/verification.md). A gains file with no observer
// section, or with observer `none`, describes a loop with measured state: only Theorem 2 is evaluated (audit:
// controller scope). audit derives L_k and M_D from the vehicle and the scenario (verify::DeriveAssumptions);
// certify derives every assumption it has no source for, and says where each came from.
#include <ostream>
#include <string>

#include "commands.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/io/verify_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/verify/assumptions.hpp"
#include "uuvsmc/verify/verify.hpp"
#include "verify_inputs.hpp"

namespace uuvsmc::cli {

namespace {

using verify_inputs::GainsInput;
using verify_inputs::LoadGains;
using verify_inputs::LoadScenarioArgument;

int RunAudit(const VerifyArgs& args, std::ostream& out) {
  const GainsInput g = LoadGains(args.gains);
  verify::VerifyOptions options;
  if (g.measured_state) options.scope = verify::VerifyScope::kController;
  // The vehicle by the rule of `simulate`/`tune` (--vehicle, else the scenario's, else paper); L_k and M_D from it
  // and the scenario, for every vehicle the paper's included (docs/verification.md "Vehicle-derived assumptions").
  const scenario::Scenario scenario = LoadScenarioArgument(args.scenario);
  const io::ResolvedVehicle vehicle = app::ResolveNominalVehicle(scenario, args.vehicle);
  const verify::DerivedAssumptions derived =
      verify::DeriveAssumptions(model::Vehicle(vehicle.vehicle.params), scenario);
  options.assumptions = derived.assumptions;
  const io::VerifyContext context{vehicle.vehicle.name, vehicle.source, scenario.name, derived.provenance};
  const std::string source = g.source + "; vehicle " + vehicle.vehicle.name + " (" + vehicle.source + ")";
  const verify::VerifyReport report = verify::RunVerification(g.controller, g.observer, options);
  out << (args.json ? io::VerifyReportJson(report, options, args.gains, context)
                    : io::VerifyReportText(report, options, source, context));
  return report.all_hold ? 0 : 1;
}

}  // namespace

int RunVerifyCommand(const VerifyArgs& args, std::ostream& out, std::ostream& err) {
  (void)err;
  const std::string mode = args.mode.empty() ? std::string("certify") : args.mode;
  if (mode == "audit") {
    if (!args.assume.empty()) {
      throw InputError("--assume", args.assume, "certify mode only (audit uses the paper's constants; drop --mode audit)");
    }
    if (!args.certificate.empty()) {
      throw InputError("--certificate", args.certificate, "certify mode only (drop --mode audit)");
    }
    return RunAudit(args, out);
  }
  if (mode != "certify") throw InputError("--mode", mode, "certify (default) | audit");
  return RunCertifyMode(args, out);
}

}  // namespace uuvsmc::cli
