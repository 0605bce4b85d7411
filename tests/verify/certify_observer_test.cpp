// Theorem 1 in certify mode (verify/certify_observer.hpp, proofs/observer_sliding.md), against independent
// computations: the norms of g against RK4 integration of the free response of (31) with trapezoidal quadrature
// (three root cases) and against values computed by mpmath at 30 digits; the paper's gains proven on paper-s2 with
// a hand-computed margin; a small β₁ refuted, its counterexample replayed on observer::Eshsmo by this file's own
// input and plant (forward-Euler sub-steps, not the library's RK4); the ultimate and peak bounds and GammaDotBound
// against simulated sinusoidal and random bang-bang inputs on several gain sets.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/assumptions.hpp"
#include "uuvsmc/verify/certify_observer.hpp"
#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify {
namespace {

observer::EshsmoGains Gains(double beta1, double beta2, double beta3) {
  observer::EshsmoGains g;
  g.beta1 = beta1;
  g.beta2 = beta2;
  g.beta3 = beta3;
  return g;
}

/// The three root cases: paper (μ = 10, 5: real distinct), μ = 4, 4 (repeated), μ = 1, 4 (complex).
const observer::EshsmoGains kPaper = Gains(2.0, 20.0, 10.0);
const observer::EshsmoGains kRepeated = Gains(1.0, 4.0, 4.0);
const observer::EshsmoGains kComplex = Gains(1.0, 1.0, 4.0);

/// Free response of (31) from (e₂, q) = (1, 0), RK4 at step h up to t_end: ∫|e₂| by the trapezoid rule (with the
/// zero crossings located by linear interpolation), Σ|Δe₂| (the total variation), max |e₂| after t = 0 and
/// max |ė₂|.
struct FreeResponse {
  double l1{0.0};
  double tv{0.0};
  double max_abs{0.0};
  double max_abs_dot{0.0};
};

FreeResponse IntegrateFree(double mu1, double mu2, double h, double t_end) {
  FreeResponse out;
  double e = 1.0;
  double q = 0.0;
  out.max_abs_dot = std::fabs(-mu1 * e - mu2 * q);
  const long n = std::lround(t_end / h);
  for (long k = 0; k < n; ++k) {
    const auto f = [&](double x, double y) { return -mu1 * x - mu2 * y; };
    const double k1 = f(e, q), l1 = e;
    const double k2 = f(e + 0.5 * h * k1, q + 0.5 * h * l1), l2 = e + 0.5 * h * k1;
    const double k3 = f(e + 0.5 * h * k2, q + 0.5 * h * l2), l3 = e + 0.5 * h * k2;
    const double k4 = f(e + h * k3, q + h * l3), l4 = e + h * k3;
    const double e_next = e + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double q_next = q + h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
    if ((e > 0.0) == (e_next > 0.0)) {
      out.l1 += 0.5 * h * std::fabs(e + e_next);
    } else {  // a zero crossing inside the step: two triangles
      const double s = e / (e - e_next);
      out.l1 += 0.5 * h * (s * std::fabs(e) + (1.0 - s) * std::fabs(e_next));
    }
    out.tv += std::fabs(e_next - e);
    e = e_next;
    q = q_next;
    out.max_abs = std::max(out.max_abs, std::fabs(e));
    out.max_abs_dot = std::max(out.max_abs_dot, std::fabs(-mu1 * e - mu2 * q));
  }
  return out;
}

BOOST_AUTO_TEST_CASE(norms_of_g_match_quadrature_in_the_three_root_cases) {
  struct Case {
    observer::EshsmoGains gains;
    RootCase root_case;
    double l1_mpmath;  // closed form and quadrature agree to 30 digits (mpmath, proofs/observer_sliding.md §3)
    double tv_mpmath;
  };
  const std::vector<Case> cases = {
      {kPaper, RootCase::kRealDistinct, 0.178065235497601579573, 1.07926807023204077413},
      {kRepeated, RootCase::kRepeated, 0.367879441171442321596, 1.27067056647322538379},
      {kComplex, RootCase::kComplex, 1.28052503839206143562, 2.82226686152683428559},
  };
  for (const Case& c : cases) {
    const SlidingNorms n = ComputeSlidingNorms(c.gains);
    BOOST_TEST_CONTEXT("beta = " << c.gains.beta1 << ", " << c.gains.beta2 << ", " << c.gains.beta3) {
      BOOST_TEST(n.enclosed);
      BOOST_TEST(static_cast<int>(n.root_case) == static_cast<int>(c.root_case));
      // The enclosure contains the 30-digit value and is tight (a few ulp).
      BOOST_TEST(n.l1_lo <= c.l1_mpmath);
      BOOST_TEST(n.l1_hi >= c.l1_mpmath);
      BOOST_TEST(n.l1_hi - n.l1_lo <= 1e-13 * n.l1_hi);
      BOOST_TEST(n.tv_lo <= c.tv_mpmath);
      BOOST_TEST(n.tv_hi >= c.tv_mpmath);
      BOOST_TEST(n.tv_hi - n.tv_lo <= 1e-13 * n.tv_hi);
      // Against the ODE: RK4 + trapezoid over 40 time constants of the slowest root.
      const double mu1 = c.gains.beta2 / c.gains.beta1;
      const double mu2 = c.gains.beta3 / c.gains.beta1;
      const FreeResponse f = IntegrateFree(mu1, mu2, 2e-4, 40.0 / n.decay_rate);
      BOOST_TEST(std::fabs(f.l1 - n.l1_hi) <= 1e-6 * n.l1_hi);
      BOOST_TEST(std::fabs(f.tv - n.tv_hi) <= 1e-6 * n.tv_hi);
      BOOST_TEST(f.max_abs <= 1.0);                     // |g| ≤ g(0) = 1 (the energy e₂² + μ₂q² decreases)
      BOOST_TEST(f.max_abs_dot <= n.dot_peak_hi);       // sup |ġ| ≤ √(μ₁² + μ₂)
      // The floating-point closed forms of the search agree with the quadrature too.
      BOOST_TEST(std::fabs(ImpulseResponseAbsIntegral(mu1, mu2, 40.0 / n.decay_rate) - f.l1) <= 1e-6 * f.l1);
    }
  }
  // ∫₀ᵗ|g| of the search (closed form over the lobes) at times inside lobes, complex and real roots.
  for (const observer::EshsmoGains& g : {kComplex, kPaper, Gains(1.0, 0.2, 9.0)}) {
    const double mu1 = g.beta2 / g.beta1, mu2 = g.beta3 / g.beta1;
    for (const double t : {0.3, 1.3, 4.7, 9.1, 23.9}) {
      const FreeResponse f = IntegrateFree(mu1, mu2, 1e-4, t);
      BOOST_TEST(ImpulseResponseAbsIntegral(mu1, mu2, t) == f.l1, boost::test_tools::tolerance(2e-6));
    }
  }
  // The decay rates: a = 5 − √20, the repeated root 2, σ = 1/2.
  BOOST_TEST(ComputeSlidingNorms(kPaper).decay_rate == 5.0 - std::sqrt(20.0), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(ComputeSlidingNorms(kRepeated).decay_rate == 2.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(ComputeSlidingNorms(kComplex).decay_rate == 0.5, boost::test_tools::tolerance(1e-15));
}

/// max |e₂| of (31) under u(t) from e₂(0), RK4 at step h (for the split-bound test).
struct ReducedResultForSplit {
  double max_abs{0.0};
};

template <class Input>
ReducedResultForSplit RunReducedForSplit(double mu1, double mu2, double e2_0, const Input& u, double h, double t_end) {
  ReducedResultForSplit out{std::fabs(e2_0)};
  double e = e2_0, q = 0.0;
  const long n = static_cast<long>(t_end / h);
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const auto f = [&](double tt, double x, double y) { return -mu1 * x - mu2 * y + u(tt); };
    const double k1 = f(t, e, q), l1 = e;
    const double k2 = f(t + 0.5 * h, e + 0.5 * h * k1, q + 0.5 * h * l1), l2 = e + 0.5 * h * k1;
    const double k3 = f(t + 0.5 * h, e + 0.5 * h * k2, q + 0.5 * h * l2), l3 = e + 0.5 * h * k2;
    const double k4 = f(t + h, e + h * k3, q + h * l3), l4 = e + h * k3;
    e += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    q += h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
    out.max_abs = std::max(out.max_abs, std::fabs(e));
  }
  return out;
}

BOOST_AUTO_TEST_CASE(paper_gains_are_proven_on_paper_s2_with_the_hand_margin) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const scenario::Scenario& s2 = scenario::FindBuiltinScenario("paper-s2");
  CertifyAssumptions a;
  DeriveObserverAssumptions(vehicle, s2, &a);
  // By hand: v_f = 0.3 sin(0.05t + π/3): δ = 0.015 m/s², e₂(0) = 0.3 sin(π/3) = 0.2598 m/s.
  BOOST_TEST(a.xdot2_bound[0] == 0.015, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(a.e2_initial[0] == 0.3 * std::sin(M_PI / 3.0), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(a.xdot2_bound[2] == 0.0);
  // τ_D,u = 1000 sin(0.05t + π/3 + π/2) sin(0.05t): τ̇ ≤ 1000·0.05, through M_uu; τ_D,u(0) = 0.
  BOOST_TEST(a.xdot2_bound[6] == 50.0 / vehicle.mass_matrix()(0, 0), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a.e2_initial[6] == 0.0, boost::test_tools::tolerance(1e-12));

  Theorem1Options o;
  o.sampling_dts = {1e-3};
  const TheoremReport r = CertifyTheorem1(kPaper, a, o);
  BOOST_TEST(r.id == "theorem1");
  BOOST_TEST(static_cast<int>(r.verdict) == static_cast<int>(Verdict::kProven));
  int sliding = 0;
  for (const Condition& c : r.conditions) {
    BOOST_TEST_CONTEXT(c.id << " channel " << c.channel.value_or(-1)) {
      BOOST_TEST(static_cast<int>(c.verdict) == static_cast<int>(Verdict::kProven));
      BOOST_TEST(c.certificate.has_value());
      if (c.id != "theorem1.sliding_invariance") continue;
      ++sliding;
      BOOST_TEST(c.certificate->kind == "sliding-l1");
      const int ch = *c.channel;
      // Hand margin: (β₁ − e₂(0) − δ‖g‖₁)/β₁ with ‖g‖₁ = 0.1780652354976016 (mpmath).
      const double hand = (2.0 - a.e2_initial[ch] - a.xdot2_bound[ch] * 0.1780652354976016) / 2.0;
      BOOST_TEST(c.margin == hand, boost::test_tools::tolerance(1e-12));
      BOOST_TEST(c.margin > 0.85);
    }
  }
  BOOST_TEST(sliding == 12);
  // The ultimate bound of the x channel: 0.015 × 0.17807 = 2.671e-3 m/s; the sampled observer's e₂ on the
  // worst-case input stays within the continuous bound plus the chatter of order β₂Δt.
  bool sampled = false;
  for (const CertifiedBound& b : r.bounds) {
    if (b.id == "ultimate_e2" && b.dof == 0) {
      BOOST_TEST(*b.value == 0.015 * 0.1780652354976016, boost::test_tools::tolerance(1e-12));
    }
    if (b.id == "ultimate_e2_sampled") {
      sampled = true;
      BOOST_TEST(b.simulated.has_value());
      BOOST_TEST(*b.simulated > 0.5 * *b.value);               // the worst-case input reaches the bound
      BOOST_TEST(*b.simulated <= *b.value + 2.0 * 20.0 * 1e-3);  // within β₂Δt-order chatter of it
    }
  }
  BOOST_TEST(sampled);
  // Inverse margin: the largest scale on every δ, min over channels of (β₁ − e₂(0))/(δ‖g‖₁).
  BOOST_TEST(r.inverse_margins.size() == 1u);
  BOOST_TEST(*r.inverse_margins[0].limit > 100.0);
}

BOOST_AUTO_TEST_CASE(the_split_bound_proves_what_the_simple_one_cannot_and_the_gap_is_inconclusive) {
  // Paper μ: F(t*) = ‖g‖₁/2 = 0.0890326177488008, sup_{t≥t*}|g| = e^(−μ₁t*) = 0.0396340351160204 (mpmath).
  const SlidingNorms n = ComputeSlidingNorms(kPaper);
  BOOST_TEST(n.lobe_lo <= 0.0890326177488008);
  BOOST_TEST(n.lobe_hi >= 0.0890326177488008);
  BOOST_TEST(n.tail_lo <= 0.0396340351160204);
  BOOST_TEST(n.tail_hi >= 0.0396340351160204);
  // Channel 0 with e₂(0) = 1.85, δ = 1 (β₁ = 2): simple 1.85 + 0.178 = 2.028 ≥ β₁; split max(1.85 + 0.089,
  // 1.85·0.0396 + 0.178) = 1.939 < β₁ → proven with kind sliding-l1-split.
  CertifyAssumptions a;
  a.e2_initial[0] = 1.85;
  a.xdot2_bound[0] = 1.0;
  Theorem1Options o;
  o.sampling_study = false;
  const TheoremReport proven = CertifyTheorem1(kPaper, a, o);
  BOOST_TEST(static_cast<int>(proven.verdict) == static_cast<int>(Verdict::kProven));
  const Condition& c0 = proven.conditions[1];
  BOOST_TEST(*c0.channel == 0);
  BOOST_TEST(c0.certificate->kind == "sliding-l1-split");
  BOOST_TEST(c0.margin == (2.0 - (1.85 + 0.0890326177488008)) / 2.0, boost::test_tools::tolerance(1e-12));
  // Independently, this file's RK4 of (31) under bang-bang inputs for several T stays below the split bound.
  const double mu1 = 10.0, mu2 = 5.0;
  const double root = std::sqrt(80.0), lo = 0.5 * (mu1 - root), hi = 0.5 * (mu1 + root);
  const auto g = [&](double t) { return (hi * std::exp(-hi * t) - lo * std::exp(-lo * t)) / (hi - lo); };
  for (const double t_peak : {0.05, 0.2, 0.6, 2.0, 8.0}) {
    const auto u = [&](double t) { return t < t_peak ? (g(t_peak - t) >= 0.0 ? 1.0 : -1.0) : 0.0; };
    const double e0 = g(t_peak) >= 0.0 ? 1.85 : -1.85;
    const ReducedResultForSplit r = RunReducedForSplit(mu1, mu2, e0, u, 1e-4, t_peak + 1.0);
    BOOST_TEST(r.max_abs < 1.85 + 0.0890326177488008 + 1e-6);
  }
  // e₂(0) = 1.97: both bounds exceed β₁ (2.148, 2.059), but the worst-case peak is e₂(0) = 1.97 itself at t = 0
  // (|g|e₀ + ∫|g| decreases at first, −μ₁e₀ + 1 < 0), so no counterexample exists: inconclusive, not refuted.
  a.e2_initial[0] = 1.97;
  const TheoremReport open = CertifyTheorem1(kPaper, a, o);
  BOOST_TEST(static_cast<int>(open.verdict) == static_cast<int>(Verdict::kInconclusive));
  const Condition& c1 = open.conditions[1];
  BOOST_TEST(static_cast<int>(c1.verdict) == static_cast<int>(Verdict::kInconclusive));
  BOOST_REQUIRE(c1.counterexample.has_value());
  BOOST_TEST(!c1.counterexample->confirmed_by_simulation);
  BOOST_TEST(c1.counterexample->value < 2.0);
}

/// This file's own replay of a bang-bang counterexample on observer::Eshsmo: x₂ of `channel` has the derivative
/// δ sgn g(T − τ) on [0, T] (g by this file's closed form of the real-root case), the plant η̇ = J(η)v_r + v_f,
/// v̇_r = M⁻¹(−f(v_r, η)) + τ_MD integrated by forward Euler in 4 sub-steps per observer step.
struct Replay {
  double max_e2{0.0};
  double max_e1{0.0};
};

Replay ReplayOnEshsmo(const observer::EshsmoGains& gains, int channel, double e2_0, double delta, double t_peak,
                      double dt, double t_end) {
  const double mu1 = gains.beta2 / gains.beta1, mu2 = gains.beta3 / gains.beta1;
  const double root = std::sqrt(mu1 * mu1 - 4.0 * mu2);
  const double a = 0.5 * (mu1 - root), b = 0.5 * (mu1 + root);
  const auto g = [&](double t) { return (b * std::exp(-b * t) - a * std::exp(-a * t)) / (b - a); };
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  observer::Eshsmo obs(vehicle, gains);
  Vector6 eta = Vector6::Zero(), v_r = Vector6::Zero();
  obs.Reset(eta, v_r);
  double x2 = e2_0 * (g(t_peak) >= 0.0 ? 1.0 : -1.0);
  constexpr int kSub = 4;
  const double h = dt / kSub;
  Replay out;
  const long n = static_cast<long>(t_end / dt);
  for (long k = 0; k < n; ++k) {
    const double e1 =
        channel < 6 ? eta[channel] - obs.eta_hat()[channel] : v_r[channel - 6] - obs.v_r_hat()[channel - 6];
    const double e2 = x2 - (channel < 6 ? obs.v_f_hat()[channel] : obs.tau_md_hat()[channel - 6]);
    out.max_e1 = std::max(out.max_e1, std::fabs(e1));
    out.max_e2 = std::max(out.max_e2, std::fabs(e2));
    BOOST_REQUIRE(obs.Step(eta, v_r, Vector6::Zero(), dt) == StepStatus::kOk);
    for (int j = 0; j < kSub; ++j) {
      const double t = static_cast<double>(k) * dt + (j + 0.5) * h;
      const double rate = t < t_peak ? delta * (g(t_peak - t) >= 0.0 ? 1.0 : -1.0) : 0.0;
      Vector6 v_f = Vector6::Zero(), tau_md = Vector6::Zero();
      if (channel < 6) v_f[channel] = x2; else tau_md[channel - 6] = x2;
      Matrix6 jac;
      BOOST_REQUIRE(model::Jacobian(eta, &jac) == StepStatus::kOk);
      const Vector6 deta = jac * v_r + v_f;
      const Vector6 dv = vehicle.Acceleration(v_r, eta, Vector6::Zero()) + tau_md;
      eta += h * deta;
      v_r += h * dv;
      x2 += h * rate;
    }
  }
  return out;
}

BOOST_AUTO_TEST_CASE(small_beta1_is_refuted_and_the_counterexample_replays_on_eshsmo) {
  // μ = 10, 5 as the paper's, β₁ = 0.05: δ = 0.5 on the u channel gives e₂(0) + δ‖g‖₁ = 0.02 + 0.089 > 0.05.
  const observer::EshsmoGains gains = Gains(0.05, 0.5, 0.25);
  CertifyAssumptions a;
  a.xdot2_bound.fill(0.001);
  a.e2_initial.fill(0.001);
  a.xdot2_bound[6] = 0.5;
  a.e2_initial[6] = 0.02;
  Theorem1Options o;
  o.sampling_study = false;
  const TheoremReport r = CertifyTheorem1(gains, a, o);
  BOOST_TEST(static_cast<int>(r.verdict) == static_cast<int>(Verdict::kRefuted));
  const Condition* failed = nullptr;
  for (const Condition& c : r.conditions) {
    if (c.id == "theorem1.sliding_invariance" && c.channel == 6) failed = &c;
    else BOOST_TEST(static_cast<int>(c.verdict) == static_cast<int>(Verdict::kProven));
  }
  BOOST_REQUIRE(failed != nullptr);
  BOOST_TEST(static_cast<int>(failed->verdict) == static_cast<int>(Verdict::kRefuted));
  BOOST_TEST(failed->margin < 0.0);
  BOOST_REQUIRE(failed->counterexample.has_value());
  const Counterexample& cx = *failed->counterexample;
  BOOST_TEST(cx.confirmed_by_simulation);
  BOOST_REQUIRE(cx.state.size() == 5u);  // e₁(0), e₂(0), q(0), T, δ
  BOOST_TEST(cx.state[0] == 0.0);
  BOOST_TEST(std::fabs(cx.state[1]) == 0.02);
  BOOST_TEST(cx.state[4] == 0.5);
  BOOST_TEST(cx.value >= 0.05);
  // Independently: the peak e₂(0) + δ∫₀ᵀ|g| at the counterexample's T exceeds β₁ (the worst case is close to the
  // sufficient bound), and the replay on observer::Eshsmo leaves the sliding band.
  const double t_peak = cx.state[3];
  BOOST_TEST(t_peak > 0.0);
  const Replay rp = ReplayOnEshsmo(gains, 6, 0.02, 0.5, t_peak, 1e-4, t_peak + 0.5);
  BOOST_TEST(rp.max_e2 >= 0.05);
  BOOST_TEST(rp.max_e1 > 10.0 * 1e-4 * 0.05);  // far outside the discrete sliding band (< 2 β₁ Δt)
  // A control: the same replay with δ scaled to a fifth (bound 0.02 + 0.0178 < 0.05) stays in the band.
  const Replay ok = ReplayOnEshsmo(gains, 6, 0.02, 0.1, t_peak, 1e-4, t_peak + 0.5);
  BOOST_TEST(ok.max_e2 < 0.05);
  BOOST_TEST(ok.max_e1 <= 2.0 * 1e-4 * 0.05 * 1.1);
}

/// The reduced system (31) under an input u(t), RK4 (with the input at the stage times), from e₂(0): the largest
/// |e₂| over all t and over t ≥ late.
struct ReducedResult {
  double max_all{0.0};
  double max_late{0.0};
  std::vector<double> e2;      // samples
  std::vector<double> e2_dot;  // ė₂ at the samples
};

template <class Input>
ReducedResult RunReduced(double mu1, double mu2, double e2_0, const Input& u, double h, double t_end, double late) {
  ReducedResult out;
  double e = e2_0, q = 0.0;
  const long n = static_cast<long>(t_end / h);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    out.max_all = std::max(out.max_all, std::fabs(e));
    if (t >= late) out.max_late = std::max(out.max_late, std::fabs(e));
    out.e2.push_back(e);
    out.e2_dot.push_back(-mu1 * e - mu2 * q + u(t));
    const auto f = [&](double tt, double x, double y) { return -mu1 * x - mu2 * y + u(tt); };
    const double k1 = f(t, e, q), l1 = e;
    const double k2 = f(t + 0.5 * h, e + 0.5 * h * k1, q + 0.5 * h * l1), l2 = e + 0.5 * h * k1;
    const double k3 = f(t + 0.5 * h, e + 0.5 * h * k2, q + 0.5 * h * l2), l3 = e + 0.5 * h * k2;
    const double k4 = f(t + h, e + h * k3, q + h * l3), l4 = e + h * k3;
    e += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    q += h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
  }
  return out;
}

/// A random admissible input with |u| ≤ δ: a sum of sinusoids with Σ|aₖ| = δ, or bang-bang ±δ with exponential
/// dwell times.
struct RandomInput {
  bool bang_bang{false};
  double delta{0.0};
  std::vector<double> amp, freq, phase, switches;
  double operator()(double t) const {
    if (!bang_bang) {
      double s = 0.0;
      for (std::size_t k = 0; k < amp.size(); ++k) s += amp[k] * std::sin(freq[k] * t + phase[k]);
      return s;
    }
    const auto it = std::upper_bound(switches.begin(), switches.end(), t);
    return ((it - switches.begin()) % 2 == 0) ? delta : -delta;
  }
};

double unit_interval(std::mt19937& rng) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }

RandomInput MakeInput(std::mt19937& rng, bool bang_bang, double delta, double t_end, double mean_dwell) {
  RandomInput in;
  in.bang_bang = bang_bang;
  in.delta = delta;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (!bang_bang) {
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      in.amp.push_back(unit(rng));
      total += in.amp.back();
      in.freq.push_back(std::exp(std::log(0.05) + unit(rng) * std::log(400.0)));  // 0.05 … 20 rad/s
      in.phase.push_back(6.283185307179586 * unit(rng));
    }
    for (double& x : in.amp) x *= delta / total;
  } else {
    std::exponential_distribution<double> dwell(1.0 / mean_dwell);
    for (double t = dwell(rng); t < t_end; t += dwell(rng)) in.switches.push_back(t);
  }
  return in;
}

