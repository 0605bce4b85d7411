/// @file
/// The reports of `uuvsmc verify --mode certify` (docs/certify.md "Report", docs/outputs.md): the text report, the
/// JSON document, and the certificate file of `--certificate FILE.json` that verification/check_certificate.cpp
/// re-checks. All three only format the library's verdicts (verify/certify.hpp): `holds` of a condition is
/// (verdict == proven), never a floating-point guess.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"

namespace uuvsmc::io {

/// What a certify report is about: the gains' source ("paper" or the file), the vehicle, the scenario.
struct CertifyContext {
  std::string gains{"paper"};
  std::string vehicle;
  std::string vehicle_source;
  std::string scenario;
};

/// `verify --mode certify` without --json: per theorem its verdict and statement, then its conditions (those not
/// proven first: id, DOF or channel, verdict, margin, reason), its bounds (certified against simulated, ratio),
/// its inverse margins; then the combined verdict and the assumptions, one provenance line each.
[[nodiscard]] std::string CertifyReportText(const std::vector<verify::TheoremReport>& theorems,
                                            const verify::CertifyAssumptions& assumptions,
                                            const CertifyContext& context);

/// `verify --mode certify --json`: { "mode": "certify", "verdict", "exit_code", "gains", "vehicle", "scenario",
/// "theorems": [ { "id", "statement", "verdict", "conditions": [ { "id", "dof", "channel", "reference",
/// "verdict", "holds", "margin", "reason", "certificate" (kind or null), "counterexample" (or null) } ], "bounds":
/// [ { "id", "dof", "value", "unit", "meaning", "simulated", "ratio" } ], "inverse_margins": [ { "assumption",
/// "current", "limit", "direction" } ] } ], "assumptions": { … }, "assumption_provenance": [ lines ] }; non-finite
/// numbers are null; two-space indented with a final newline.
[[nodiscard]] std::string CertifyReportJson(const std::vector<verify::TheoremReport>& theorems,
                                            const verify::CertifyAssumptions& assumptions,
                                            const CertifyContext& context);

/// The certificate file (docs/certify.md "Certificates"): { "format": "uuvsmc-certificate", "version": 1,
/// "gains": { "controller": { "m", "C"[6], "K1"[6] … "K4"[6] }, "observer": { "l1", "l2", "beta1", "beta2",
/// "beta3" } or null }, "assumptions": { key: rational or [rationals] }, "vehicle", "scenario", "theorems": [ {
/// "id", "verdict", "certificates": [ { "condition", "dof", "channel", "kind", "numbers": [ { "name", "exact",
/// "lo", "hi" } ], "matrices": [ { "name", "rows", "cols", "entries"[rows·cols], "claim" } ] } ] } ] }: every
/// proven condition's certificate, every number of the gains and assumptions as the exact rational of its double.
[[nodiscard]] std::string CertificateJson(const std::vector<verify::TheoremReport>& theorems,
                                          const control::FstsmcGains& controller,
                                          const std::optional<observer::EshsmoGains>& observer,
                                          const verify::CertifyAssumptions& assumptions,
                                          const CertifyContext& context);

}  // namespace uuvsmc::io
