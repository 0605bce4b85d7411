// Internal: what the check catalogues of docs/verification.md share: the constructors of a Check from a margin and
// its interval verdict, number formatting for the notes, and the two catalogues (observer_checks.cpp: Theorem 1 and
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

#include "interval.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/check.hpp"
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

/// A check whose verdict is margin > 0, certified by the sign of an interval enclosure of the same quantity.
inline Check SignCheck(std::string id, std::optional<int> dof, std::string equation, bool required, double value,
                       double margin, Tri interval_verdict, std::string note) {
  Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.equation = std::move(equation);
  c.required = required;
  c.value = value;
  c.margin = margin;
  c.holds = margin > 0.0;  // NaN fails
  c.certificate = std::isnan(margin) ? Certificate::kNotApplicable : Compare(c.holds, interval_verdict);
  c.note = std::move(note);
  return c;
}

inline Check UndefinedCheck(std::string id, std::optional<int> dof, std::string equation, bool required,
                            std::string note) {
  Check c;
  c.id = std::move(id);
  c.dof = dof;
  c.equation = std::move(equation);
  c.required = required;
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
