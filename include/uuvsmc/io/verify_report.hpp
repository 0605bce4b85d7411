/// @file
/// The reports of `uuvsmc verify`: the JSON document of docs/verification.md ("JSON") and the text table. Both
/// only format a verify::VerifyReport; every verdict in them (all_hold, theorem1_hold, theorem2_hold, the failing
/// required checks) is the library's (verify/verify.hpp, verify/check.hpp).
#pragma once

#include <string>
#include <vector>

#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::io {

/// Where the vehicle-dependent assumptions of a report came from (verify::DeriveAssumptions): the vehicle's name
/// and source ("built-in" or its file), the scenario, and one provenance line per constant of BoundAssumptions.
/// An empty `vehicle` (the default) prints nothing of it.
struct VerifyContext {
  std::string vehicle;
  std::string vehicle_source;
  std::string scenario;
  std::vector<std::string> provenance;
};

/// `verify --json`: { "all_hold", "scope", "theorem1_hold" (null in controller scope), "theorem2_hold", "gains",
/// "checks": [ … ], "bounds": [ … ], "assumptions": { … } }, two-space indented, with a final newline. Non-finite
/// numbers are null. `gains` is the gains file's path, or empty for the paper's gains (written "paper"). With a
/// context, also "vehicle": { "name", "source" }, "scenario" and "assumption_provenance": [ lines ].
[[nodiscard]] std::string VerifyReportJson(const verify::VerifyReport& report, const verify::VerifyOptions& options,
                                           const std::string& gains, const VerifyContext& context = {});

/// `verify` without --json: the assumptions, one row per check (its note below it when it fails or is not
/// certified), the bounds, the verdict per theorem and the failing required checks. `source` names the gains.
/// With a context, a line naming the vehicle (and its source) and the scenario, then each provenance line.
[[nodiscard]] std::string VerifyReportText(const verify::VerifyReport& report, const verify::VerifyOptions& options,
                                           const std::string& source, const VerifyContext& context = {});

}  // namespace uuvsmc::io
