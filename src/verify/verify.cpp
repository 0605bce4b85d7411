// The checks of docs/verification.md. Each check computes its verdict in floating point and, independently,
// re-evaluates the deciding quantity from the gains in outward-rounded interval arithmetic (interval.hpp).
#include "uuvsmc/verify/verify.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "interval.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

namespace {

using detail::Compare;
using detail::Interval;
using detail::IntervalMatrix;
using detail::Point;
using detail::Positive;
using detail::Tri;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string G(double x) { return fmt::format("{:.6g}", x); }

Tri Not(Tri t) noexcept {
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
Check SignCheck(std::string id, std::optional<int> dof, std::string equation, bool required, double value,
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

Check UndefinedCheck(std::string id, std::optional<int> dof, std::string equation, bool required, std::string note) {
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

std::string Spectrum(const Eigen::VectorXd& ev) {
  std::string s = "{";
  for (Eigen::Index i = 0; i < ev.size(); ++i) s += (i ? ", " : "") + G(ev[i]);
  return s + "}";
}

// ---------------------------------------------------------------------------------------------------------------
// Observer

void ObserverChecks(const observer::EshsmoGains& og, const VerifyOptions& opt, std::vector<Check>* out) {
  const BoundAssumptions& as = opt.assumptions;
  const LyapunovWeights& w = as.weights;
  const double tol = opt.identity_rel_tolerance;
  const ObserverConstants k = ComputeObserverConstants(og, as, kObserverChannels);

  // Ā Hurwitz [Paper, Eq. (14), Lemma 1]
  {
    const Matrix24 abar = Abar(og);
    double max_re = kNaN;
    std::string spectrum = "not finite";
    if (abar.allFinite()) {
      const Eigen::EigenSolver<Matrix24> es(abar, false);
      max_re = es.eigenvalues().real().maxCoeff();
      const Eigen::Matrix<std::complex<double>, 2, 1> ch = Eigen::EigenSolver<Matrix2>(AbarChannel(og), false).eigenvalues();
      spectrum = fmt::format("{{{}{:+.6g}i, {}{:+.6g}i}}", G(ch[0].real()), ch[0].imag(), G(ch[1].real()), ch[1].imag());
    }
    // Routh–Hurwitz of s² + l₁ s + l₂ (each channel; det(sI − Ā) = (s² + l₁s + l₂)¹²): l₁ > 0 and l₂ > 0.
    const Tri routh = detail::And(Positive(Point(og.l1)), Positive(Point(og.l2)));
    out->push_back(SignCheck("observer.hurwitz", std::nullopt, "(14)", true, max_re, -max_re, routh,
                             "max Re λ(Ā) of the 24×24 Ā; each channel s² + l₁s + l₂ has roots " + spectrum +
                                 " (12-fold); certified by Routh–Hurwitz (l₁ > 0, l₂ > 0) [Lemma 1]"));
  }
  // Λ ≻ 0 [Paper, Lemma 1]
  {
    const double lmin = std::min(w.lambda1, w.lambda2);
    out->push_back(SignCheck("observer.Lambda_pd", std::nullopt, "Lemma 1", true, lmin, lmin, Positive(Point(lmin)),
                             "λ_min(Λ), Λ = blockdiag(" + G(w.lambda1) + " I₁₂, " + G(w.lambda2) +
                                 " I₁₂) (an assumption: the paper gives no Λ)"));
  }
  // P of (15) against an independent Lyapunov solve [Paper, Eq. (15)]
  {
    const Matrix24 abar = Abar(og);
    const Matrix24 p15 = PClosedForm(og, w);
    const Matrix24 lam = LambdaMatrix(w);
    const Eigen::MatrixXd pnum = SolveLyapunov(abar, lam);
    const double scale = pnum.cwiseAbs().maxCoeff();
    const double rel = (p15 - pnum).cwiseAbs().maxCoeff() / scale;
    const double residual = (abar.transpose() * p15 + p15 * abar + lam).cwiseAbs().maxCoeff() / lam.cwiseAbs().maxCoeff();
    const double margin = std::isfinite(rel) ? tol - rel : kNaN;
    const Tri iv = AllWithin(detail::IntervalLyapunovResidual(og, w), tol * std::max(w.lambda1, w.lambda2));
    Check c = SignCheck("observer.P_lyapunov", std::nullopt, "(15)", true, rel, margin, iv,
                        "max|P₍₁₅₎ − P_num| / max|P_num| with P_num from the Kronecker solve of ĀᵀP + PĀ = −Λ; "
                        "residual of (15): max|ĀᵀP + PĀ + Λ| / max|Λ| = " + G(residual) +
                            "; certified by the interval residual of the 2×2 channel block; tolerance " + G(tol));
    c.holds = std::isfinite(rel) && rel <= tol;
    c.certificate = std::isfinite(rel) ? Compare(c.holds, iv) : Certificate::kNotApplicable;
    out->push_back(std::move(c));
  }
  // P ≻ 0 [Paper, Eq. (15), Lemma 1]
  {
    const Matrix24 p15 = PClosedForm(og, w);
    const double pmin = Eigenvalues<24>(p15)[0];
    const Tri iv = detail::PositiveDefinite(detail::IntervalPChannel(og, w));
    out->push_back(SignCheck("observer.P_pd", std::nullopt, "(15)", true, pmin, pmin, iv,
                             "λ_min of the 24×24 P of (15) (= P_ch ⊗ I₁₂, P_ch eigenvalues " +
                                 Spectrum(Eigenvalues<2>(PChannel(og, w))) +
                                 "); certified by Sylvester minors of P_ch in interval arithmetic"));
  }
  const IntervalMatrix<2> pi = detail::IntervalPChannel(og, w);
  const std::array<Interval, 2> pe = detail::Eigenvalues2(pi);
  const Interval lk = Point(as.lipschitz);
  const Interval lam_min = Point(std::min(w.lambda1, w.lambda2));
  const Interval n = Point(static_cast<double>(kObserverChannels));
  // b₀ > 0 feasible [Paper, Eq. (26)]
  {
    const Tri iv = Positive(lam_min - Point(2.0) * pe[1] * lk);
    out->push_back(SignCheck(
        "observer.b0_pos", std::nullopt, "(26)", true, k.b0, k.b0, iv,
        "b₀ = (λ_min(Λ) − 2‖P‖L_k)/λ_max(P) with the best ε = ‖P‖/L_k and the corrected L_k² of (21); L_k = " +
            G(as.lipschitz) + "; b₀ > 0 needs L_k < λ_min(Λ)/(2‖P‖) = " + G(k.lambda_min_lambda / (2.0 * k.p_max)) +
            ". For any l₁, l₂, Λ: ‖P‖ ≥ |p₁₂| = λ₂/2 ≥ λ_min(Λ)/2, so b₀ > 0 needs L_k < 1, while J(η)v_r in f₁ "
            "alone has Lipschitz constant ≥ 1 [Lemma 2: b > 0]"));
  }
  {
    const Interval pf = boost::numeric::sqrt(n * (boost::numeric::square(pi[0][0]) +
                                                  Point(2.0) * boost::numeric::square(pi[0][1]) +
                                                  boost::numeric::square(pi[1][1])));
    const Tri iv = Positive(lam_min - Point(2.0) * pf * boost::numeric::sqrt(lk));
    out->push_back(SignCheck("observer.b0_pos_as_printed", std::nullopt, "(26)", false, k.b0_as_printed,
                             k.b0_as_printed, iv,
                             "b₀ as printed: L_k (not L_k²) in (21)–(22) and the Frobenius ‖P‖_F = " + G(k.p_frobenius) +
                                 " of the 24×24 P; best ε = ‖P‖_F/√L_k"));
  }
  // ‖B̄₁‖ bound and c₀ [Paper, Eqs. (24), (26)] in intervals
  const Interval wi = Point(as.sgn_integral_bound);
  const Interval b1a = Point(2.0) * boost::numeric::abs(pi[0][1]) * (Point(og.beta2) + Point(og.beta3) * wi);
  const Interval b1b = Point(2.0) * boost::numeric::abs(pi[0][1]) * Point(og.beta1) +
                       Point(2.0) * boost::numeric::abs(pi[1][1]) * (Point(og.beta2) + Point(og.beta3) * wi);
  const Interval b1n = boost::numeric::sqrt(n * (boost::numeric::square(b1a) + boost::numeric::square(b1b)));
  const Interval c0 = (Point(2.0) * Point(as.xdot2_bound) * pe[1] + b1n) / boost::numeric::sqrt(pe[0]);
  {
    out->push_back(SignCheck("observer.c0_pos", std::nullopt, "(26)", true, k.c0, k.c0, Positive(c0),
                             "c₀ = (2M_D‖P‖ + ‖B̄₁‖)/√λ_min(P), M_D = " + G(as.xdot2_bound) + ", ‖B̄₁‖ ≤ " + G(k.b1_norm) +
                                 " from |sgn| ≤ 1 and |∫sgn(e₁)| ≤ W = " + G(as.sgn_integral_bound) +
                                 " s [Lemma 2: c > 0]"));
  }
  // b₁ > 0 feasible [Paper, Eq. (29)]
  {
    const Tri iv = Positive(pi[0][0] * (Point(og.l1) - lk));
    out->push_back(SignCheck("observer.b1_pos", std::nullopt, "(29)", true, k.b1, k.b1, iv,
                             "b₁ = (2l₁λ_min(P₁₁) − 2‖P₁₁‖L_k)/λ_max(P₁₁) = 2(l₁ − L_k) with the best ε₁ (P₁₁ = p₁₁I); "
                             "L_k = " + G(as.lipschitz) + " [Lemma 3: b > 0]"));
  }
  // c₁ > 0 with ē from Q₀ [Paper, Eq. (29)]
  if (std::isnan(k.e_bar)) {
    out->push_back(UndefinedCheck("observer.c1_pos", std::nullopt, "(29)", true,
                                  "not defined: ē = (c₀/κ₀)/√λ_min(P) comes from Q₀ of (26), which needs b₀ > 0 "
                                  "(b₀ = " + G(k.b0) + ") [Lemma 3: c > 0]"));
  } else {
    const Interval kappa0 = Point(as.kappa_fraction) * (lam_min - Point(2.0) * pe[1] * lk) / pe[1];
    const Interval ebar = c0 / kappa0 / boost::numeric::sqrt(pe[0]);
    const Tri iv = Positive(Point(og.beta1) - ebar);  // c₁ = 2√p₁₁(β₁ − ē) for P₁₁ = p₁₁I
    out->push_back(SignCheck("observer.c1_pos", std::nullopt, "(29)", true, k.c1, k.c1, iv,
                             "c₁ = (2β₁λ_min(P₁₁) − 2ē‖P₁₁‖)/√λ_max(P₁₁) with ē = (c₀/κ₀)/√λ_min(P) = " + G(k.e_bar) +
                                 " from Q₀, κ₀ = " + G(as.kappa_fraction) + "·b₀; needs β₁ = " + G(og.beta1) +
                                 " > ē, impossible for any gains: ē > √12 β₁λ_max(P)/λ_min(P) [Lemma 3: c > 0]"));
  }
  {
    const Tri iv = Positive(Point(og.beta1) - Point(as.e2_bound_assumed));
    out->push_back(SignCheck("observer.c1_pos_assumed_e2", std::nullopt, "(29)", false, k.c1_assumed, k.c1_assumed,
                             iv,
                             "c₁ with an assumed ē = " + G(as.e2_bound_assumed) +
                                 " ≥ ‖e₂‖ (not established by the proof; the largest |e₂(0)| of scenario 2, "
                                 "docs/equations.md §5.2): needs β₁ > ē"));
  }
  // P′₁, P′₂ [Paper, Eqs. (32)–(33)]
  {
    const Matrix2 p1 = P1Prime(k.mu1, k.mu2);
    const Vector2 ev = Eigenvalues<2>(p1);
    out->push_back(SignCheck("observer.P1prime_pd", std::nullopt, "(32)", true, ev[0], ev[0],
                             detail::PositiveDefinite(detail::IntervalP1Prime(og)),
                             "λ_min(P′₁), μ₁ = β₂/β₁ = " + G(k.mu1) + ", μ₂ = β₃/β₁ = " + G(k.mu2) + "; eigenvalues " +
                                 Spectrum(ev) + " (I₁₂ blocks, not I₆: docs/equations.md §7.3)"));
  }
  {
    const Matrix2 p2 = P2Prime(k.mu1, k.mu2);
    const Vector2 ev = Eigenvalues<2>(p2);
    out->push_back(SignCheck("observer.P2prime_pd", std::nullopt, "(33)", true, ev[0], ev[0],
                             detail::PositiveDefinite(detail::IntervalP2Prime(og)),
                             "λ_min(P′₂) as printed; eigenvalues " + Spectrum(ev) + "; det P′₂ = μ₁²μ₂"));
  }
  {
    const Matrix2 a = APrime(k.mu1, k.mu2), p1 = P1Prime(k.mu1, k.mu2), p2 = P2Prime(k.mu1, k.mu2);
    const double scale = p2.cwiseAbs().maxCoeff();
    const double r = (a.transpose() * p1 + p1 * a + p2).cwiseAbs().maxCoeff() / scale;
    const Tri iv = AllWithin(detail::IntervalP2PrimeResidual(og), tol * scale);
    Check c = SignCheck("observer.P2prime_identity", std::nullopt, "(33)", true, r, tol - r, iv,
                        "max|A′ᵀP′₁ + P′₁A′ + P′₂| / max|P′₂| for the printed P′₁, P′₂ and A′ of (31); tolerance " +
                            G(tol));
    c.holds = std::isfinite(r) && r <= tol;
    c.certificate = std::isfinite(r) ? Compare(c.holds, iv) : Certificate::kNotApplicable;
    out->push_back(std::move(c));
  }
  {
    const RowVector2 printed = MPrimePrinted(k.mu1, k.mu2), derived = MPrimeDerived(k.mu1, k.mu2);
    const double diff = printed[0] - derived[0];  // = μ₂² − μ₁²
    const double scale = std::abs(derived[0]);
    const Interval mu1 = Point(og.beta2) / Point(og.beta1), mu2 = Point(og.beta3) / Point(og.beta1);
    const Tri iv = detail::WithinTolerance(boost::numeric::square(mu2) - boost::numeric::square(mu1), tol * scale);
    Check c = SignCheck("observer.Mprime_printed", std::nullopt, "(33)", false, diff, tol * scale - std::abs(diff), iv,
                        "printed M′₁₁ = 2μ₂ + μ₂² = " + G(printed[0]) + " against the derived μ₁² + 2μ₂ = " +
                            G(derived[0]) + " (equal only if μ₁ = μ₂); value = printed − derived");
    c.holds = std::abs(diff) <= tol * scale;
    c.certificate = Compare(c.holds, iv);
    out->push_back(std::move(c));
  }
  {
    out->push_back(SignCheck("observer.c2_pos", std::nullopt, "(33)", false, k.c2, k.c2,
                             Positive(Point(as.xdot2_bound)),
                             "c₂ = M_D‖M′‖/√λ_min(P′₁) with the derived M′ (‖M′‖ = " + G(k.mprime_norm) +
                                 "); Lemma 2 asks c > 0, but c₂ = 0 (M_D = 0) only strengthens (33) to "
                                 "exponential convergence"));
  }
  // Lemma 2 as printed: V̇ ≤ −bV + cV^a < 0 everywhere is impossible for c > 0.
  {
    const std::string where = k.b0 > 0.0 ? "for V ≤ (c₀/b₀)² = " + G((k.c0 / k.b0) * (k.c0 / k.b0))
                                         : "for every V > 0 (b₀ = " + G(k.b0) + " ≤ 0)";
    out->push_back(SignCheck("lemma2.negativity_as_stated", std::nullopt, "Lemma 2, (2)", false, k.c0, -k.c0,
                             Not(Positive(c0)),
                             "as printed Lemma 2 asks −bV + cV^a < 0 for all V ≠ 0; with c₀ = " + G(k.c0) +
                                 " > 0, −b₀V + c₀V^½ ≥ 0 " + where + "; the proof only needs it outside Q₀"));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Controller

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

// ---------------------------------------------------------------------------------------------------------------
// Bounds and simulation

BoundReport MakeBoundReport(const char* id, std::optional<int> dof, const char* lemma, const char* equation,
                            const TimeBound& bound, double printed, const char* note) {
  BoundReport r;
  r.id = id;
  r.dof = dof;
  r.lemma = lemma;
  r.equation = equation;
  r.bound = bound;
  r.printed = printed;
  r.simulation_note = note;
  return r;
}

std::vector<ReducedLoopState> ReducedLoopSpread(double s0, double z0) {
  const double a = std::max(std::abs(s0), 0.1);
  return {{s0, z0}, {a, 0.0}, {-a, 0.0}, {0.1 * a, 0.0}, {0.0, a}, {0.0, -a}, {a, -a}, {-a, a}};
}

double ReducedLoopStep(const DofGains& g, double dt_max) {
  // RK4 is stable for |λ|Δt ≲ 2.8; the linear part of (44) has |λ| ≤ k₂ + √k₄. Keep |λ|Δt ≤ 0.2.
  const double fast = std::max({g.k2 + std::sqrt(std::max(g.k4, 0.0)), g.k1, 1e-12});
  return std::min(dt_max, 0.2 / fast);
}

}  // namespace

bool AllRequiredHold(const std::vector<Check>& checks) noexcept {
  for (const Check& c : checks) {
    if (!c.required) continue;
    if (!c.holds) return false;
    if (c.certificate == Certificate::kDisagree || c.certificate == Certificate::kUndecided) return false;
  }
  return true;
}

bool AllRequiredHoldWithPrefix(const std::vector<Check>& checks, const std::vector<std::string>& prefixes) {
  std::vector<Check> selected;
  for (const Check& c : checks) {
    for (const std::string& p : prefixes) {
      if (c.id.compare(0, p.size(), p) == 0) {
        selected.push_back(c);
        break;
      }
    }
  }
  return AllRequiredHold(selected);
}

const Check* FindCheck(const std::vector<Check>& checks, const std::string& id, std::optional<int> dof) noexcept {
  for (const Check& c : checks) {
    if (c.id == id && (!dof || c.dof == dof)) return &c;
  }
  return nullptr;
}

std::vector<Check> VerifyGains(const control::FstsmcGains& controller, const observer::EshsmoGains& observer,
                               const VerifyOptions& options) {
  std::vector<Check> checks;
  if (options.scope == VerifyScope::kFull) ObserverChecks(observer, options, &checks);
  ControllerChecks(controller, options, &checks);
  return checks;
}

VerifyReport RunVerification(const control::FstsmcGains& controller, const observer::EshsmoGains& observer,
                             const VerifyOptions& options) {
  VerifyReport report;
  report.scope = options.scope;
  report.checks = VerifyGains(controller, observer, options);
  report.all_hold = AllRequiredHold(report.checks);
  const bool full = options.scope == VerifyScope::kFull;
  report.theorem1_hold = full && AllRequiredHoldWithPrefix(report.checks, {"observer.", "lemma2."});
  report.theorem2_hold = AllRequiredHoldWithPrefix(report.checks, {"controller.", "lemma4."});
  const BoundAssumptions& as = options.assumptions;
  const TimeBounds tb = ComputeTimeBounds(controller, observer, as, options.initial);

  if (full) {
    report.bounds.push_back(MakeBoundReport("T0", std::nullopt, "Lemma 2", "(26)", tb.t0, tb.t0_printed,
                                            "e enters Q₀ = {V₀ < (c₀/κ₀)²}; checked against its comparison ODE "
                                            "(tests), not simulated"));
    report.bounds.push_back(MakeBoundReport("T1", std::nullopt, "Lemma 3", "(29)", tb.t1, kNaN,
                                            "e₁ = 0 from Q₀ (the proof's chain); see T1_assumed_e2 for simulation"));
    report.bounds.push_back(MakeBoundReport("T2", std::nullopt, "Lemma 2", "(33)", tb.t2, tb.t2_printed,
                                            "e′ enters Q₂ = {V₂ < (c₂/κ₂)²} after e₁ = 0; simulated with "
                                            "T1_assumed_e2"));

    // Observer error channel (13) with the assumed ē: T₁ (Lemma 3) and T₂ (Lemma 2 on (31)).
    {
      const ObserverConstants k = ComputeObserverConstants(observer, as, kObserverChannels);
      double v1 = 0.0;
      for (int i = 0; i < kObserverChannels; ++i) {
        v1 += k.p11_max * options.initial.observer_e1[i] * options.initial.observer_e1[i];
      }
      BoundReport r = MakeBoundReport("T1_assumed_e2", std::nullopt, "Lemma 3", "(29)",
                                      Lemma3Time(k.b1, k.c1_assumed, 0.5, v1), kNaN, "");
      if (options.simulate_bounds && r.bound.defined()) {
        ObserverChannelOptions o;
        o.e2_bound = as.e2_bound_assumed;
        o.lipschitz = as.lipschitz;
        o.xdot2_amplitude = as.xdot2_bound;
        o.kappa_fraction = as.kappa_fraction;
        const double a = 0.02 * std::max(as.e2_bound_assumed, 1e-3);
        const double b = 0.25 * as.e2_bound_assumed;
        const std::vector<Vector2> spread{Vector2(a, 0.0), Vector2(-a, 0.0), Vector2(a, b), Vector2(-a, -b),
                                          Vector2(2.0 * a, -b), Vector2(-2.0 * a, b)};
        const std::vector<ObserverChannelRun> runs = CompareObserverChannelWithBounds(observer, o, spread);
        r.simulated = true;
        int valid = 0, violated = 0;
        for (const ObserverChannelRun& run : runs) {
          if (!run.e2_assumption_held) continue;
          ++valid;
          if (!(std::isfinite(run.t1_measured) && run.t1_measured <= run.t1_bound)) ++violated;
          r.max_ratio = std::max(r.max_ratio, run.t1_ratio);
          if (std::isfinite(run.t2_bound)) r.max_ratio = std::max(r.max_ratio, run.t2_ratio);
        }
        r.runs = valid;
        r.all_within = valid > 0 && violated == 0;
        r.simulation_note = fmt::format(
            "one channel of (13), f_e1 = L_k e₁, ẋ₂ = M_D sin t, RK4 Δt = {} s; {} of {} runs kept |e₂| ≤ ē on the "
            "reaching phase (the hypothesis) and count; max ratio covers T₁ and, after reaching, T₂",
            G(o.dt), valid, runs.size());
      } else if (options.simulate_bounds) {
        r.simulation_note = "not run: the bound is not defined";
      }
      report.bounds.push_back(std::move(r));
    }
  }

  for (int i = 0; i < kDof; ++i) {
    BoundReport r = MakeBoundReport("T3", i, "Lemma 4 (corrected)", "(53)", tb.t3[i], tb.t3_lemma4_printed[i], "");
    if (options.simulate_bounds && tb.t3[i].defined()) {
      const DofGains g = DofOf(controller, i);
      const ControllerConstants k = ComputeControllerConstants(g, as);
      const double s0 = options.initial.tracking_error_rate[i] + g.c * options.initial.tracking_error[i];
      const double dt = ReducedLoopStep(g, options.reduced_loop_dt);
      const std::vector<ReducedLoopRun> runs =
          CompareReducedLoopWithBound(g, k, as.gamma_dot_bound, ReducedLoopSpread(s0, options.initial.z[i]),
                                      {GammaDotProfile::kZero, GammaDotProfile::kSine}, dt);
      r.simulated = true;
      r.runs = static_cast<int>(runs.size());
      r.all_within = !runs.empty();
      for (const ReducedLoopRun& run : runs) {
        r.all_within = r.all_within && run.within_bound;
        if (std::isfinite(run.ratio)) r.max_ratio = std::max(r.max_ratio, run.ratio);
      }
      r.simulation_note = fmt::format("reduced loop (44), RK4 Δt = {} s, 8 initial states × Γ̇ ∈ {{0, Y sin t}}",
                                      G(dt));
    } else if (options.simulate_bounds) {
      r.simulation_note = "not run: the bound is not defined";
    }
    report.bounds.push_back(std::move(r));
  }
  return report;
}

}  // namespace uuvsmc::verify
