// Bound against simulation (reduced_sim.hpp): the reduced per-DOF loop (44) and one channel of the observer error
// system (13), from a spread of initial states, for gain sets where the bounds are defined (the paper's gains make
// T₃ undefined, so these are constructed to satisfy the corrected condition). The measured convergence time must
// never exceed the bound, and V(t) must stay under the comparison ODE's solution. Negative controls show that a
// bound that is too small is caught.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/matrices.hpp"
#include "uuvsmc/verify/reduced_sim.hpp"

namespace {

using namespace uuvsmc::verify;

// V(t)/V_cmp(t) − 1 may exceed 0 only by the RK4 error of V over the run (≈ (λΔt)⁴ per step, summed): 1e-6.
constexpr double kComparisonExcessTol = 1e-6;
constexpr double kGammaDotBound = 0.05;

std::vector<ReducedLoopState> Spread() {
  std::vector<ReducedLoopState> out;
  for (const double s : {-5.0, -0.5, -0.01, 0.01, 0.5, 5.0}) {
    for (const double z : {-1.0, 0.0, 1.0}) out.push_back({s, z});
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_simulation)

BOOST_AUTO_TEST_CASE(reduced_loop_never_exceeds_its_bound) {
  struct Set {
    DofGains g;
    double dt;
  };
  // Each set satisfies m²k₃k₄ > k₂²[m³k₃/(m−1) + (2m−1)²k₁²] with margin (checked below).
  const std::vector<Set> sets = {
      {{3.0, 1.0, 1.0, 1.0, 10.0, 1.0}, 1e-3},     // 90 > 38.5
      {{3.0, 0.5, 0.01, 0.001, 0.1, 1.0}, 4e-3},   // the paper's translational gains with K₄ = 0.1 > 0.0696
      {{5.0, 2.0, 0.5, 0.5, 10.0, 1.0}, 1e-3},     // 125 > 84.9
      {{2.5, 1.5, 2.0, 0.5, 80.0, 1.0}, 1e-3},     // 250 > 164.8
  };
  const BoundAssumptions as = [] {
    BoundAssumptions a;
    a.gamma_dot_bound = kGammaDotBound;
    return a;
  }();
  for (const Set& set : sets) {
    BOOST_TEST_REQUIRE(GainCondition(set.g) > 0.0);
    const ControllerConstants k = ComputeControllerConstants(set.g, as);
    const std::vector<ReducedLoopRun> runs = CompareReducedLoopWithBound(
        set.g, k, kGammaDotBound, Spread(),
        {GammaDotProfile::kZero, GammaDotProfile::kConstant, GammaDotProfile::kSine}, set.dt);
    BOOST_TEST(runs.size() == 54u);
    double max_ratio = 0.0, max_excess = -1.0;
    for (const ReducedLoopRun& r : runs) {
      BOOST_TEST_REQUIRE(std::isfinite(r.bound));
      BOOST_TEST(r.within_bound, "m=" << set.g.m << " s0=" << r.s0 << " z0=" << r.z0 << " " << ToString(r.profile)
                                      << ": measured " << r.measured << " bound " << r.bound);
      BOOST_TEST(r.comparison_excess <= kComparisonExcessTol, "excess " << r.comparison_excess);
      max_ratio = std::max(max_ratio, r.ratio);
      max_excess = std::max(max_excess, r.comparison_excess);
    }
    BOOST_TEST(max_ratio > 0.0);
    BOOST_TEST_MESSAGE("reduced loop m=" << set.g.m << " k=(" << set.g.k1 << "," << set.g.k2 << "," << set.g.k3 << ","
                                         << set.g.k4 << "): max measured/bound = " << max_ratio
                                         << ", max V/V_cmp − 1 = " << max_excess);
  }
}

BOOST_AUTO_TEST_CASE(reduced_loop_catches_a_bound_that_is_too_small) {
  const DofGains g{3.0, 1.0, 1.0, 1.0, 10.0, 1.0};
  ControllerConstants k = ComputeControllerConstants(g, BoundAssumptions{});
  k.b3 *= 200.0;  // a false, far too fast comparison ODE
  k.c3 *= 200.0;
  k.kappa31 = 0.5 * k.b3;
  k.kappa32 = 0.5 * k.c3;
  const std::vector<ReducedLoopRun> runs =
      CompareReducedLoopWithBound(g, k, kGammaDotBound, Spread(), {GammaDotProfile::kZero}, 1e-3);
  int caught = 0;
  for (const ReducedLoopRun& r : runs) caught += (!r.within_bound || r.comparison_excess > kComparisonExcessTol);
  BOOST_TEST(caught > 0);
}

BOOST_AUTO_TEST_CASE(observer_channel_never_exceeds_its_bounds) {
  const uuvsmc::observer::EshsmoGains gains;  // the paper's l₁, l₂, β₁…β₃
  std::vector<Vector2> initial;
  for (const double e1 : {-0.01, -0.005, -0.002, 0.002, 0.005, 0.01}) {
    for (const double e2 : {-0.05, 0.0, 0.05}) initial.emplace_back(e1, e2);
  }
  for (const double lipschitz : {0.0, 6.0946}) {
    for (const double md : {0.028581, 1e-5}) {
      ObserverChannelOptions o;
      o.e2_bound = 0.26;
      o.lipschitz = lipschitz;
      o.xdot2_amplitude = md;
      const std::vector<ObserverChannelRun> runs = CompareObserverChannelWithBounds(gains, o, initial);
      int held = 0, t2_positive = 0;
      double max_t1 = 0.0, max_t2 = 0.0;
      for (const ObserverChannelRun& r : runs) {
        BOOST_TEST_REQUIRE(std::isfinite(r.t1_bound));
        if (!r.e2_assumption_held) continue;  // the hypothesis of T₁ failed on this run: the bound does not apply
        ++held;
        BOOST_TEST(r.t1_measured <= r.t1_bound, "e0=(" << r.e1_0 << "," << r.e2_0 << ") T1 " << r.t1_measured << " > "
                                                       << r.t1_bound);
        BOOST_TEST(r.sliding_kept);
        BOOST_TEST_REQUIRE(std::isfinite(r.t2_bound));
        BOOST_TEST(r.t2_measured <= r.t2_bound);
        BOOST_TEST(r.within_bounds);
        t2_positive += r.t2_measured > 0.0;
        max_t1 = std::max(max_t1, r.t1_ratio);
        max_t2 = std::max(max_t2, r.t2_ratio);
      }
      BOOST_TEST(held == static_cast<int>(runs.size()));
      if (md < 1e-3) BOOST_TEST(t2_positive > 0);  // with a small M_D, Q₂ is small enough to be entered later
      BOOST_TEST_MESSAGE("observer channel L=" << lipschitz << " M_D=" << md << ": max T1 measured/bound = " << max_t1
                                               << ", max T2 measured/bound = " << max_t2);
    }
  }
}

BOOST_AUTO_TEST_CASE(observer_channel_flags_a_violated_hypothesis_and_a_false_bound) {
  // ē = 0 is false for e₂(0) = 1.5: the approach speed is β₁ − e₂ − (l₁ − L)e₁ ≈ 0.6, not the assumed β₁ = 2.
  ObserverChannelOptions o;
  o.e2_bound = 0.0;
  const std::vector<ObserverChannelRun> runs =
      CompareObserverChannelWithBounds(uuvsmc::observer::EshsmoGains{}, o, {Vector2(0.05, 1.5)});
  BOOST_TEST(!runs[0].e2_assumption_held);
  BOOST_TEST(!runs[0].within_bounds);
}

BOOST_AUTO_TEST_SUITE_END()
