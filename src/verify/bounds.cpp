#include "uuvsmc/verify/bounds.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TimeBound Defined(double t) { return TimeBound{t, ""}; }
TimeBound NotDefined(const std::string& why) { return TimeBound{std::nullopt, "not defined: " + why}; }

std::string G(double x) { return fmt::format("{:.6g}", x); }

bool Finite(double x) noexcept { return std::isfinite(x); }

/// Sorted eigenvalues of a symmetric fixed-size matrix; NaN if an entry is not finite.
template <int N>
Eigen::Matrix<double, N, 1> SymmetricEigenvalues(const Eigen::Matrix<double, N, N>& a) {
  if (!a.allFinite()) return Eigen::Matrix<double, N, 1>::Constant(kNaN);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> solver(a, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();  // ascending
}

}  // namespace

TimeBound Lemma2Time(double b, double c, double kappa, double v0) {
  if (!(Finite(b) && b > 0.0)) return NotDefined("Lemma 2 needs b > 0 (b = " + G(b) + ")");
  if (!(Finite(c) && c > 0.0)) return NotDefined("Lemma 2 needs c > 0 (c = " + G(c) + ")");
  if (!(kappa > 0.0 && kappa < b)) return NotDefined("Lemma 2 needs κ ∈ (0, b) (κ = " + G(kappa) + ")");
  if (!(Finite(v0) && v0 >= 0.0)) return NotDefined("V(0) = " + G(v0) + " is not a finite V ≥ 0");
  const double w0 = std::sqrt(v0);
  const double target = c / kappa;
  if (w0 <= target) return Defined(0.0);  // already in Q = {V^½ < c/κ}
  // docs/equations.md §7.2: T ≤ (2/b) ln[(b V₀^½ − c)/(b c/κ − c)]
  return Defined(2.0 / b * std::log((b * w0 - c) / (b * c / kappa - c)));
}

double Lemma2TimePrinted(double b, double c, double kappa, double v0) noexcept {
  // [Paper, after Eq. (26)], as printed (V₀ in place of V₀^½)
  const double arg = (b * v0 - c) / (b * c / kappa - c);
  if (!(b > 0.0 && arg > 0.0)) return kNaN;
  return 2.0 / b * std::log(arg);
}

TimeBound Lemma3Time(double b, double c, double a, double v0) {
  if (!(Finite(b) && b > 0.0)) return NotDefined("Lemma 3 needs b > 0 (b = " + G(b) + ")");
  if (!(Finite(c) && c > 0.0)) return NotDefined("Lemma 3 needs c > 0 (c = " + G(c) + ")");
  if (!(a > 0.0 && a < 1.0)) return NotDefined("Lemma 3 needs 0 < a < 1 (a = " + G(a) + ")");
  if (!(Finite(v0) && v0 >= 0.0)) return NotDefined("V(0) = " + G(v0) + " is not a finite V ≥ 0");
  // [Paper, Lemma 3]: T ≤ ln(1 + (b/c) V₀^(1−a)) / (b(1−a))
  return Defined(std::log1p(b / c * std::pow(v0, 1.0 - a)) / (b * (1.0 - a)));
}

bool InLemma4Region(double v, double a, double d, double kappa1, double kappa2) noexcept {
  if (v <= 0.0) return d > 0.0;  // a > ½: the left side vanishes at V = 0
  return kappa1 * std::pow(v, a - 0.5) + kappa2 * std::sqrt(v) < d;  // [Paper, Lemma 4]
}

