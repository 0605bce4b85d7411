#include "uuvsmc/verify/reduced_sim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::verify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double GammaDot(GammaDotProfile profile, double y, double t) noexcept {
  switch (profile) {
    case GammaDotProfile::kZero: return 0.0;
    case GammaDotProfile::kConstant: return y;
    case GammaDotProfile::kSine: return y * std::sin(t);
  }
  return 0.0;
}

ReducedLoopState Axpy(const ReducedLoopState& x, double h, const ReducedLoopState& k) noexcept {
  return {x.s + h * k.s, x.z + h * k.z};
}

/// Lemma 3 comparison solution V_cmp(t) of V̇ = −lin V − pow V^a from v0 (Z = V^(1−a) is affine in e^(−(1−a)lin t)).
double ComparisonV(double lin, double pow_coeff, double a, double v0, double t) noexcept {
  const double z0 = std::pow(v0, 1.0 - a);
  const double z = (z0 + pow_coeff / lin) * std::exp(-(1.0 - a) * lin * t) - pow_coeff / lin;
  return z > 0.0 ? std::pow(z, 1.0 / (1.0 - a)) : 0.0;
}

struct ObserverChannelState {
  double e1{0.0};
  double e2{0.0};
  double w{0.0};  // ∫ sgn(e₁) dτ
};

ObserverChannelState ObserverRhs(const observer::EshsmoGains& g, const ObserverChannelOptions& o,
                                 const ObserverChannelState& x, double t) noexcept {
  const double sg = Sgn(x.e1);
  const double xdot2 = o.xdot2_amplitude * std::sin(o.xdot2_frequency * t);
  // [Paper, Eq. (13)], one channel, f_e1 = L e₁
  return {-g.l1 * x.e1 + x.e2 - g.beta1 * sg + o.lipschitz * x.e1,
          -g.l2 * x.e1 - g.beta2 * sg - g.beta3 * x.w + xdot2, sg};
}

ObserverChannelState Rk4Observer(const observer::EshsmoGains& g, const ObserverChannelOptions& o,
                                 const ObserverChannelState& x, double t, double h) noexcept {
  auto add = [](const ObserverChannelState& a, double s, const ObserverChannelState& k) {
    return ObserverChannelState{a.e1 + s * k.e1, a.e2 + s * k.e2, a.w + s * k.w};
  };
  const ObserverChannelState k1 = ObserverRhs(g, o, x, t);
  const ObserverChannelState k2 = ObserverRhs(g, o, add(x, 0.5 * h, k1), t + 0.5 * h);
  const ObserverChannelState k3 = ObserverRhs(g, o, add(x, 0.5 * h, k2), t + 0.5 * h);
  const ObserverChannelState k4 = ObserverRhs(g, o, add(x, h, k3), t + h);
  return {x.e1 + h / 6.0 * (k1.e1 + 2.0 * k2.e1 + 2.0 * k3.e1 + k4.e1),
          x.e2 + h / 6.0 * (k1.e2 + 2.0 * k2.e2 + 2.0 * k3.e2 + k4.e2),
          x.w + h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w)};
}

}  // namespace

ReducedLoopState ReducedLoopRhs(const DofGains& g, const ReducedLoopState& x, double t, GammaDotProfile profile,
                                double y) noexcept {
  // [Paper, Eq. (44)]
  return {-g.k1 * SignedPow(x.s, (g.m - 1.0) / g.m) - g.k2 * x.s + x.z,
          -g.k3 * SignedPow(x.s, (g.m - 2.0) / g.m) - g.k4 * x.s + GammaDot(profile, y, t)};
}

