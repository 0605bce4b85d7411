// The observer's checks of docs/verification.md (Theorem 1, Lemmas 1–3: observer.*, lemma2.*). Verdicts on
// quantities rational in the gains are decided exactly (exact_checks.hpp); b₀, c₀ and c₁ (square roots of λ(P)) by
// the outward-rounded interval enclosure, false where it cannot settle them.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <utility>

#include "checks.hpp"
#include "interval.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify::detail {

void ObserverChecks(const observer::EshsmoGains& og, const VerifyOptions& opt, std::vector<Check>* out) {
  const BoundAssumptions& as = opt.assumptions;
  const LyapunovWeights& w = as.weights;
  const double tol = opt.identity_rel_tolerance;
  const ObserverConstants k = ComputeObserverConstants(og, as, kObserverChannels);
  const ExactObserver x = ExactObserverChecks(og, w, as.lipschitz, as.e2_bound_assumed, as.xdot2_bound);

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
    // Routh–Hurwitz of s² + l₁ s + l₂ (each channel; det(sI − Ā) = (s² + l₁s + l₂)¹²): l₁ > 0 and l₂ > 0, exactly.
    out->push_back(ExactCheck("observer.hurwitz", std::nullopt, "(14)", true, CheckKind::kAlways, max_re, -max_re,
                              x.hurwitz, max_re < 0.0,
                              "max Re λ(Ā) of the 24×24 Ā; each channel s² + l₁s + l₂ has roots " + spectrum +
                                  " (12-fold); decided by Routh–Hurwitz (l₁ > 0, l₂ > 0) exactly [Lemma 1]"));
  }
  // Λ ≻ 0 [Paper, Lemma 1]
  {
    const double lmin = std::min(w.lambda1, w.lambda2);
    // Λ is diagonal: D^(−½)ΛD^(−½) = I when Λ ≻ 0 (scaled margin 1); otherwise min λ / max |λ| (≤ 0).
    const double scaled = lmin > 0.0 ? 1.0 : lmin / std::max(std::abs(w.lambda1), std::abs(w.lambda2));
    out->push_back(ExactCheck("observer.Lambda_pd", std::nullopt, "Lemma 1", true, CheckKind::kAlways, lmin, scaled,
                              x.lambda_pd, lmin > 0.0,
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
    out->push_back(ExactCheck("observer.P_lyapunov", std::nullopt, "(15)", true, CheckKind::kIdentity, rel,
                              x.p_lyapunov.margin, x.p_lyapunov, std::isfinite(rel) && rel <= tol,
                              "max|P₍₁₅₎ − P_num| / max|P_num| with P_num from the Kronecker solve of ĀᵀP + PĀ = −Λ "
                              "(floating residual of (15): max|ĀᵀP + PĀ + Λ| / max|Λ| = " + G(residual) +
                                  "); decided by the exact rational residual of (15) on the 2×2 channel block (0 or "
                                  "not); margin −max|R|/max|Λ| of that residual"));
  }
  // P ≻ 0 [Paper, Eq. (15), Lemma 1]
  {
    const Matrix24 p15 = PClosedForm(og, w);
    const double pmin = Eigenvalues<24>(p15)[0];
    const Matrix2 pch = PChannel(og, w);
    out->push_back(ExactCheck("observer.P_pd", std::nullopt, "(15)", true, CheckKind::kAlways, pmin,
                              ScaledMargin<2>(pch), x.p_pd, pmin > 0.0,
                              "λ_min of the 24×24 P of (15) (= P_ch ⊗ I₁₂, P_ch eigenvalues " +
                                  Spectrum(Eigenvalues<2>(pch)) +
                                  "); decided by exact LDLᵀ of P_ch; margin λ_min(D^(−½)P_chD^(−½))"));
  }
  const IntervalMatrix<2> pi = detail::IntervalPChannel(og, w);
  const std::array<Interval, 2> pe = detail::Eigenvalues2(pi);
  const Interval lk = Point(as.lipschitz);
  const Interval lam_min = Point(std::min(w.lambda1, w.lambda2));
  const Interval n = Point(static_cast<double>(kObserverChannels));
  // b₀ > 0 feasible [Paper, Eq. (26)]
  const Interval b0 = formulas::B0(lam_min, pe[1], lk);
  {
    const Tri iv = Positive(b0);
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
    const Tri iv = Positive(formulas::B0AsPrinted(lam_min, pf, pe[1], lk));
    out->push_back(SignCheck("observer.b0_pos_as_printed", std::nullopt, "(26)", false, k.b0_as_printed,
                             k.b0_as_printed, iv,
                             "b₀ as printed: L_k (not L_k²) in (21)–(22) and the Frobenius ‖P‖_F = " + G(k.p_frobenius) +
                                 " of the 24×24 P; best ε = ‖P‖_F/√L_k"));
  }
  // ‖B̄₁‖ bound and c₀ [Paper, Eqs. (24), (26)] in intervals
  const Interval b1n = formulas::B1NormBound(pi[0][1], pi[1][1], Point(og.beta1), Point(og.beta2), Point(og.beta3),
                                             Point(as.sgn_integral_bound), n);
  const Interval c0 = formulas::C0(Point(as.xdot2_bound), pe[1], b1n, pe[0]);
  {
    out->push_back(SignCheck("observer.c0_pos", std::nullopt, "(26)", true, k.c0, k.c0, Positive(c0),
                             "c₀ = (2M_D‖P‖ + ‖B̄₁‖)/√λ_min(P), M_D = " + G(as.xdot2_bound) + ", ‖B̄₁‖ ≤ " + G(k.b1_norm) +
                                 " from |sgn| ≤ 1 and |∫sgn(e₁)| ≤ W = " + G(as.sgn_integral_bound) +
                                 " s [Lemma 2: c > 0]",
                             CheckKind::kAlways));
  }
  // b₁ > 0 feasible [Paper, Eq. (29)]
  {
    out->push_back(ExactCheck("observer.b1_pos", std::nullopt, "(29)", true, CheckKind::kCondition, k.b1,
                              x.b1_pos.margin, x.b1_pos, k.b1 > 0.0,
                              "b₁ = (2l₁λ_min(P₁₁) − 2‖P₁₁‖L_k)/λ_max(P₁₁) = 2(l₁ − L_k) with the best ε₁ (P₁₁ = p₁₁I); "
                              "L_k = " + G(as.lipschitz) + "; decided exactly; margin (l₁ − L_k)/(l₁ + L_k) [Lemma 3: b > 0]"));
  }
  // c₁ > 0 with ē from Q₀ [Paper, Eq. (29)]
  if (std::isnan(k.e_bar)) {
    out->push_back(UndefinedCheck("observer.c1_pos", std::nullopt, "(29)", true,
                                  "not defined: ē = (c₀/κ₀)/√λ_min(P) comes from Q₀ of (26), which needs b₀ > 0 "
                                  "(b₀ = " + G(k.b0) + ") [Lemma 3: c > 0]"));
  } else {
    const Interval kappa0 = formulas::Kappa(Point(as.kappa_fraction), b0);
    const Interval ebar = formulas::EBar(c0, kappa0, pe[0]);
    const Tri iv = Positive(Point(og.beta1) - ebar);  // c₁ = 2√p₁₁(β₁ − ē) for P₁₁ = p₁₁I
    out->push_back(SignCheck("observer.c1_pos", std::nullopt, "(29)", true, k.c1, k.c1, iv,
                             "c₁ = (2β₁λ_min(P₁₁) − 2ē‖P₁₁‖)/√λ_max(P₁₁) with ē = (c₀/κ₀)/√λ_min(P) = " + G(k.e_bar) +
                                 " from Q₀, κ₀ = " + G(as.kappa_fraction) + "·b₀; needs β₁ = " + G(og.beta1) +
                                 " > ē, impossible for any gains: ē > √12 β₁λ_max(P)/λ_min(P) [Lemma 3: c > 0]"));
  }
  {
    out->push_back(ExactCheck("observer.c1_pos_assumed_e2", std::nullopt, "(29)", false, CheckKind::kCondition,
                              k.c1_assumed, x.c1_assumed.margin, x.c1_assumed, k.c1_assumed > 0.0,
                              "c₁ with an assumed ē = " + G(as.e2_bound_assumed) +
                                  " ≥ ‖e₂‖ (not established by the proof; the largest |e₂(0)| of scenario 2, "
                                  "docs/equations.md §5.2): needs β₁ > ē, decided exactly; margin (β₁ − ē)/(β₁ + ē)"));
  }
  // P′₁, P′₂ [Paper, Eqs. (32)–(33)]
  {
    const Matrix2 p1 = P1Prime(k.mu1, k.mu2);
    const Vector2 ev = Eigenvalues<2>(p1);
    out->push_back(ExactCheck("observer.P1prime_pd", std::nullopt, "(32)", true, CheckKind::kAlways, ev[0],
                              ScaledMargin<2>(p1), x.p1prime_pd, ev[0] > 0.0,
                              "λ_min(P′₁), μ₁ = β₂/β₁ = " + G(k.mu1) + ", μ₂ = β₃/β₁ = " + G(k.mu2) + "; eigenvalues " +
                                  Spectrum(ev) + " (I₁₂ blocks, not I₆: docs/equations.md §7.3); decided by exact LDLᵀ"));
  }
  {
    const Matrix2 p2 = P2Prime(k.mu1, k.mu2);
    const Vector2 ev = Eigenvalues<2>(p2);
    out->push_back(ExactCheck("observer.P2prime_pd", std::nullopt, "(33)", true, CheckKind::kAlways, ev[0],
                              ScaledMargin<2>(p2), x.p2prime_pd, ev[0] > 0.0,
                              "λ_min(P′₂) as printed; eigenvalues " + Spectrum(ev) +
                                  "; det P′₂ = μ₁²μ₂; decided by exact LDLᵀ"));
  }
  {
    const Matrix2 a = APrime(k.mu1, k.mu2), p1 = P1Prime(k.mu1, k.mu2), p2 = P2Prime(k.mu1, k.mu2);
    const double scale = p2.cwiseAbs().maxCoeff();
    const double r = (a.transpose() * p1 + p1 * a + p2).cwiseAbs().maxCoeff() / scale;
    out->push_back(ExactCheck("observer.P2prime_identity", std::nullopt, "(33)", true, CheckKind::kIdentity, r,
                              x.p2prime_identity.margin, x.p2prime_identity, std::isfinite(r) && r <= tol,
                              "max|A′ᵀP′₁ + P′₁A′ + P′₂| / max|P′₂| in floating point for the printed P′₁, P′₂ and A′ "
                              "of (31); decided by the exact rational residual (0 or not); margin −max|R|/max|P′₂| "
                              "of that residual"));
  }
  {
    const RowVector2 printed = MPrimePrinted(k.mu1, k.mu2), derived = MPrimeDerived(k.mu1, k.mu2);
    const double diff = formulas::MPrimePrintedMinusDerived(k.mu1, k.mu2);  // = μ₂² − μ₁²
    const double scale = std::abs(derived[0]);
    out->push_back(ExactCheck("observer.Mprime_printed", std::nullopt, "(33)", false, CheckKind::kCondition, diff,
                              x.mprime_printed.margin, x.mprime_printed, std::abs(diff) <= tol * scale,
                              "printed M′₁₁ = 2μ₂ + μ₂² = " + G(printed[0]) + " against the derived μ₁² + 2μ₂ = " +
                                  G(derived[0]) + " (equal only if μ₁ = μ₂); value = printed − derived; decided "
                                  "exactly; margin −|printed − derived|/(|printed| + |derived|)"));
  }
  {
    out->push_back(ExactCheck("observer.c2_pos", std::nullopt, "(33)", false, CheckKind::kCondition, k.c2, k.c2,
                              x.c2_pos, k.c2 > 0.0,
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

}  // namespace uuvsmc::verify::detail