TimeBound Lemma4Time(double b, double c, double d, double a, double kappa1, double kappa2, double v0) {
  if (!(Finite(b) && b > 0.0)) return NotDefined("Lemma 4 needs b > 0 (b = " + G(b) + ")");
  if (!(Finite(c) && c > 0.0)) return NotDefined("Lemma 4 needs c > 0 (c = " + G(c) + ")");
  if (!(Finite(d) && d >= 0.0)) return NotDefined("Lemma 4 needs d ≥ 0 (d = " + G(d) + ")");
  if (!(a > 0.5 && a < 1.0)) {
    return NotDefined("Lemma 4 (corrected) needs ½ < a < 1 (a = " + G(a) + "); printed 0 < a < ½");
  }
  const bool open_kappa = d > 0.0;  // with d = 0, Q is empty and κ = 0 gives Lemma 3's time to V = 0
  if (!((open_kappa ? kappa1 > 0.0 : kappa1 >= 0.0) && kappa1 < b)) {
    return NotDefined("Lemma 4 needs κ₁ ∈ (0, b) (κ₁ = " + G(kappa1) + ")");
  }
  if (!((open_kappa ? kappa2 > 0.0 : kappa2 >= 0.0) && kappa2 < c)) {
    return NotDefined("Lemma 4 needs κ₂ ∈ (0, c) (κ₂ = " + G(kappa2) + ")");
  }
  if (!(Finite(v0) && v0 >= 0.0)) return NotDefined("V(0) = " + G(v0) + " is not a finite V ≥ 0");
  if (d > 0.0 && InLemma4Region(v0, a, d, kappa1, kappa2)) return Defined(0.0);
  // docs/equations.md §7.6: T ≤ ln[((c−κ₂)V₀^(1−a) + b − κ₁)/(b − κ₁)] / ((c−κ₂)(1−a))
  return Defined(formulas::Lemma4Time(b, c, a, kappa1, kappa2, v0));
}

double Lemma4TimePrinted(double b, double c, double a, double kappa1, double kappa2, double v0) noexcept {
  if (!(c - kappa2 > 0.0 && b - kappa1 > 0.0 && v0 >= 0.0)) return kNaN;
  // [Paper, Lemma 4], as printed: 1/(c−κ₂)^(1−a) in place of 1/((c−κ₂)(1−a))
  return formulas::Lemma4TimePrinted(b, c, a, kappa1, kappa2, v0);
}

ObserverConstants ComputeObserverConstants(const observer::EshsmoGains& gains, const BoundAssumptions& as,
                                           int channels) {
  ObserverConstants k;
  const double n = static_cast<double>(channels);
  const Matrix2 p = PChannel(gains, as.weights);
  const Vector2 pe = SymmetricEigenvalues<2>(p);
  k.lambda_min_lambda = std::min(as.weights.lambda1, as.weights.lambda2);
  k.p_min = pe[0];
  k.p_max = pe[1];  // P = P_ch ⊗ I: same spectrum, ‖P‖₂ = λ_max
  k.p_frobenius = std::sqrt(n) * p.norm();
  const double lk = as.lipschitz;
  // (22) with the corrected L_k² of (21), ε = ‖P‖/L_k: (1/ε)‖P‖² + εL_k² = 2‖P‖L_k  [Paper, Eq. (26)]
  k.b0 = formulas::B0(k.lambda_min_lambda, k.p_max, lk);
  // as printed: ‖P‖_F and L_k: min over ε of (1/ε)‖P‖_F² + εL_k = 2‖P‖_F √L_k
  k.b0_as_printed = formulas::B0AsPrinted(k.lambda_min_lambda, k.p_frobenius, k.p_max, lk);
  // ‖B̄₁‖ of (24): per channel |·| ≤ (2|p₁₂|(β₂ + β₃W), 2|p₁₂|β₁ + 2|p₂₂|(β₂ + β₃W)), stacked over channels.
  k.b1_norm = formulas::B1NormBound(p(0, 1), p(1, 1), gains.beta1, gains.beta2, gains.beta3, as.sgn_integral_bound, n);
  k.c0 = formulas::C0(as.xdot2_bound, k.p_max, k.b1_norm, k.p_min);  // [Paper, Eq. (26)]
  if (k.b0 > 0.0 && k.p_min > 0.0) {
    k.kappa0 = formulas::Kappa(as.kappa_fraction, k.b0);
    k.e_bar = formulas::EBar(k.c0, k.kappa0, k.p_min);  // [Paper, after Eq. (26)]
  } else {
    k.kappa0 = kNaN;
    k.e_bar = kNaN;
  }
  k.p11_min = p(0, 0);  // P₁₁ = p₁₁ I₁₂
  k.p11_max = p(0, 0);
  // [Paper, Eq. (29)] with ε₁ = ‖P₁₁‖/L_k and L_k²
  k.b1 = (2.0 * gains.l1 * k.p11_min - 2.0 * k.p11_max * lk) / k.p11_max;
  k.c1 = 2.0 * (gains.beta1 * k.p11_min - k.e_bar * k.p11_max) / std::sqrt(k.p11_max);
  k.c1_assumed = 2.0 * (gains.beta1 * k.p11_min - as.e2_bound_assumed * k.p11_max) / std::sqrt(k.p11_max);
  k.mu1 = Mu1(gains);
  k.mu2 = Mu2(gains);
  const Vector2 p1e = SymmetricEigenvalues<2>(P1Prime(k.mu1, k.mu2));
  const Vector2 p2e = SymmetricEigenvalues<2>(P2Prime(k.mu1, k.mu2));
  k.p1prime_min = p1e[0];
  k.p1prime_max = p1e[1];
  k.p2prime_min = p2e[0];
  k.mprime_norm = MPrimeDerived(k.mu1, k.mu2).norm();  // ‖[aI, bI]‖₂ = √(a² + b²)
  k.b2 = k.p2prime_min / k.p1prime_max;                                 // [Paper, Eq. (33)]
  k.c2 = as.xdot2_bound * k.mprime_norm / std::sqrt(k.p1prime_min);     // [Paper, Eq. (33)], corrected M′
  k.kappa2 = formulas::Kappa(as.kappa_fraction, k.b2);
  return k;
}