std::vector<ReducedLoopRun> CompareReducedLoopWithBound(const DofGains& g, const ControllerConstants& k,
                                                        double gamma_dot_bound,
                                                        const std::vector<ReducedLoopState>& initial,
                                                        const std::vector<GammaDotProfile>& profiles, double dt) {
  std::vector<ReducedLoopRun> runs;
  for (const GammaDotProfile profile : profiles) {
    const bool perturbed = profile != GammaDotProfile::kZero;
    // Γ̇ ≡ 0: d = 0 and κ = 0 (Lemma 3 with b = c₃, c = b₃); otherwise Lemma 4 with d₃, κ₃₁, κ₃₂.
    const double d = perturbed ? k.d3 : 0.0;
    const double kappa1 = perturbed ? k.kappa31 : 0.0;
    const double kappa2 = perturbed ? k.kappa32 : 0.0;
    for (const ReducedLoopState& x0 : initial) {
      ReducedLoopRun run;
      run.s0 = x0.s;
      run.z0 = x0.z;
      run.profile = profile;
      run.v0 = LyapunovV(g, x0.s, x0.z);
      const TimeBound bound = Lemma4Time(k.b3, k.c3, d, k.a3, kappa1, kappa2, run.v0);
      run.bound = bound.defined() ? *bound.value : kNaN;
      run.measured = kNaN;
      if (!bound.defined()) {
        runs.push_back(run);
        continue;
      }
      const double v_floor = kVFloorFraction * run.v0;
      auto reached = [&](double v) {
        return perturbed ? InLemma4Region(v, k.a3, d, kappa1, kappa2) : v <= v_floor;
      };
      const double lin = k.c3 - kappa2, pow_coeff = k.b3 - kappa1;
      ReducedLoopState x = x0;
      double t = 0.0;
      double excess = -std::numeric_limits<double>::infinity();
      const double needed = std::ceil(run.bound / dt) + 2.0;  // steps to cover the bound (a double: T may be huge)
      const bool capped = !(needed <= static_cast<double>(kMaxReducedLoopSteps));
      const long max_steps = capped ? kMaxReducedLoopSteps : static_cast<long>(needed);
      if (reached(run.v0)) {
        run.measured = 0.0;
      } else {
        for (long step = 0; step < max_steps; ++step) {
          const ReducedLoopState a1 = ReducedLoopRhs(g, x, t, profile, gamma_dot_bound);
          const ReducedLoopState a2 = ReducedLoopRhs(g, Axpy(x, 0.5 * dt, a1), t + 0.5 * dt, profile, gamma_dot_bound);
          const ReducedLoopState a3 = ReducedLoopRhs(g, Axpy(x, 0.5 * dt, a2), t + 0.5 * dt, profile, gamma_dot_bound);
          const ReducedLoopState a4 = ReducedLoopRhs(g, Axpy(x, dt, a3), t + dt, profile, gamma_dot_bound);
          x.s += dt / 6.0 * (a1.s + 2.0 * a2.s + 2.0 * a3.s + a4.s);
          x.z += dt / 6.0 * (a1.z + 2.0 * a2.z + 2.0 * a3.z + a4.z);
          t = static_cast<double>(step + 1) * dt;
          const double v = LyapunovV(g, x.s, x.z);
          const double v_cmp = ComparisonV(lin, pow_coeff, k.a3, run.v0, t);
          if (v_cmp > v_floor) excess = std::max(excess, v / v_cmp - 1.0);
          if (reached(v)) {
            run.measured = t;
            break;
          }
          if (!std::isfinite(v)) break;
        }
      }
      run.evaluated = std::isfinite(run.measured) || !capped;
      run.comparison_excess = std::isfinite(excess) ? excess : 0.0;
      run.within_bound = std::isfinite(run.measured) && run.measured <= run.bound;
      run.ratio = run.bound > 0.0 ? run.measured / run.bound : (run.measured == 0.0 ? 0.0 : kNaN);
      runs.push_back(run);
    }
  }
  return runs;
}

void ObserverChannelOptions::Validate() const {
  const auto require = [](const char* field, double x, bool ok, const char* allowed) {
    if (!(std::isfinite(x) && ok)) throw InputError(field, FormatValue(x), allowed);
  };
  require("observer_channel.dt", dt, dt > 0.0 && dt <= 0.1, "a step in (0, 0.1] s");
  require("observer_channel.e2_bound", e2_bound, e2_bound >= 0.0, "a bound >= 0");
  require("observer_channel.lipschitz", lipschitz, lipschitz >= 0.0, "a Lipschitz constant >= 0");
  require("observer_channel.xdot2_amplitude", xdot2_amplitude, xdot2_amplitude >= 0.0, "an amplitude >= 0");
  require("observer_channel.xdot2_frequency", xdot2_frequency, xdot2_frequency > 0.0, "a frequency > 0 (rad/s)");
  require("observer_channel.kappa_fraction", kappa_fraction, kappa_fraction > 0.0 && kappa_fraction < 1.0,
          "a fraction in (0, 1)");
  require("observer_channel.t2_horizon_cap", t2_horizon_cap, t2_horizon_cap > 0.0, "a horizon > 0 s");
}

