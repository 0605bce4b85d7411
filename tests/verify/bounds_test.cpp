// Convergence-time bounds of Lemmas 2–4 (bounds.hpp) against the closed-form solutions of their comparison ODEs,
// written out here, and against an RK4 integration of those ODEs; the constants b₀ … d₃ against hand values;
// and the chained T₀ … T₃ of ComputeTimeBounds, defined only where the hypotheses hold.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "verify_test_helpers.hpp"

namespace {

using namespace uuvsmc::verify;

constexpr double kClosedFormTol = 1e-12;  // relative: closed forms evaluated twice in double
// RK4 at 1e5 steps over the horizon: the hitting time is resolved to one step plus O(h⁴) error.
constexpr int kRk4Steps = 100000;

/// First time the scalar ODE ẏ = f(y) from y0 reaches y ≤ target, by RK4 with n steps over [0, horizon]; linear
/// interpolation inside the step. NaN if not reached.
double HittingTime(const std::function<double(double)>& f, double y0, double target, double horizon, int n) {
  const double h = horizon / n;
  double y = y0;
  for (int k = 0; k < n; ++k) {
    const double k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    const double next = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (next <= target) return (k + (y - target) / (y - next)) * h;
    y = next;
  }
  return std::nan("");
}

bool StartsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_bounds)

BOOST_AUTO_TEST_CASE(lemma2_against_its_comparison_ode) {
  // V̇ = −bV + cV^½; W = V^½ solves Ẇ = −(b/2)W + c/2: W(t) = c/b + (W₀ − c/b)e^(−bt/2).
  const double cases[][4] = {{0.5, 0.2, 0.25, 9.0}, {2.0, 1.5, 0.5, 100.0}, {0.01, 3.0, 0.005, 1e6}};
  for (const auto& s : cases) {
    const double b = s[0], c = s[1], kappa = s[2], v0 = s[3];
    const TimeBound t = Lemma2Time(b, c, kappa, v0);
    BOOST_TEST_REQUIRE(t.defined());
    const double w0 = std::sqrt(v0);
    const double w_at_t = c / b + (w0 - c / b) * std::exp(-b * *t.value / 2.0);
    BOOST_TEST(std::abs(w_at_t - c / kappa) <= kClosedFormTol * (c / kappa));
    // The same time from integrating V̇ = −bV + cV^½ itself (not W).
    const double t_rk4 = HittingTime([&](double v) { return -b * v + c * std::sqrt(std::max(v, 0.0)); }, v0,
                                     (c / kappa) * (c / kappa), 2.0 * *t.value, kRk4Steps);
    BOOST_TEST(std::abs(t_rk4 - *t.value) <= 1e-6 * *t.value);
    // The printed formula (V₀ where V₀^½ belongs) is a different number.
    BOOST_TEST(std::abs(Lemma2TimePrinted(b, c, kappa, v0) - *t.value) > 1e-3 * *t.value);
  }
  // Inside Q = {V^½ < c/κ} the time is 0; hypotheses that fail give a reason.
  BOOST_TEST(*Lemma2Time(1.0, 1.0, 0.5, 3.9).value == 0.0);
  BOOST_TEST(!Lemma2Time(-1.0, 1.0, 0.5, 10.0).defined());
  BOOST_TEST(StartsWith(Lemma2Time(-1.0, 1.0, 0.5, 10.0).reason, "not defined: Lemma 2 needs b > 0"));
  BOOST_TEST(!Lemma2Time(1.0, 0.0, 0.5, 10.0).defined());
  BOOST_TEST(!Lemma2Time(1.0, 1.0, 1.0, 10.0).defined());  // κ must lie in (0, b)
}

BOOST_AUTO_TEST_CASE(lemma3_against_its_comparison_ode) {
  // V̇ = −bV − cV^a; Z = V^(1−a): Z(t) = (Z₀ + c/b)e^(−(1−a)bt) − c/b reaches 0 at T.
  const double cases[][4] = {{0.5, 0.2, 0.5, 9.0}, {2.0, 1.5, 0.75, 100.0}, {0.01, 3.0, 0.25, 1e6}};
  for (const auto& s : cases) {
    const double b = s[0], c = s[1], a = s[2], v0 = s[3];
    const TimeBound t = Lemma3Time(b, c, a, v0);
    BOOST_TEST_REQUIRE(t.defined());
    const double z0 = std::pow(v0, 1.0 - a);
    const double z_at_t = (z0 + c / b) * std::exp(-(1.0 - a) * b * *t.value) - c / b;
    BOOST_TEST(std::abs(z_at_t) <= kClosedFormTol * (z0 + c / b));
    // V(t) from integration hits 0 at T: the RK4 solution falls to 1e-12·V₀ no later than T and not much earlier.
    const double t_rk4 = HittingTime([&](double v) { return v > 0.0 ? -b * v - c * std::pow(v, a) : 0.0; }, v0,
                                     1e-12 * v0, 1.5 * *t.value, kRk4Steps);
    BOOST_TEST(t_rk4 <= *t.value * (1.0 + 1e-4));
    BOOST_TEST(t_rk4 >= *t.value * 0.99);
  }
  BOOST_TEST(!Lemma3Time(1.0, 1.0, 1.0, 1.0).defined());
  BOOST_TEST(!Lemma3Time(1.0, -1.0, 0.5, 1.0).defined());
}