ControllerConstants ComputeControllerConstants(const DofGains& g, const BoundAssumptions& as) {
  ControllerConstants k;
  k.a3 = Lemma4Exponent(g.m);
  const Vector3 pe = SymmetricEigenvalues<3>(Pi(g));
  k.pi_min = pe[0];
  k.pi_max = pe[2];
  k.pi1_min = SymmetricEigenvalues<3>(Pi1(g))[0];
  k.pi2_min = SymmetricEigenvalues<3>(Pi2(g))[0];
  k.zeta_norm = Zeta(g).norm();
  if (k.pi_min > 0.0) {
    // Corrected (50)–(53): per DOF ‖ξ‖ ≥ |s|^((m−1)/m) = Ω^(−(m−1)), so Ω ≥ (λ_min(Π)/V)^(1/(2m−2)).
    k.b3 = formulas::B3(k.pi_min, k.pi1_min, k.pi_max, g.m);
    k.d3 = formulas::D3(as.gamma_dot_bound, k.zeta_norm, k.pi_min);  // [Paper, after Eq. (53)]
  } else {
    k.b3 = kNaN;
    k.d3 = kNaN;
  }
  k.c3 = formulas::C3(k.pi2_min, k.pi_max);  // [Paper, after Eq. (53)]
  k.kappa31 = formulas::Kappa(as.kappa_fraction, k.b3);
  k.kappa32 = formulas::Kappa(as.kappa_fraction, k.c3);
  return k;
}

