// The controller's checks of docs/verification.md (Theorem 2, Lemma 4: controller.*, lemma4.*). Every quantity here
// but √6 of (50) is rational in the gains, so every verdict but that one is decided exactly (exact_checks.hpp); the
// values are the floating-point quantities, the margins scale-free.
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
    out->push_back(ExactCheck("controller.m_gt_2", std::nullopt, "(40)", true, CheckKind::kAlways, cg.m, cg.m - 2.0,
                              ExactMGreaterThan2(cg.m), cg.m > 2.0,
                              "m > 2 makes both exponents (m−1)/m, (m−2)/m positive (no sign function)"));
  }
  std::array<DofGains, kDof> g{};
  std::array<ControllerConstants, kDof> k{};
  std::array<ExactControllerDof, kDof> x{};
  for (int i = 0; i < kDof; ++i) {
    g[i] = DofOf(cg, i);
    k[i] = ComputeControllerConstants(g[i], as);
    x[i] = ExactController(g[i]);
  }
  for (int i = 0; i < kDof; ++i) {
    const double mn = std::min({g[i].c, g[i].k1, g[i].k2, g[i].k3, g[i].k4});
    out->push_back(ExactCheck("controller.gains_positive", i, "(41)", true, CheckKind::kAlways, mn, mn,
                              x[i].gains_positive, mn > 0.0,
                              "min(C, K₁, K₂, K₃, K₄) of this DOF; the proof needs positive diagonal gains"));
  }
  for (int i = 0; i < kDof; ++i) {
    const Matrix3 pi = Pi(g[i]);
    out->push_back(ExactCheck("controller.Pi_pd", i, "(45)", true, CheckKind::kAlways, k[i].pi_min, ScaledMargin<3>(pi),
                              x[i].pi_pd, k[i].pi_min > 0.0,
                              "λ_min(Π), eigenvalues " + Spectrum(Eigenvalues<3>(pi)) +
                                  "; decided by exact LDLᵀ; margin λ_min(D^(−½)ΠD^(−½)), D = diag(Π)"));
  }
  for (int i = 0; i < kDof; ++i) {
    const Matrix3 pi1 = Pi1(g[i]);
    out->push_back(ExactCheck("controller.Pi1_pd", i, "(46)", true, CheckKind::kCondition, k[i].pi1_min,
                              ScaledMargin<3>(pi1), x[i].pi1_pd, k[i].pi1_min > 0.0,
                              "λ_min(Π₁) (docs/equations.md §7.4), eigenvalues " + Spectrum(Eigenvalues<3>(pi1)) +
                                  "; decided by exact LDLᵀ; margin λ_min(D^(−½)Π₁D^(−½)), D = diag(Π₁)"));
  }
  for (int i = 0; i < kDof; ++i) {
    const Matrix3 pi2 = Pi2(g[i]);
    out->push_back(ExactCheck("controller.Pi2_pd", i, "(46)", true, CheckKind::kAlways, k[i].pi2_min,
                              ScaledMargin<3>(pi2), x[i].pi2_pd, k[i].pi2_min > 0.0,
                              "λ_min(Π₂) (docs/equations.md §7.4), eigenvalues " + Spectrum(Eigenvalues<3>(pi2)) +
                                  "; decided by exact LDLᵀ; margin λ_min(D^(−½)Π₂D^(−½)), D = diag(Π₂)"));
  }
  for (int i = 0; i < kDof; ++i) {
    const double m = g[i].m;
    const double lhs = m * m * g[i].k3 * g[i].k4;
    const double v = GainCondition(g[i]);
    const double rhs = lhs - v;
    const double k4_needed = rhs / (m * m * g[i].k3);
    out->push_back(ExactCheck("controller.gain_condition", i, "(41)", true, CheckKind::kCondition, v,
                              x[i].gain_condition.margin, x[i].gain_condition, v > 0.0,
                              "m²K₃K₄ − K₂²[m³K₃/(m−1) + (2m−1)²K₁²] (corrected, docs/equations.md §7.4): lhs " + G(lhs) +
                                  ", rhs " + G(rhs) + "; holds iff K₄ > " + G(k4_needed) +
                                  "; det Π₁ = K₁³(m−1)/m³ × value; decided exactly; margin (lhs − rhs)/(lhs + rhs)"));
  }
  for (int i = 0; i < kDof; ++i) {
    const double v = PaperInequality(g[i]);
    out->push_back(ExactCheck("controller.paper_inequality", i, "(41)", false, CheckKind::kCondition, v,
                              x[i].paper_inequality.margin, x[i].paper_inequality, v > 0.0,
                              "−[m³K₃/(m−1) + (4m²−4m+1)K₁²] + m²K₃K₄K₂² exactly as printed after (41) "
                              "(K₂² misplaced onto the left term); decided exactly; margin (lhs − rhs)/(|lhs| + |rhs|) "
                              "with lhs = m²K₃K₄K₂²"));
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
  {
    const double margin = std::min(a3, 0.5 - a3);
    out->push_back(ExactCheck("lemma4.exponent_range", std::nullopt, "Lemma 4, (53)", false, CheckKind::kCondition, a3,
                              margin, ExactExponentRange(cg.m, 0, 1, 1, 2), margin > 0.0,
                              "a₃ = (2m−3)/(2m−2) against Lemma 4's printed 0 < a < ½ (never met for m > 2)"));
  }
  {
    const double margin = std::min(a3 - 0.5, 1.0 - a3);
    out->push_back(ExactCheck("lemma4.exponent_range_corrected", std::nullopt, "Lemma 4, (53)", true,
                              CheckKind::kAlways, a3, margin, ExactExponentRange(cg.m, 1, 2, 1, 1), margin > 0.0,
                              "a₃ = (2m−3)/(2m−2) against the corrected ½ < a < 1 (docs/equations.md §7.6), for which Q "
                              "is a neighbourhood of the origin"));
  }
  // b₃, c₃, d₃ involve λ_min, λ_max and a power, but their signs are rational: for Π ≻ 0, sgn b₃ = sgn λ_min(Π₁);
  // sgn c₃ = sgn λ_min(Π₂) (λ_max(Π) ≥ Π₃₃ = 1 > 0); sgn d₃ = sgn Y (‖ζ‖ ≥ 2). So they are decided exactly too.
  for (int i = 0; i < kDof; ++i) {
    if (!x[i].pi_pd.defined || !x[i].pi_pd.holds) {
      out->push_back(UndefinedCheck("lemma4.b_pos", i, "(53)", true,
                                    "not defined: b₃ needs λ_min(Π) > 0 (λ_min(Π) = " + G(k[i].pi_min) +
                                        ", Π ⊁ 0 exactly)"));
    } else {
      out->push_back(ExactCheck("lemma4.b_pos", i, "(53)", true, CheckKind::kCondition, k[i].b3, k[i].b3,
                                x[i].pi1_pd, k[i].b3 > 0.0,
                                "b₃ = λ_min(Π)^(1/(2m−2)) λ_min(Π₁)/λ_max(Π) (corrected (50), no √6 factor); its sign, "
                                "that of λ_min(Π₁), decided by exact LDLᵀ of Π₁ [Lemma 4: b > 0]"));
    }
  }
  for (int i = 0; i < kDof; ++i) {
    out->push_back(ExactCheck("lemma4.c_pos", i, "(53)", true, CheckKind::kAlways, k[i].c3, k[i].c3, x[i].pi2_pd,
                              k[i].c3 > 0.0,
                              "c₃ = λ_min(Π₂)/λ_max(Π); its sign, that of λ_min(Π₂) (λ_max(Π) ≥ Π₃₃ = 1), decided by "
                              "exact LDLᵀ of Π₂ [Lemma 4: c > 0]"));
  }
  for (int i = 0; i < kDof; ++i) {
    if (!x[i].pi_pd.defined || !x[i].pi_pd.holds || std::isnan(k[i].d3)) {
      out->push_back(UndefinedCheck("lemma4.d_pos", i, "(53)", false,
                                    "not defined: d₃ needs λ_min(Π) > 0 (λ_min(Π) = " + G(k[i].pi_min) + ")"));
    } else {
      out->push_back(ExactCheck("lemma4.d_pos", i, "(53)", false, CheckKind::kCondition, k[i].d3, k[i].d3,
                                ExactPositive(as.gamma_dot_bound), k[i].d3 > 0.0,
                                "d₃ = Y‖ζ‖/√λ_min(Π), Y = " + G(as.gamma_dot_bound) +
                                    " bounds |Γ̇ᵢ| (the paper bounds |Γᵢ|; docs/equations.md §7.7); d₃ = 0 reduces "
                                    "Lemma 4 to Lemma 3; its sign, that of Y, decided exactly"));
    }
  }
}

}  // namespace uuvsmc::verify::detail
