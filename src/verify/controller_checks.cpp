// The controller's checks of docs/verification.md (Theorem 2, Lemma 4: controller.*, lemma4.*). Each verdict is
// computed in floating point and, independently, re-evaluated from the gains in outward-rounded interval arithmetic.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "checks.hpp"
#include "interval.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify::detail {

void ControllerChecks(const control::FstsmcGains& cg, const VerifyOptions& opt, std::vector<Check>* out) {
  const BoundAssumptions& as = opt.assumptions;
  {
    out->push_back(SignCheck("controller.m_gt_2", std::nullopt, "(40)", true, cg.m, cg.m - 2.0,
                             Positive(Point(cg.m) - Point(2.0)),
                             "m > 2 makes both exponents (m−1)/m, (m−2)/m positive (no sign function)"));
  }
  std::array<DofGains, kDof> g{};
  std::array<ControllerConstants, kDof> k{};
  std::array<Tri, kDof> pi_pd{}, pi1_pd{}, pi2_pd{};
  for (int i = 0; i < kDof; ++i) {
    g[i] = DofOf(cg, i);
    k[i] = ComputeControllerConstants(g[i], as);
    pi_pd[i] = detail::PositiveDefinite(detail::IntervalPi(g[i]));
    pi1_pd[i] = detail::PositiveDefinite(detail::IntervalPi1(g[i]));
    pi2_pd[i] = detail::PositiveDefinite(detail::IntervalPi2(g[i]));
  }
  for (int i = 0; i < kDof; ++i) {
    const double mn = std::min({g[i].c, g[i].k1, g[i].k2, g[i].k3, g[i].k4});
    out->push_back(SignCheck("controller.gains_positive", i, "(41)", true, mn, mn, Positive(Point(mn)),
                             "min(C, K₁, K₂, K₃, K₄) of this DOF; the proof needs positive diagonal gains"));
  }
  for (int i = 0; i < kDof; ++i) {
    out->push_back(SignCheck("controller.Pi_pd", i, "(45)", true, k[i].pi_min, k[i].pi_min, pi_pd[i],
                             "λ_min(Π), eigenvalues " + Spectrum(Eigenvalues<3>(Pi(g[i]))) +
                                 "; certified by interval Sylvester minors"));
  }
  for (int i = 0; i < kDof; ++i) {
    out->push_back(SignCheck("controller.Pi1_pd", i, "(46)", true, k[i].pi1_min, k[i].pi1_min, pi1_pd[i],
                             "λ_min(Π₁) (docs/equations.md §7.4), eigenvalues " + Spectrum(Eigenvalues<3>(Pi1(g[i]))) +
                                 "; certified by interval Sylvester minors"));
  }
  for (int i = 0; i < kDof; ++i) {
    out->push_back(SignCheck("controller.Pi2_pd", i, "(46)", true, k[i].pi2_min, k[i].pi2_min, pi2_pd[i],
                             "λ_min(Π₂) (docs/equations.md §7.4), eigenvalues " + Spectrum(Eigenvalues<3>(Pi2(g[i]))) +
                                 "; certified by interval Sylvester minors"));
  }
  for (int i = 0; i < kDof; ++i) {
    const double m = g[i].m;
    const double lhs = m * m * g[i].k3 * g[i].k4;
    const double v = GainCondition(g[i]);
    const double rhs = lhs - v;
    const double k4_needed = rhs / (m * m * g[i].k3);
    out->push_back(SignCheck("controller.gain_condition", i, "(41)", true, v, v,
                             Positive(detail::IntervalGainCondition(g[i])),
                             "m²K₃K₄ − K₂²[m³K₃/(m−1) + (2m−1)²K₁²] (corrected, docs/equations.md §7.4): lhs " + G(lhs) +
                                 ", rhs " + G(rhs) + "; holds iff K₄ > " + G(k4_needed) +
                                 "; det Π₁ = K₁³(m−1)/m³ × value"));
  }
  for (int i = 0; i < kDof; ++i) {
    const double v = PaperInequality(g[i]);
    out->push_back(SignCheck("controller.paper_inequality", i, "(41)", false, v, v,
                             Positive(detail::IntervalPaperInequality(g[i])),
                             "−[m³K₃/(m−1) + (4m²−4m+1)K₁²] + m²K₃K₄K₂² exactly as printed after (41) "
                             "(K₂² misplaced onto the left term)"));
  }
  {
    const double factor = std::pow(std::sqrt(6.0), 1.0 / (cg.m - 1.0));
    out->push_back(SignCheck("controller.eq50_lower_bound", std::nullopt, "(50)", false, std::sqrt(6.0),
                             1.0 - std::sqrt(6.0), Positive(Point(1.0) - boost::numeric::sqrt(Point(6.0))),
                             "(50) claims ‖⌈s⌋^((m−1)/m)‖ ≥ √6 λ_min(Ω)^(−(m−1)); at s = (σ,0,…,0) the left side is "
                             "|σ|^((m−1)/m) and the right side √6 times that; value = right/left. It inflates b₃ of "
                             "(53) by √6^(1/(m−1)) = " + G(factor) + "; the correct bound has factor 1"));
  }
  const double a3 = Lemma4Exponent(cg.m);
  const Interval a3i = detail::IntervalLemma4Exponent(cg.m);
  {
    const double margin = std::min(a3, 0.5 - a3);
    out->push_back(SignCheck("lemma4.exponent_range", std::nullopt, "Lemma 4, (53)", false, a3, margin,
                             detail::And(Positive(a3i), Positive(Point(0.5) - a3i)),
                             "a₃ = (2m−3)/(2m−2) against Lemma 4's printed 0 < a < ½ (never met for m > 2)"));
  }
  {
    const double margin = std::min(a3 - 0.5, 1.0 - a3);
    out->push_back(SignCheck("lemma4.exponent_range_corrected", std::nullopt, "Lemma 4, (53)", true, a3, margin,
                             detail::And(Positive(a3i - Point(0.5)), Positive(Point(1.0) - a3i)),
                             "a₃ = (2m−3)/(2m−2) against the corrected ½ < a < 1 (docs/equations.md §7.6), for which Q "
                             "is a neighbourhood of the origin"));
  }
  for (int i = 0; i < kDof; ++i) {
    const Tri iv = detail::And(pi1_pd[i], pi_pd[i]);
    if (std::isnan(k[i].b3)) {
      out->push_back(UndefinedCheck("lemma4.b_pos", i, "(53)", true,
                                    "not defined: b₃ needs λ_min(Π) > 0 (λ_min(Π) = " + G(k[i].pi_min) + ")"));
    } else {
      out->push_back(SignCheck("lemma4.b_pos", i, "(53)", true, k[i].b3, k[i].b3, iv,
                               "b₃ = λ_min(Π)^(1/(2m−2)) λ_min(Π₁)/λ_max(Π) (corrected (50), no √6 factor); sign of "
                               "λ_min(Π₁) [Lemma 4: b > 0]"));
    }
  }
  for (int i = 0; i < kDof; ++i) {
    const Tri iv = detail::And(pi2_pd[i], pi_pd[i]);
    out->push_back(SignCheck("lemma4.c_pos", i, "(53)", true, k[i].c3, k[i].c3, iv,
                             "c₃ = λ_min(Π₂)/λ_max(Π) [Lemma 4: c > 0]"));
  }
  for (int i = 0; i < kDof; ++i) {
    if (std::isnan(k[i].d3)) {
      out->push_back(UndefinedCheck("lemma4.d_pos", i, "(53)", false,
                                    "not defined: d₃ needs λ_min(Π) > 0 (λ_min(Π) = " + G(k[i].pi_min) + ")"));
    } else {
      out->push_back(SignCheck("lemma4.d_pos", i, "(53)", false, k[i].d3, k[i].d3,
                               detail::And(Positive(Point(as.gamma_dot_bound)), pi_pd[i]),
                               "d₃ = Y‖ζ‖/√λ_min(Π), Y = " + G(as.gamma_dot_bound) +
                                   " bounds |Γ̇ᵢ| (the paper bounds |Γᵢ|; docs/equations.md §7.7); d₃ = 0 reduces "
                                   "Lemma 4 to Lemma 3"));
    }
  }
}

}  // namespace uuvsmc::verify::detail