TimeBounds ComputeTimeBounds(const control::FstsmcGains& controller, const observer::EshsmoGains& observer,
                             const BoundAssumptions& as, const InitialStates& initial) {
  TimeBounds out;
  const ObserverConstants k = ComputeObserverConstants(observer, as, kObserverChannels);
  const Matrix2 p = PChannel(observer, as.weights);
  const double n = static_cast<double>(kObserverChannels);

  // T₀: Lemma 2 on (26) from V₀(e(0)).
  double v0 = 0.0;
  for (int i = 0; i < kObserverChannels; ++i) {
    const Vector2 e(initial.observer_e1[i], initial.observer_e2[i]);
    v0 += e.dot(p * e);
  }
  if (!(k.b0 > 0.0)) {
    out.t0 = NotDefined("b₀ = " + G(k.b0) + " ≤ 0: λ_min(Λ) = " + G(k.lambda_min_lambda) + " ≤ 2‖P‖L_k = " +
                        G(2.0 * k.p_max * as.lipschitz) + " (Lemma 2 needs b > 0)");
  } else {
    out.t0 = Lemma2Time(k.b0, k.c0, k.kappa0, v0);
  }
  out.t0_printed = k.b0 > 0.0 ? Lemma2TimePrinted(k.b0, k.c0, k.kappa0, v0) : kNaN;

  // T₁: Lemma 3 on (29), from V₁ at T₀.
  if (!out.t0.defined()) {
    out.t1 = NotDefined("T₁ starts in Q₀ of (26), whose ē needs T₀, which is not defined");
  } else if (!(k.b1 > 0.0)) {
    out.t1 = NotDefined("b₁ = " + G(k.b1) + " ≤ 0: l₁ ≤ L_k (Lemma 3 needs b > 0)");
  } else if (!(k.c1 > 0.0)) {
    out.t1 = NotDefined("c₁ = " + G(k.c1) + " ≤ 0: β₁ = " + G(observer.beta1) + " ≤ ē = " + G(k.e_bar) +
                        " (Lemma 3 needs c > 0)");
  } else {
    double v1 = 0.0;
    if (*out.t0.value == 0.0) {
      for (int i = 0; i < kObserverChannels; ++i) v1 += p(0, 0) * initial.observer_e1[i] * initial.observer_e1[i];
    } else {
      v1 = k.p11_max * k.e_bar * k.e_bar;  // ‖e₁‖ ≤ ‖e‖ < ē in Q₀
    }
    out.t1 = Lemma3Time(k.b1, k.c1, 0.5, v1);
  }

  // T₂: Lemma 2 on (33), from V₂ at T₀ + T₁.
  if (!out.t1.defined()) {
    out.t2 = NotDefined("T₂ starts when e₁ = 0, which needs T₁, which is not defined");
    out.t2_printed = kNaN;
  } else {
    double v2 = 0.0;
    const Matrix2 p1 = P1Prime(k.mu1, k.mu2);
    if (*out.t0.value == 0.0 && *out.t1.value == 0.0) {
      for (int i = 0; i < kObserverChannels; ++i) {
        const Vector2 e(initial.observer_e2[i], 0.0);  // e₃ = −β₃∫sgn(e₁) = 0 at t = 0
        v2 += e.dot(p1 * e);
      }
    } else {
      v2 = k.p1prime_max * (k.e_bar * k.e_bar + n * observer.beta3 * observer.beta3 * as.sgn_integral_bound *
                                                     as.sgn_integral_bound);
    }
    out.t2 = Lemma2Time(k.b2, k.c2, k.kappa2, v2);
    out.t2_printed = Lemma2TimePrinted(k.b2, k.c2, k.kappa2, v2);
  }

  // T₃: Lemma 4 (corrected) on (53), per DOF.
  for (int i = 0; i < kDof; ++i) {
    const DofGains g = DofOf(controller, i);
    const ControllerConstants c = ComputeControllerConstants(g, as);
    const double s0 = initial.tracking_error_rate[i] + g.c * initial.tracking_error[i];  // [Paper, Eq. (36)]
    const double v = LyapunovV(g, s0, initial.z[i]);
    if (!(c.pi_min > 0.0)) {
      out.t3[i] = NotDefined("Π is not positive definite (λ_min = " + G(c.pi_min) + "), so V of (45) is not a "
                             "Lyapunov function");
    } else if (!(c.pi1_min > 0.0)) {
      out.t3[i] = NotDefined("b₃ ≤ 0: Π₁ is not positive definite (λ_min(Π₁) = " + G(c.pi1_min) + ")");
    } else if (!(c.pi2_min > 0.0)) {
      out.t3[i] = NotDefined("c₃ ≤ 0: Π₂ is not positive definite (λ_min(Π₂) = " + G(c.pi2_min) + ")");
    } else {
      out.t3[i] = Lemma4Time(c.b3, c.c3, c.d3, c.a3, c.kappa31, c.kappa32, v);
    }
    out.t3_lemma4_printed[i] = Lemma4TimePrinted(c.b3, c.c3, c.a3, c.kappa31, c.kappa32, v);
  }
  return out;
}

}  // namespace uuvsmc::verify
