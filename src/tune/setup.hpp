// Internal: the pieces of Tune (src/tune/tune.cpp) that the robust solver (robust.cpp) and the PSO baseline
// (pso.cpp) share with it, so that all three pose the same problem and check the returned point the same way.
#pragma once

#include <chrono>
#include <optional>

#include "gain_problem.hpp"
#include "ipopt_adaptor.hpp"
#include "tracking.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/certify_run.hpp"

namespace uuvsmc::tune {

/// The variables' bounds (log-gains; m fixed at m_fixed unless free), e(0), ė(0), weights, step and threads of
/// `o`, no objective yet.
[[nodiscard]] ProblemSetup BaseSetup(const TuneOptions& o, double m_fixed);
/// Ipopt's settings of a solve (the iteration limit and tolerances of the objective).
[[nodiscard]] SolveSettings Settings(const TuneOptions& o, Objective objective, bool projection,
                                     std::chrono::steady_clock::time_point run_start);
/// Builds the tracking evaluator of o.scenario into *tracking, points the setup at it and simulates the reference
/// gains once. @throws InputError when the reference gains' run fails.
TrackingTerms AttachTracking(const TuneOptions& o, std::optional<TrackingEvaluator>* tracking, ProblemSetup* s);
/// The analytic constraints g(x) of the audit rows (docs/tuning.md "The problem") at x, and the smallest with its row.
[[nodiscard]] ConstraintReport ReportConstraints(const Eigen::VectorXd& x, const Margins& margins,
                                                 const verify::BoundAssumptions& as);
/// Certify mode's assumptions of the final check for a controller-only gains file (docs/tuning.md).
[[nodiscard]] verify::CertifyAssumptions CertifyAssumptionsOf(const TuneOptions& o, const control::FstsmcGains& gains);
/// Certify mode's Theorem 2 without simulations and inverse margins (the final check's options).
[[nodiscard]] verify::CertifyOptions CertifyCheckOptions();
/// The objective of the main solve on top of BaseSetup's *s, started at x0: C held fixed for kBound, the reference,
/// and for kTracking the evaluator (into *tracking, its reference run in result->tracking_reference) and the
/// performance rows' limits.
void AttachObjective(const TuneOptions& o, const Eigen::VectorXd& x0, ProblemSetup* s,
                     std::optional<TrackingEvaluator>* tracking, TuneResult* result);
/// The final check of the returned gains r->gains: audit-mode verify (controller scope) always, for the report, and
/// certify mode's Theorem 2 for ConstraintSet::kCertify; sets r->verification, r->certification and r->verified.
void VerifyReturnedGains(const TuneOptions& o, TuneResult* r);
/// The first of TuneResult::passed / failed: the solver's outcome (`label` "ipopt" or "pso"), holding only when
/// it converged (docs/tuning.md "Outcomes").
void RecordOutcomeCheck(const char* label, TuneResult* r);
/// The last: the final verify of the returned gains (certify mode's Theorem 2, or audit mode's required checks).
void RecordVerifyCheck(const TuneOptions& o, TuneResult* r);

}  // namespace uuvsmc::tune