std::vector<ObserverChannelRun> CompareObserverChannelWithBounds(const observer::EshsmoGains& gains,
                                                                 const ObserverChannelOptions& o,
                                                                 const std::vector<Vector2>& initial) {
  o.Validate();
  BoundAssumptions as;
  as.lipschitz = o.lipschitz;
  as.xdot2_bound = o.xdot2_amplitude;
  as.e2_bound_assumed = o.e2_bound;
  as.kappa_fraction = o.kappa_fraction;
  const ObserverConstants k = ComputeObserverConstants(gains, as, 1);
  const Matrix2 p1 = P1Prime(k.mu1, k.mu2);
  std::vector<ObserverChannelRun> runs;
  for (const Vector2& e0 : initial) {
    ObserverChannelRun run;
    run.e1_0 = e0[0];
    run.e2_0 = e0[1];
    const TimeBound t1 = Lemma3Time(k.b1, k.c1_assumed, 0.5, k.p11_max * e0[0] * e0[0]);  // V₁ = p₁₁e₁²
    run.t1_bound = t1.defined() ? *t1.value : kNaN;
    run.t1_measured = kNaN;
    run.t2_bound = kNaN;
    run.t2_measured = kNaN;
    ObserverChannelState x{e0[0], e0[1], 0.0};
    double t = 0.0;
    run.max_abs_e2_before_reach = std::abs(x.e2);
    // Phase 1: until e₁ reaches the surface e₁ = 0. Fixed-step RK4 on the discontinuous sgn(e₁) does not always
    // step across 0: it can settle in a band of width O(β₁Δt) on one side (discrete sliding). Reaching is
    // therefore detected as a sign change or |e₁| ≤ band = (β₁ + ē)Δt, and the time to cover the band at the
    // slowest approach speed β₁ − ē is added, so the measured time errs late (towards failing the check).
    const double band = (gains.beta1 + o.e2_bound) * o.dt;
    const double band_time = gains.beta1 > o.e2_bound ? band / (gains.beta1 - o.e2_bound) : 0.0;
    const double t1_horizon = (std::isfinite(run.t1_bound) ? run.t1_bound : 10.0) + 2.0 * o.dt;
    const long max1 = static_cast<long>(std::ceil(t1_horizon / o.dt));
    if (x.e1 == 0.0) {
      run.t1_measured = 0.0;
    } else if (std::abs(x.e1) <= band) {
      run.t1_measured = band_time;
    } else {
      for (long step = 0; step < max1; ++step) {
        const ObserverChannelState next = Rk4Observer(gains, o, x, t, o.dt);
        t = static_cast<double>(step + 1) * o.dt;
        const bool crossed = next.e1 == 0.0 || (next.e1 > 0.0) != (x.e1 > 0.0) || std::abs(next.e1) <= band;
        x = next;
        run.max_abs_e2_before_reach = std::max(run.max_abs_e2_before_reach, std::abs(x.e2));
        if (crossed) {
          run.t1_measured = t + band_time;
          break;
        }
      }
    }
    run.e2_assumption_held = run.max_abs_e2_before_reach <= o.e2_bound;
    run.t1_ratio = std::isfinite(run.t1_bound) && run.t1_bound > 0.0 ? run.t1_measured / run.t1_bound : 0.0;
    bool ok = !std::isfinite(run.t1_bound) || (std::isfinite(run.t1_measured) && run.t1_measured <= run.t1_bound);
    // Phase 2: the reduced system (31) for e′ = [e₂, e₃], e₃ = −β₃ w, from the reaching time.
    if (std::isfinite(run.t1_measured)) {
      const double t_reach = t;
      auto v2_of = [&](const ObserverChannelState& s) {
        const Vector2 ep(s.e2, -gains.beta3 * s.w);
        return ep.dot(p1 * ep);
      };
      const TimeBound t2 = Lemma2Time(k.b2, k.c2, k.kappa2, v2_of(x));
      run.t2_bound = t2.defined() ? *t2.value : kNaN;
      run.sliding_kept = std::abs(x.e2) < gains.beta1;
      if (t2.defined()) {
        const double radius = k.c2 / k.kappa2;
        const double horizon = std::min(run.t2_bound, o.t2_horizon_cap) + 2.0 * o.dt;
        const long max2 = static_cast<long>(std::ceil(horizon / o.dt));
        if (std::sqrt(v2_of(x)) < radius) {
          run.t2_measured = 0.0;
        } else {
          for (long step = 0; step < max2; ++step) {
            x = Rk4Observer(gains, o, x, t, o.dt);
            t = t_reach + static_cast<double>(step + 1) * o.dt;
            if (!(std::abs(x.e2) < gains.beta1)) run.sliding_kept = false;
            if (std::sqrt(v2_of(x)) < radius) {
              run.t2_measured = t - t_reach;
              break;
            }
          }
        }
        run.t2_ratio = run.t2_bound > 0.0 ? run.t2_measured / run.t2_bound : 0.0;
        ok = ok && std::isfinite(run.t2_measured) && run.t2_measured <= run.t2_bound;
      }
    } else {
      ok = false;
    }
    run.within_bounds = ok;
    runs.push_back(run);
  }
  return runs;
}

}  // namespace uuvsmc::verify
