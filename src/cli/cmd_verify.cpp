// `uuvsmc verify [--gains FILE] [--json]` (docs/verification.md). A gains file with no observer section, or with
// observer `none`, describes a loop with measured state: only Theorem 2 (controller scope) is evaluated.
#include <ostream>
#include <string>

#include "commands.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/io/verify_report.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::cli {

int RunVerifyCommand(const std::string& gains_path_or_empty, const std::string& vehicle_or_empty, bool json,
                     std::ostream& out, std::ostream& err) {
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
  if (!vehicle_or_empty.empty()) {
    // The vehicle is resolved (and validated) here; the checks' vehicle-derived assumptions are verify's.
    const io::ResolvedVehicle vehicle = io::ResolveVehicle(vehicle_or_empty, "--vehicle");
    source += "; vehicle " + vehicle.vehicle.name + " (" + vehicle.source + ")";
  }
  const verify::VerifyReport report = verify::RunVerification(controller, observer, options);
  out << (json ? io::VerifyReportJson(report, options, gains_path_or_empty)
               : io::VerifyReportText(report, options, source));
  (void)err;
  return report.all_hold ? 0 : 1;
}

}  // namespace uuvsmc::cli
