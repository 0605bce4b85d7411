/// @file
/// One certify-mode run of `uuvsmc verify` (docs/certify.md): Theorem 1 when an observer runs, Y under the observer
/// (GammaDotBound) as Theorem 2's default, Theorem 2, the inverse margins found by bisection over the theorems, and
/// the combined verdict.
#pragma once

#include <optional>
#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"
#include "uuvsmc/verify/certify_controller.hpp"
#include "uuvsmc/verify/certify_observer.hpp"
#include "uuvsmc/verify/inverse_margin.hpp"

namespace uuvsmc::verify {

/// The Y of a loop without observer when no source gives gamma_dot_bound: the paper's reading Y = 0.05 for every
/// DOF (BoundAssumptions::gamma_dot_bound, docs/verification.md), an assumption.
inline constexpr double kDefaultGammaDotBoundWithoutObserver = 0.05;

struct CertifyOptions {
  Theorem1Options theorem1;
  Theorem2Options theorem2;
  bool inverse_margins{true};  ///< the bisections (each evaluates a theorem ~20 times without simulation)
  BisectOptions bisect;
};

struct CertifyRun {
  std::vector<TheoremReport> theorems;  ///< theorem1 (with an observer), theorem2
  Verdict verdict{Verdict::kInconclusive};  ///< Combine over the theorems
  /// The assumptions used: gamma_dot_bound set (given, or derived here with its provenance line replaced).
  CertifyAssumptions assumptions;
};

/// Certifies the gains: Theorem 1 for the observer (with its bisected inverse margins when proven), then Theorem 2
/// with gamma_dot_bound as given, or else derived — under the observer from Theorem 1 (GammaDotBound; when that
/// is unbounded, Theorem 2 is inconclusive with the reason), without one kDefaultGammaDotBoundWithoutObserver.
/// No observer: Theorem 2 alone (a loop with measured state).
/// `assumptions.provenance` holds one line per field in the order of CertifyAssumptions (10 lines); the line of
/// gamma_dot_bound is replaced when it is derived here.
/// @throws InputError from the theorems' validation of the assumptions and options.
[[nodiscard]] CertifyRun RunCertify(const control::FstsmcGains& controller,
                                    const std::optional<observer::EshsmoGains>& observer,
                                    CertifyAssumptions assumptions, const CertifyOptions& options);

}  // namespace uuvsmc::verify