BOOST_AUTO_TEST_CASE(lemma4_against_its_comparison_ode_and_its_printed_forms) {
  // Outside Q: V̇ ≤ −(b−κ₁)V^a − (c−κ₂)V, Lemma 3 with (b, c) → (c−κ₂, b−κ₁).
  const double b = 0.5, c = 0.2, d = 0.05, a = 0.75, k1 = 0.25, k2 = 0.1, v0 = 50.0;
  const TimeBound t = Lemma4Time(b, c, d, a, k1, k2, v0);
  BOOST_TEST_REQUIRE(t.defined());
  const double z0 = std::pow(v0, 1.0 - a), lin = c - k2, pw = b - k1;
  const double z_at_t = (z0 + pw / lin) * std::exp(-(1.0 - a) * lin * *t.value) - pw / lin;
  BOOST_TEST(std::abs(z_at_t) <= kClosedFormTol * (z0 + pw / lin));
  // The worst-case perturbation dV^½ drives V into Q no later than T.
  auto f = [&](double v) { return v > 0.0 ? -b * std::pow(v, a) - c * v + d * std::sqrt(v) : 0.0; };
  const double q_level = [&] {  // the boundary of Q: κ₁V^(a−½) + κ₂V^½ = d, by bisection (increasing in V)
    double lo = 0.0, hi = v0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (k1 * std::pow(mid, a - 0.5) + k2 * std::sqrt(mid) < d ? lo : hi) = mid;
    }
    return lo;
  }();
  BOOST_TEST(InLemma4Region(0.5 * q_level, a, d, k1, k2));
  BOOST_TEST(!InLemma4Region(2.0 * q_level, a, d, k1, k2));
  const double t_rk4 = HittingTime(f, v0, q_level, *t.value, kRk4Steps);
  BOOST_TEST(t_rk4 <= *t.value);
  // Lemma 4 as printed (0 < a < ½) makes Q exclude a neighbourhood of 0: not defined in the corrected reading.
  BOOST_TEST(!Lemma4Time(b, c, d, 0.4, k1, k2, v0).defined());
  BOOST_TEST(StartsWith(Lemma4Time(b, c, d, 0.4, k1, k2, v0).reason, "not defined: Lemma 4 (corrected) needs ½ < a < 1"));
  // The printed prefactor 1/(c−κ₂)^(1−a) is not 1/((c−κ₂)(1−a)): ratio (c−κ₂)^a (1−a) here.
  const double printed = Lemma4TimePrinted(b, c, a, k1, k2, v0);
  BOOST_TEST(std::abs(printed / *t.value - std::pow(lin, a) * (1.0 - a)) <= 1e-12);
  // d = 0 with κ = 0 is Lemma 3 with (b, c) → (c, b): the time to V = 0.
  BOOST_TEST(std::abs(*Lemma4Time(b, c, 0.0, a, 0.0, 0.0, v0).value - *Lemma3Time(c, b, a, v0).value) <= 1e-14);
  // Already in Q: 0.
  BOOST_TEST(*Lemma4Time(b, c, d, a, k1, k2, 0.5 * q_level).value == 0.0);
}

BOOST_AUTO_TEST_CASE(observer_constants_by_hand) {
  // Paper gains, Λ = I, per-channel P = [0.1 −0.5; −0.5 5.1]; B̄₁ per channel (30, 308) with W = 1.
  BoundAssumptions as;
  const ObserverConstants k = ComputeObserverConstants(uuvsmc::observer::EshsmoGains{}, as, 12);
  const double pmin = 2.6 - std::sqrt(6.5), pmax = 2.6 + std::sqrt(6.5);
  BOOST_TEST(std::abs(k.p_min - pmin) < 1e-14);
  BOOST_TEST(std::abs(k.p_max - pmax) < 1e-13);
  BOOST_TEST(std::abs(k.b1_norm - std::sqrt(12.0 * (900.0 + 308.0 * 308.0))) < 1e-10);
  BOOST_TEST(std::abs(k.b1 - 2.0 * (10.0 - as.lipschitz)) < 1e-13);
  BOOST_TEST(std::isnan(k.e_bar));  // b₀ < 0
  BOOST_TEST(std::abs(k.b2 - (530.0 - std::sqrt(280400.0)) / (28.0 + std::sqrt(754.0))) < 1e-10);
  // One channel: ‖B̄₁‖ loses the √12.
  const ObserverConstants k1 = ComputeObserverConstants(uuvsmc::observer::EshsmoGains{}, as, 1);
  BOOST_TEST(std::abs(k1.b1_norm - std::sqrt(900.0 + 308.0 * 308.0)) < 1e-10);
}