BOOST_AUTO_TEST_CASE(peak_and_ultimate_bounds_cover_random_admissible_inputs) {
  std::mt19937 rng(20240241);
  const std::vector<observer::EshsmoGains> gain_sets = {kPaper, kRepeated, kComplex, Gains(0.5, 3.0, 20.0),
                                                        Gains(4.0, 2.0, 0.3)};
  for (const observer::EshsmoGains& g : gain_sets) {
    const SlidingNorms n = ComputeSlidingNorms(g);
    BOOST_REQUIRE(n.enclosed);
    const double mu1 = g.beta2 / g.beta1, mu2 = g.beta3 / g.beta1;
    const double t_end = std::min(40.0 / n.decay_rate, 150.0);
    const double late = 30.0 / n.decay_rate;
    for (int trial = 0; trial < 6; ++trial) {
      const bool bang = trial % 2 == 1;
      const double delta = 0.1 + unit_interval(rng);
      const double e0 = (trial % 3 == 0 ? -1.0 : 1.0) * 0.3 * (trial + 1) / 6.0;
      const RandomInput u = MakeInput(rng, bang, delta, t_end, (trial < 3 ? 0.2 : 2.0) / n.decay_rate);
      const ReducedResult res = RunReduced(mu1, mu2, e0, u, 1e-3, t_end, late);
      const std::array<double, 2> peak = PeakBoundEnclosure(std::fabs(e0), delta, n);
      const std::array<double, 2> ult = UltimateBoundEnclosure(delta, n);
      BOOST_TEST_CONTEXT("beta1 " << g.beta1 << " trial " << trial) {
        BOOST_TEST(res.max_all <= peak[1] * (1.0 + 1e-9));
        if (late < t_end) BOOST_TEST(res.max_late <= ult[1] * (1.0 + 1e-6) + 1e-9);
        BOOST_TEST(res.max_all > 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(gamma_dot_bound_covers_measured_gamma_dot) {
  std::mt19937 rng(41);
  const std::vector<observer::EshsmoGains> gain_sets = {kPaper, kComplex, Gains(3.0, 6.0, 9.0)};
  Matrix6 c_s = Matrix6::Identity();
  c_s(0, 1) = 0.3;
  c_s(4, 3) = -0.2;
  for (const observer::EshsmoGains& g : gain_sets) {
    const double mu1 = g.beta2 / g.beta1, mu2 = g.beta3 / g.beta1;
    CertifyAssumptions a;
    for (int j = 0; j < 12; ++j) {
      a.xdot2_bound[j] = 0.05 + 0.1 * unit_interval(rng);
      a.e2_initial[j] = 0.2 * unit_interval(rng);
    }
    a.angular_rate_bound = 0.4;
    GammaDotOptions go;
    go.pitch_bound = 0.4;
    const Vector6 y = GammaDotBound(g, a, c_s, go);
    BOOST_REQUIRE(y.allFinite());
    const SlidingNorms n = ComputeSlidingNorms(g);
    const double h = 2e-3;
    const double t_end = std::min(20.0 / n.decay_rate, 60.0);
    // Twelve channels of (31) with random admissible inputs; signs of e₂(0) random.
    std::vector<ReducedResult> ch;
    for (int j = 0; j < 12; ++j) {
      const RandomInput u = MakeInput(rng, j % 2 == 0, a.xdot2_bound[j], t_end, 0.5 / n.decay_rate);
      const double e0 = (unit_interval(rng) < 0.5 ? -1.0 : 1.0) * a.e2_initial[j];
      ch.push_back(RunReduced(mu1, mu2, e0, u, h, t_end, t_end));
    }
    // The attitude: ω(t) of norm ≤ 0.374 rad/s (yaw dominant, small roll and pitch), Θ̇ = T(Θ)ω by RK4 of its own.
    Vector6 eta = Vector6::Zero();
    double worst_ratio = 0.0;
    const long steps = static_cast<long>(ch[0].e2.size());
    for (long k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * h;
      const auto omega_at = [&](double tt) {
        return Vector3(0.2 * std::cos(0.9 * tt), 0.1 * std::cos(0.7 * tt), 0.3);  // zero-mean roll and pitch
      };
      const Vector3 w = omega_at(t);
      BOOST_REQUIRE(w.norm() <= a.angular_rate_bound);
      BOOST_REQUIRE(std::fabs(eta[4]) <= go.pitch_bound);
      Vector6 nu = Vector6::Zero();
      nu.tail<3>() = w;
      Matrix6 jac, jdot;
      BOOST_REQUIRE(model::Jacobian(eta, &jac) == StepStatus::kOk);
      BOOST_REQUIRE(model::JacobianDerivative(eta, nu, &jdot) == StepStatus::kOk);
      Vector6 e_vf, e_tau, de_vf, de_tau;
      for (int j = 0; j < 6; ++j) {
        e_vf[j] = ch[j].e2[k];
        de_vf[j] = ch[j].e2_dot[k];
        e_tau[j] = ch[6 + j].e2[k];
        de_tau[j] = ch[6 + j].e2_dot[k];
      }
      const Vector6 gamma_dot = jdot * e_tau + jac * de_tau + c_s * de_vf;
      for (int i = 0; i < 6; ++i) {
        BOOST_TEST(std::fabs(gamma_dot[i]) <= y[i]);
        worst_ratio = std::max(worst_ratio, std::fabs(gamma_dot[i]) / y[i]);
      }
      // Θ̇ = T(Θ)ω, RK4 over one step.
      const auto theta_dot = [&](const Vector3& th, double tt) {
        Matrix3 tm;
        BOOST_REQUIRE(model::EulerRateMatrix(th, &tm) == StepStatus::kOk);
        return Vector3(tm * omega_at(tt));
      };
      const Vector3 th = eta.tail<3>();
      const Vector3 k1 = theta_dot(th, t), k2 = theta_dot(th + 0.5 * h * k1, t + 0.5 * h),
                    k3 = theta_dot(th + 0.5 * h * k2, t + 0.5 * h), k4 = theta_dot(th + h * k3, t + h);
      eta.tail<3>() = th + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    BOOST_TEST(worst_ratio > 0.05);  // the bound is not vacuous
  }
}

BOOST_AUTO_TEST_CASE(gamma_dot_bound_in_a_hand_case_and_without_sliding) {
  // Ω = 0, θ_max = 0, C_s = I: Y_i = ‖D_lin‖ + D_i for i < 3 (R rows), Y_3 = D_9 + 0, Y_4 = Y_5 = ‖(D_10, D_11)‖,
  // each plus C_s's D_i, with D_j = √(μ₁² + μ₂) e2_0 + δ(1 + ‖ġ‖₁).
  CertifyAssumptions a;
  a.xdot2_bound.fill(0.1);
  a.e2_initial.fill(0.05);
  a.angular_rate_bound = 0.0;
  GammaDotOptions go;
  go.pitch_bound = 0.0;
  const SlidingNorms n = ComputeSlidingNorms(kPaper);
  const double d = std::sqrt(105.0) * 0.05 + 0.1 * (1.0 + 1.07926807023204077413);
  const Vector6 y = GammaDotBound(kPaper, a, Matrix6::Identity(), go);
  BOOST_TEST(n.enclosed);
  for (int i = 0; i < 3; ++i) BOOST_TEST(y[i] == std::sqrt(3.0) * d + d, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(y[3] == 2.0 * d, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(y[4] == std::sqrt(2.0) * d + d, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(y[5] == std::sqrt(2.0) * d + d, boost::test_tools::tolerance(1e-12));
  // No sliding (e₂(0) ≥ β₁ in one channel): no bound.
  a.e2_initial[3] = 2.5;
  const Vector6 none = GammaDotBound(kPaper, a, Matrix6::Identity(), go);
  for (int i = 0; i < 6; ++i) BOOST_TEST(std::isinf(none[i]));
}

BOOST_AUTO_TEST_CASE(component_rates_have_the_norm_of_derive_xdot2_bound) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  for (const char* name : {"paper-s2", "paper-s1"}) {
    const scenario::Scenario& s = scenario::FindBuiltinScenario(name);
    const std::array<double, 12> c = DeriveXdot2ComponentBounds(vehicle, s);
    double sum = 0.0;
    for (int i = 0; i < 6; ++i) sum += c[i] * c[i] + c[6 + i] * c[6 + i];
    BOOST_TEST(std::sqrt(sum) == DeriveXdot2Bound(vehicle, s));  // bit for bit
  }
}

BOOST_AUTO_TEST_CASE(theorem1_bad_options_and_assumptions_are_input_errors) {
  CertifyAssumptions a;
  Theorem1Options o;
  o.horizon = -1.0;
  BOOST_CHECK_THROW((void)CertifyTheorem1(kPaper, a, o), InputError);
  o = Theorem1Options{};
  o.sampling_dts = {0.5};
  BOOST_CHECK_THROW((void)CertifyTheorem1(kPaper, a, o), InputError);
  o = Theorem1Options{};
  a.xdot2_bound[4] = -0.1;
  BOOST_CHECK_THROW((void)CertifyTheorem1(kPaper, a, o), InputError);
  a.xdot2_bound[4] = 0.0;
  a.e2_initial[1] = std::nan("");
  BOOST_CHECK_THROW((void)CertifyTheorem1(kPaper, a, o), InputError);
  a.e2_initial[1] = 0.0;
  GammaDotOptions go;
  go.pitch_bound = 1.6;
  BOOST_CHECK_THROW((void)GammaDotBound(kPaper, a, Matrix6::Identity(), go), InputError);
  a.angular_rate_bound = -1.0;
  BOOST_CHECK_THROW((void)GammaDotBound(kPaper, a, Matrix6::Identity()), InputError);
  observer::EshsmoGains bad = kPaper;
  bad.beta1 = 0.0;
  BOOST_CHECK_THROW((void)CertifyTheorem1(bad, CertifyAssumptions{}, Theorem1Options{}), InputError);
}

/// P of (15), one channel, entry by entry from the paper's printed formulas.
Matrix2 PaperP(double l1, double l2, double lam1, double lam2) {
  Matrix2 p;
  p(0, 0) = (lam1 + l2 * lam2) / (2.0 * l1);
  p(0, 1) = p(1, 0) = -0.5 * lam2;
  p(1, 1) = lam1 / (2.0 * l1 * l2) + (1.0 / (2.0 * l1) + l1 / (2.0 * l2)) * lam2;
  return p;
}

double LambdaMax(const Matrix2& p) { return Eigen::SelfAdjointEigenSolver<Matrix2>(p).eigenvalues()(1); }
double LambdaMin(const Matrix2& p) { return Eigen::SelfAdjointEigenSolver<Matrix2>(p).eigenvalues()(0); }

BOOST_AUTO_TEST_CASE(e5_b0_positive_needs_lk_below_one_half_and_the_constant_is_sharp) {
  // b₀ > 0 ⇔ L_k < λ_min(Λ)/(2λ_max(P)); that ratio is < ½ for all gains and diagonal Λ (λ_max by Eigen's solver,
  // not the closed form of proofs/observer_sliding.md §6), and tends to ½ along l₁ = l₂ → ∞, λ₁ = λ₂.
  std::mt19937 rng(5);
  double sup = 0.0;
  for (int k = 0; k < 20000; ++k) {
    std::uniform_real_distribution<double> logu(-6.0, 6.0);
    const double l1 = std::pow(10.0, logu(rng)), l2 = std::pow(10.0, logu(rng));
    const double lam1 = std::pow(10.0, logu(rng)), lam2 = std::pow(10.0, logu(rng));
    const double ratio = std::min(lam1, lam2) / (2.0 * LambdaMax(PaperP(l1, l2, lam1, lam2)));
    BOOST_TEST(ratio < 0.5);
    sup = std::max(sup, ratio);
  }
  double previous = 0.0;
  for (const double l : {1e1, 1e2, 1e3, 1e4}) {
    const double ratio = 1.0 / (2.0 * LambdaMax(PaperP(l, l, 1.0, 1.0)));
    BOOST_TEST(ratio < 0.5);
    BOOST_TEST(ratio > previous);
    previous = ratio;
  }
  BOOST_TEST(previous > 0.4999);
  // Keeping ‖e₁‖ in (21): the per-channel form [λ₁ − 2L p₁₁, −Lλ₂/2; −Lλ₂/2, λ₂] is positive definite for the
  // paper's l₁ = 10, l₂ = 1, L_k = 6.0946, λ₂ = 1 once λ₁ > 25.3 (and not at λ₁ = 25).
  for (const double lam1 : {25.0, 26.0}) {
    const double lk = 6.0946;
    const Matrix2 p = PaperP(10.0, 1.0, lam1, 1.0);
    Matrix2 q;
    q << lam1 - 2.0 * lk * p(0, 0), -0.5 * lk, -0.5 * lk, 1.0;
    BOOST_TEST((LambdaMin(q) > 0.0) == (lam1 > 25.3));
  }
}

/// sup ‖B̄₁‖ of one channel over a dense grid of (s, w) ∈ [−1, 1] × [−W, W]: a direct evaluation of (24)'s entries,
/// not the vertex formula.
double GridSupB1(double p12, double p22, double b1, double b2, double b3, double w_max) {
  double best = 0.0;
  constexpr int kN = 200;
  for (int i = 0; i <= kN; ++i) {
    const double s = -1.0 + 2.0 * i / kN;
    for (int j = 0; j <= kN; ++j) {
      const double w = w_max * (-1.0 + 2.0 * j / kN);
      const double first = -2.0 * p12 * (b2 * s + b3 * w);
      const double second = -2.0 * p12 * b1 * s - 2.0 * p22 * (b2 * s + b3 * w);
      best = std::max(best, std::hypot(first, second));
    }
  }
  return best;
}

BOOST_AUTO_TEST_CASE(e6_the_sharp_b1_bound_makes_c1_positive_where_the_triangle_bound_cannot) {
  struct Point {
    double l1, l2, lam1, lam2, b1, b2, b3, w;
  };
  const std::vector<Point> points = {{10.0, 1.0, 1.0, 1.0, 2.0, 20.0, 10.0, 1.0},
                                     {0.5, 1.0, 6.5, 0.006, 2700.0, 1.34, 0.0005, 1.0},
                                     {2.0, 0.5, 1.0, 1e-3, 5.0, 3.0, 7.0, 0.3}};
  for (const Point& pt : points) {
    const Matrix2 p = PaperP(pt.l1, pt.l2, pt.lam1, pt.lam2);
    const double sharp = B1NormSharp(p(0, 1), p(1, 1), pt.b1, pt.b2, pt.b3, pt.w, 1);
    const double grid = GridSupB1(p(0, 1), p(1, 1), pt.b1, pt.b2, pt.b3, pt.w);
    const double triangle = formulas::B1NormBound(p(0, 1), p(1, 1), pt.b1, pt.b2, pt.b3, pt.w, 1.0);
    BOOST_TEST(grid <= sharp * (1.0 + 1e-12));  // the grid includes the vertices: equal up to rounding
    BOOST_TEST(grid >= sharp * (1.0 - 1e-12));
    BOOST_TEST(triangle >= sharp);
  }
  // The example of proofs/observer_sliding.md §7: L_k = 0, M_D = 0.028581, κ₀ = b₀/2, 12 channels.
  const Point& e = points[1];
  const Matrix2 p = PaperP(e.l1, e.l2, e.lam1, e.lam2);
  const double pmax = LambdaMax(p), pmin = LambdaMin(p);
  const double b0 = std::min(e.lam1, e.lam2) / pmax;
  BOOST_TEST(b0 > 0.0);
  const auto ebar = [&](double b1_norm) {
    const double c0 = (2.0 * 0.028581 * pmax + b1_norm) / std::sqrt(pmin);
    return (c0 / (0.5 * b0)) / std::sqrt(pmin);
  };
  const double sharp12 = std::sqrt(12.0) * GridSupB1(p(0, 1), p(1, 1), e.b1, e.b2, e.b3, e.w);
  const double triangle12 = formulas::B1NormBound(p(0, 1), p(1, 1), e.b1, e.b2, e.b3, e.w, 12.0);
  BOOST_TEST(ebar(sharp12) < e.b1);     // c₁ = 2(β₁ − ē)√p₁₁ > 0: E6's "for any gains" is false
  BOOST_TEST(ebar(triangle12) > e.b1);  // with the triangle bound c₁ < 0, as E6 found
  BOOST_TEST(ebar(sharp12) == 1565.0, boost::test_tools::tolerance(1e-3));
  // The paper's gains with λ = (1, 1), L_k = 0: c₁ < 0 even with the sharp bound (ē ≈ 2.16e5 > β₁ = 2).
  const Matrix2 pp = PaperP(10.0, 1.0, 1.0, 1.0);
  const double pb0 = 1.0 / LambdaMax(pp);
  const double pc0 = (2.0 * 0.028581 * LambdaMax(pp) +
                      std::sqrt(12.0) * GridSupB1(pp(0, 1), pp(1, 1), 2.0, 20.0, 10.0, 1.0)) /
                     std::sqrt(LambdaMin(pp));
  const double pebar = (pc0 / (0.5 * pb0)) / std::sqrt(LambdaMin(pp));
  BOOST_TEST(pebar == 2.159e5, boost::test_tools::tolerance(1e-3));
}

}  // namespace
}  // namespace uuvsmc::verify
