/// @file
/// The text report of `uuvsmc tune` (docs/tuning.md): the header line, one progress line per Ipopt iteration, the
/// result (Ipopt's status, objectives, tracking terms, start and tuned gains, smallest constraint slack), and the
/// closing line that says whether the returned point passed verify. The verdicts are the library's
/// (TuneResult::verified, verify::FailingRequiredChecks).
#pragma once

#include <string>
#include <vector>

#include "uuvsmc/tune/observer_tune.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::io {

/// "uuvsmc tune: objective …, constraints …, scenario …, margin …, m …", with a final newline.
[[nodiscard]] std::string TuneHeaderText(const tune::TuneOptions& options);

/// "vehicle: NAME (SOURCE); scenario S; assumptions derived from them:" and one indented line per provenance line
/// of verify::DeriveAssumptions (the constants the constraints and the final verify use), with a final newline.
[[nodiscard]] std::string TuneAssumptionsText(const std::string& vehicle, const std::string& vehicle_source,
                                              const tune::TuneOptions& options,
                                              const std::vector<std::string>& provenance);

/// One progress line of an Ipopt iteration (projection or solve), with a final newline.
[[nodiscard]] std::string TuneProgressLine(const tune::IterationInfo& info);

/// Ipopt's outcome (the first line; left out with `solver_line` false, for a solver that prints its own), the
/// objectives, the tracking terms (paper, start, tuned; kTracking), the start gains, then TuneReturnedGainsText.
[[nodiscard]] std::string TuneResultText(const tune::TuneOptions& options, const tune::TuneResult& result,
                                         bool solver_line = true);

/// The returned gains, headed "tuned gains:" when the run is accepted and "returned gains (not accepted: …)"
/// otherwise, and the smallest constraint slack with its check id and DOF (ConstraintSet::kAudit; for kCertify the
/// line that there are no constraints beyond the bounds).
[[nodiscard]] std::string TuneReturnedGainsText(const tune::TuneOptions& options, const tune::TuneResult& result);

/// The one line for stderr when the returned point fails the final check: for a certify run (certification has
/// theorems) Theorem 2's verdict and every condition not proven with its verdict and reason; otherwise every failing
/// required check of audit mode with its margin and certificate.
/// `written`: the path the best point was nevertheless written to (`--write-best`), said instead of "nothing
/// written".
[[nodiscard]] std::string TuneVerifyFailureLine(const tune::TuneResult& result, const std::string& written = {});

/// "outcome: converged (…)" or "outcome: stopped (…): not a converged result", then one indented line per check of
/// the returned point (TuneResult::passed as "holds: …", TuneResult::failed as "FAILS: …"), with final newlines.
[[nodiscard]] std::string TuneOutcomeText(const tune::TuneResult& result);

/// The one stderr line of a run that is not accepted (exit code 1): the outcome, the number of failed checks, and
/// "nothing written (--write-best writes the best point)" or "the best point written to PATH (--write-best)".
[[nodiscard]] std::string TuneNotAcceptedLine(const tune::TuneResult& result, const std::string& written);

/// The YAML comment block opening a gains file: "# uuvsmc tune: …" with the outcome, and for a file written by
/// `--write-best` of a run that is not accepted, "NOT a verified result" and every failed check; each line starts
/// with "# ".
[[nodiscard]] std::string TuneFileHeader(const tune::TuneResult& result, const std::string& what);

/// The closing line when the returned point passes the final check and was written to `path`: "verify (certify
/// mode): Theorem 2 proven, N certificates; …" (N the conditions with a certificate) or the audit-mode count.
[[nodiscard]] std::string TuneWrittenLine(const tune::TuneResult& result, const std::string& path);

// Observer gains (`uuvsmc tune --tune observer|both`, tune/observer_tune.hpp).

/// The observer solve: start and returned β₁…β₃, μ₁, μ₂ and the roots, ΣY at both, the decay floor, the smallest
/// sliding slack, then the outcome and every check as TuneOutcomeText; with final newlines.
[[nodiscard]] std::string TuneObserverResultText(const tune::ObserverTuneResult& result);

/// The one stderr line of an observer (or both) run that is not accepted, as TuneNotAcceptedLine; `controller` the
/// controller solve of --tune both (nullptr for --tune observer).
[[nodiscard]] std::string TuneObserverNotAcceptedLine(const tune::ObserverTuneResult& result,
                                                      const tune::TuneResult* controller, const std::string& written);

/// The comment block of a gains file with an observer section, as TuneFileHeader over both solves.
[[nodiscard]] std::string TuneObserverFileHeader(const tune::ObserverTuneResult& result,
                                                 const tune::TuneResult* controller, const std::string& what);

/// The closing line of an accepted observer (or both) run written to `path`: "verify (certify mode): Theorem 1
/// proven, Theorem 2 proven; wrote PATH".
[[nodiscard]] std::string TuneObserverWrittenLine(const tune::ObserverTuneResult& result, const std::string& path);

}  // namespace uuvsmc::io