BOOST_AUTO_TEST_CASE(controller_constants_by_hand) {
  // m = 3, K₁ = K₂ = K₃ = 1, K₄ = 10: Π₁ ≻ 0 (9·10 > 13.5 + 25).
  const DofGains g{3.0, 1.0, 1.0, 1.0, 10.0, 1.0};
  BoundAssumptions as;
  const ControllerConstants k = ComputeControllerConstants(g, as);
  const auto pe = uuvsmc_verify_test::SymmetricEigenvalues3(uuvsmc_verify_test::HandPi(3.0, 1.0, 1.0, 1.0, 10.0));
  const double pi1 = uuvsmc_verify_test::SymmetricEigenvalues3(uuvsmc_verify_test::HandPi1(3.0, 1.0, 1.0, 1.0, 10.0))[0];
  const double pi2 = uuvsmc_verify_test::SymmetricEigenvalues3(uuvsmc_verify_test::HandPi2(3.0, 1.0, 1.0, 1.0, 10.0))[0];
  BOOST_TEST(k.a3 == 0.75);
  BOOST_TEST(std::abs(k.b3 - std::pow(pe[0], 0.25) * pi1 / pe[2]) < 1e-12);
  BOOST_TEST(std::abs(k.c3 - pi2 / pe[2]) < 1e-12);
  BOOST_TEST(std::abs(k.d3 - as.gamma_dot_bound * std::sqrt(6.0) / std::sqrt(pe[0])) < 1e-12);
  BOOST_TEST(std::abs(k.kappa31 - 0.5 * k.b3) < 1e-15);
}

BOOST_AUTO_TEST_CASE(chained_bounds_are_not_defined_for_the_paper_gains) {
  const TimeBounds tb = ComputeTimeBounds(uuvsmc::control::FstsmcGains{}, uuvsmc::observer::EshsmoGains{},
                                          BoundAssumptions{}, InitialStates{});
  BOOST_TEST(!tb.t0.defined());
  BOOST_TEST(tb.t0.reason.find("b₀") != std::string::npos);
  BOOST_TEST(!tb.t1.defined());
  BOOST_TEST(!tb.t2.defined());
  for (int i = 0; i < 6; ++i) {
    BOOST_TEST(!tb.t3[i].defined());
    BOOST_TEST(tb.t3[i].reason.find("Π₁") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(chained_bounds_where_the_hypotheses_hold) {
  // L_k = 0.05 < 1 makes b₀ > 0 (the only way, see checks_test); T₀ is then defined, T₁ is not (c₁ < 0 always).
  BoundAssumptions as;
  as.lipschitz = 0.05;
  InitialStates init;
  init.observer_e2.setConstant(1e5);  // V₀^½ ≈ 7.8e5 > c₀/κ₀ ≈ 1.0e5: outside Q₀, so T₀ > 0
  const uuvsmc::observer::EshsmoGains og;
  const TimeBounds tb = ComputeTimeBounds(uuvsmc::control::FstsmcGains{}, og, as, init);
  BOOST_TEST_REQUIRE(tb.t0.defined());
  const ObserverConstants k = ComputeObserverConstants(og, as, 12);
  const double v0 = 12.0 * 5.1 * 1e10;  // e₁ = 0: V₀ = Σ p₂₂ e₂² over 12 channels
  BOOST_TEST(*tb.t0.value > 0.0);
  BOOST_TEST(std::abs(*tb.t0.value - 2.0 / k.b0 * std::log((k.b0 * std::sqrt(v0) - k.c0) / (k.b0 * k.c0 / k.kappa0 - k.c0))) <
             1e-9 * *tb.t0.value);
  BOOST_TEST(!tb.t1.defined());
  BOOST_TEST(tb.t1.reason.find("c₁") != std::string::npos);
  // T₃ for gains with Π₁ ≻ 0, from s(0) = ė(0) + C e(0) of scenario 1 (x: −0.25 − 5 = −5.25), z(0) = 0.
  uuvsmc::control::FstsmcGains cg;
  cg.K1.setConstant(1.0);
  cg.K2.setConstant(1.0);
  cg.K3.setConstant(1.0);
  cg.K4.setConstant(10.0);
  const TimeBounds tc = ComputeTimeBounds(cg, og, as, InitialStates{});
  const DofGains g = DofOf(cg, 0);
  const ControllerConstants kc = ComputeControllerConstants(g, as);
  const double v = LyapunovV(g, -5.25, 0.0);
  BOOST_TEST_REQUIRE(tc.t3[0].defined());
  const double expected = std::log(((kc.c3 - kc.kappa32) * std::pow(v, 0.25) + kc.b3 - kc.kappa31) / (kc.b3 - kc.kappa31)) /
                          ((kc.c3 - kc.kappa32) * 0.25);
  BOOST_TEST(std::abs(*tc.t3[0].value - expected) < 1e-10 * expected);
}

BOOST_AUTO_TEST_SUITE_END()
