// Internal: what the check catalogues of docs/verification.md share: the constructors of a Check from its exact
// verdict (exact_checks.hpp) or its interval verdict, number formatting for the notes, and the two catalogues (observer_checks.cpp: Theorem 1 and
// Lemmas 1–3; controller_checks.cpp: Theorem 2 and Lemma 4) that verify.cpp assembles into a report. Not installed.
#pragma once

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exact_checks.hpp"
#include "interval.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/check.hpp"
#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::verify::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline std::string G(double x) { return fmt::format("{:.6g}", x); }

inline Tri Not(Tri t) noexcept {
  if (t == Tri::kTrue) return Tri::kFalse;
  if (t == Tri::kFalse) return Tri::kTrue;
  return Tri::kUnknown;
}

template <std::size_t N>
Tri AllWithin(const std::array<std::array<Interval, N>, N>& a, double tol) noexcept {
  Tri t = Tri::kTrue;
  for (const auto& row : a) {
    for (const Interval& x : row) t = detail::And(t, detail::WithinTolerance(x, tol));
  }
  return t;
}

/// A check whose quantity is not rational in the gains (√, powers): holds is the verdict of the outward-rounded
/// interval enclosure of the same quantity when it settles it (certificate kAgreed), and false when it does not
/// (kUndecided); margin is the floating-point value's (NaN: not defined, kNotApplicable). Where the floating-point
/// margin has the other sign than the settled enclosure, the note says so.
inline Check SignCheck(std::string id, std::optional<int> dof, std::string equation, bool required, double value,
                       double margin, Tri interval_verdict, std::string note, CheckKind kind = CheckKind::kCondition) {
  Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.equation = std::move(equation);
  c.required = required;
  c.kind = kind;
  c.value = value;
  c.margin = margin;
  c.note = std::move(note);
  if (std::isnan(margin)) {
    c.holds = false;
    c.certificate = Certificate::kNotApplicable;
  } else if (interval_verdict == Tri::kUnknown) {
    c.holds = false;
    c.certificate = Certificate::kUndecided;
    c.note += "; undecided: the interval enclosure straddles the boundary, so holds = false (not certified)";
  } else {
    c.holds = interval_verdict == Tri::kTrue;
    c.certificate = Certificate::kAgreed;
    if (c.holds != (margin > 0.0)) {
      c.note += "; the floating-point margin has the other sign (rounding): holds is the interval enclosure's";
    }
  }
  return c;
}

/// A check whose quantity is rational in the gains: holds is the exact verdict (certificate kExact); not defined
/// (a zero denominator, a non-finite input) fails with kNotApplicable. float_holds is the verdict the floating-point
/// value alone would give; where it differs, the note says so.
inline Check ExactCheck(std::string id, std::optional<int> dof, std::string equation, bool required, CheckKind kind,
                        double value, double margin, const ExactVerdict& exact, bool float_holds, std::string note) {
  Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.equation = std::move(equation);
  c.required = required;
  c.kind = kind;
  c.value = value;
  c.note = std::move(note);
  if (!exact.defined) {
    c.holds = false;
    c.margin = kNaN;
    c.certificate = Certificate::kNotApplicable;
    c.note += "; not defined for these gains (a zero denominator or a non-finite input)";
    return c;
  }
  c.holds = exact.holds;
  c.margin = margin;
  c.certificate = Certificate::kExact;
  if (float_holds != c.holds) {
    c.note += "; the floating-point value alone would give the other verdict (rounding): holds is the exact one";
  }
  return c;
}

/// The scale-free positive-definiteness margin exact::ScaledMinEigenvalue of a double matrix (NaN if not finite).
template <int N>
double ScaledMargin(const Eigen::Matrix<double, N, N>& a) {
  if (!a.allFinite()) return kNaN;
  std::vector<double> flat(static_cast<std::size_t>(N * N));
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) flat[static_cast<std::size_t>(i * N + j)] = a(i, j);
  }
  return exact::ScaledMinEigenvalue(flat, static_cast<std::size_t>(N));
}

inline Check UndefinedCheck(std::string id, std::optional<int> dof, std::string equation, bool required,
                            std::string note, CheckKind kind = CheckKind::kCondition) {
  Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.equation = std::move(equation);
  c.required = required;
  c.kind = kind;
  c.value = kNaN;
  c.margin = kNaN;
  c.holds = false;
  c.certificate = Certificate::kNotApplicable;
  c.note = std::move(note);
  return c;
}

template <int N>
Eigen::Matrix<double, N, 1> Eigenvalues(const Eigen::Matrix<double, N, N>& a) {
  if (!a.allFinite()) return Eigen::Matrix<double, N, 1>::Constant(kNaN);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>>(a, Eigen::EigenvaluesOnly).eigenvalues();
}

inline std::string Spectrum(const Eigen::VectorXd& ev) {
  std::string s = "{";
  for (Eigen::Index i = 0; i < ev.size(); ++i) s += (i ? ", " : "") + G(ev[i]);
  return s + "}";
}

/// The observer's checks (observer.*, lemma2.*: Theorem 1, Lemmas 1–3), appended to *out in catalogue order.
void ObserverChecks(const observer::EshsmoGains& og, const VerifyOptions& opt, std::vector<Check>* out);

/// The controller's checks (controller.*, lemma4.*: Theorem 2, Lemma 4), appended to *out in catalogue order.
void ControllerChecks(const control::FstsmcGains& cg, const VerifyOptions& opt, std::vector<Check>* out);

}  // namespace uuvsmc::verify::detail
