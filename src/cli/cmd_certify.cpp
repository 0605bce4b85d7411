// `uuvsmc verify --mode certify` (the default; docs/certify.md): the assumptions from their sources with provenance,
// verify::RunCertify, the report and the certificate file.
#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>

#include "commands.hpp"
#include "uuvsmc/app/certify_defaults.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/io/assumptions_yaml.hpp"
#include "uuvsmc/io/certify_report.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/verify/assumptions.hpp"
#include "uuvsmc/verify/certify_run.hpp"
#include "verify_inputs.hpp"

namespace uuvsmc::cli {

namespace {

using verify_inputs::GainsInput;
using verify_inputs::IsYamlFile;
using verify_inputs::LoadGains;
using verify_inputs::LoadScenarioArgument;

}  // namespace

int RunCertifyMode(const VerifyArgs& args, std::ostream& out) {
  const GainsInput g = LoadGains(args.gains);
  const scenario::Scenario scenario = LoadScenarioArgument(args.scenario);
  const io::ResolvedVehicle vehicle = app::ResolveNominalVehicle(scenario, args.vehicle);
  std::array<std::string, 10> provenance;
  verify::CertifyAssumptions a =
      app::DeriveCertifyDefaults(model::Vehicle(vehicle.vehicle.params), vehicle.vehicle.name, scenario, g.controller,
                                 &provenance);
  // Precedence: --assume > gains file > scenario file > derived (applied from the lowest up).
  if (IsYamlFile(args.scenario)) {
    if (const auto section = io::LoadAssumptionsSection(args.scenario, "--scenario")) {
      io::ApplyAssumptions(*section, "the assumptions: section of scenario file " + args.scenario, &a, &provenance);
    }
  }
  if (!args.gains.empty()) {
    if (const auto section = io::LoadAssumptionsSection(args.gains, "--gains")) {
      io::ApplyAssumptions(*section, "the assumptions: section of gains file " + args.gains, &a, &provenance);
    }
  }
  if (!args.assume.empty()) {
    io::ApplyAssumptions(io::LoadAssumptionsYaml(args.assume, "--assume"), "--assume " + args.assume, &a, &provenance);
  }
  a.provenance.assign(provenance.begin(), provenance.end());
  // The certificate's target is checked before any work (a missing directory or a directory in its place is bad
  // input; nothing is written then).
  if (!args.certificate.empty()) {
    io::CheckOutputTarget(args.certificate, io::OutputKind::kFile, "--certificate");
  }
  verify::CertifyOptions options;
  options.theorem2.sample_dt = scenario.dt;
  const std::optional<observer::EshsmoGains> observer =
      g.measured_state ? std::nullopt : std::optional<observer::EshsmoGains>(g.observer);
  const verify::CertifyRun run = verify::RunCertify(g.controller, observer, a, options);
  const io::CertifyContext context{args.gains.empty() ? std::string("paper") : args.gains, vehicle.vehicle.name,
                                   vehicle.source, scenario.name};
  if (!args.certificate.empty()) {
    io::OutputSet outputs(args.certificate, io::OutputKind::kFile);
    outputs.Add({}, io::CertificateJson(run.theorems, g.controller, observer, run.assumptions, context));
    outputs.Commit();
  }
  out << (args.json ? io::CertifyReportJson(run.theorems, run.assumptions, context)
                    : io::CertifyReportText(run.theorems, run.assumptions, context));
  if (!args.certificate.empty() && !args.json) out << "certificate written to " << args.certificate << "\n";
  return verify::ExitCode(run.verdict);
}

}  // namespace uuvsmc::cli
