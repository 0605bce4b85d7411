// The exact gradient of the tracking objective (docs/tuning.md "Exact gradient"): forward-mode AD (core/dual.hpp)
// through the discretised closed loop the objective simulates, with the library's own kernels instantiated for
// Dual: RK4 (sim::Rk4Step, sim::PlantModel::DerivativeOf), FSTSMC (control::kernels::FstsmcLaw), allocation with
// clipping (model::detail::AllocateOf) and the tracking sums (TrackingSums). The sequencing is that of
// sim::RunClosedLoop for the objective's settings (RK4 with one step per control period, no observer, no noise).
#include <algorithm>
#include <cmath>

#include <thread>
#include <vector>

#include "tracking.hpp"
#include "uuvsmc/control/fstsmc_kernels.hpp"
#include "uuvsmc/core/dual.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::tune {
namespace {

using DualThrust = model::AllocationOf<Dual>::Thrust;

/// The terms of one run as Duals (before the square roots and the division by the sample count).
struct DualRun {
  TrackingSums<Dual> sums;
  DualThrust total_variation;
  long samples{0};
  double sample_period{0.0};
};

/// The closed loop of sim::detail::RunLoop for the tracking objective's settings (RK4 with h_max = dt/rk4_substeps,
/// no observer, no noise, Euler attitude), with every quantity that depends on the gains a Dual. false when the
/// run stops (a state check, a kinematics singularity or a non-finite value), as the double run would.
bool RunDual(const scenario::Scenario& sc, const model::Vehicle& vehicle, const model::ThrusterLayout& layout,
             const sim::SimOptions& options, const TrackingWeights& weights,
             const control::kernels::FstsmcGainsOf<Dual>& gains, DualRun* out) {
  const double dt = sc.dt;
  const int n_sub = sc.observer_substeps;
  const double h_sub = dt / static_cast<double>(n_sub);
  const long n_periods = sim::detail::NumberOfPeriods(sc.t_end, dt);
  const double max_step = dt / static_cast<double>(options.rk4_substeps);
  const sim::PlantModel plant(vehicle, sc.current, sc.disturbance);
  Vector12 x0;
  x0 << sc.eta0, sc.v_r0;
  Vec12<Dual> x = Lift<Dual>(x0);
  double t_plant = 0.0;
  const Vec6<Dual> zero = Lift<Dual>(Vector6(Vector6::Zero()));
  Vec6<Dual> zeta = zero;
  DualThrust last_u;
  out->sample_period = dt * kTrackingLogStride;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (sim::detail::CheckState(ValuesOf(x), options.divergence, true) != sim::RunStatusCode::kOk) return false;
    // The measurement is the state (no noise); without an observer every estimate, hence v̂̇_f, is 0.
    const Vec6<Dual> eta = x.head<6>();
    const Vec6<Dual> v_r = x.tail<6>();
    const signals::Reference ref = sc.reference->Evaluate(t);
    control::kernels::FstsmcStepOf<Dual> step;
    if (control::kernels::FstsmcLaw<Dual>(vehicle, gains, eta, v_r, ref, zero, zero, zero, zeta, &step) !=
        StepStatus::kOk) {
      return false;
    }
    const model::AllocationOf<Dual> alloc = model::detail::AllocateOf<Dual>(layout, step.tau);
    if (!AllFiniteOf(alloc.u) || !AllFiniteOf(alloc.tau_applied)) return false;
    if (k % kTrackingLogStride == 0) {
      // The error of the row (η − η_d of the true state) is the controller's e: the measurement is the state.
      out->sums.Add(t, step.e, alloc.u_command, layout, weights.saturation_width, out->sample_period);
      if (out->samples == 0) {
        out->total_variation = DualThrust::Constant(alloc.u.size(), Dual(0.0, DualLanes::Zero()));
      } else {
        for (Eigen::Index i = 0; i < alloc.u.size(); ++i) {
          out->total_variation[i] += ScalarOps<Dual>::Abs(Dual(alloc.u[i] - last_u[i]));
        }
      }
      last_u = alloc.u;
      ++out->samples;
    }
    if (k == n_periods) break;
    // The plant over [t_k, t_k+1] with τ_applied held, cut at the (observer) sub-samples as Rk4Plant::AdvanceTo.
    const double t_next = static_cast<double>(k + 1) * dt;
    for (int j = 1; j <= n_sub; ++j) {
      const double t_sub = j == n_sub ? t_next : t + static_cast<double>(j) * h_sub;
      const double span = t_sub - t_plant;
      const double n_real = std::ceil(span / max_step - 1e-6);
      const long n = n_real < 1.0 ? 1 : static_cast<long>(n_real);
      const double h = span / static_cast<double>(n);
      const double t0 = t_plant;
      for (long i = 0; i < n; ++i) {
        const double ti = t0 + static_cast<double>(i) * h;
        sim::PlantModel::Signals mid;
        const auto rhs = [&](int stage, const Vec12<Dual>& at, Vec12<Dual>* kk) noexcept {
          if (stage == 0) return plant.DerivativeOf<Dual>(at, alloc.tau_applied, plant.EvaluateSignals(ti), kk);
          if (stage == 1) mid = plant.EvaluateSignals(ti + 0.5 * h);
          if (stage < 3) return plant.DerivativeOf<Dual>(at, alloc.tau_applied, mid, kk);
          return plant.DerivativeOf<Dual>(at, alloc.tau_applied, plant.EvaluateSignals(ti + h), kk);
        };
        Vec12<Dual> xs;
        if (sim::Rk4Step(&x, h, rhs, &xs).stage >= 0) return false;
        t_plant = i + 1 == n ? t_sub : t0 + static_cast<double>(i + 1) * h;
      }
    }
    zeta += dt * step.zeta_dot;  // ζ_{k+1} = ζ_k + Δt ζ̇_k [Paper, Eq. (41)]
  }
  return true;
}

/// The gain of x_j as a Dual: value e^(x_j) (GainsOf), derivative e^(x_j) in `lane` (∂e^y/∂y), or none.
Dual GainVariable(double gain, int lane) {
  DualLanes d = DualLanes::Zero();
  if (lane >= 0) d[lane] = gain;
  return Dual(gain, d);
}

}  // namespace

TrackingTerms TrackingJacobian::Column(int j) const {
  TrackingTerms t;
  t.rmse = rmse.col(j);
  t.itse = itse.col(j);
  t.total_variation = total_variation[j];
  t.smooth_saturation = smooth_saturation[j];
  return t;
}

bool TrackingEvaluator::Differentiable() const noexcept {
  return scenario_.default_observer == "none" && scenario_.noise_sigma.isZero(0.0) &&
         options_.attitude == sim::AttitudeKind::kEuler;
}

std::optional<TrackingJacobian> TrackingEvaluator::SimulateWithGradient(const control::FstsmcGains& gains,
                                                                        const std::vector<int>& variables,
                                                                        int threads) {
  if (!Differentiable()) {
    throw InputError("--gradient", "exact",
                     "central or forward for scenario " + scenario_.name +
                         " (exact needs observer none and no measurement noise)");
  }
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  const int n_vars = static_cast<int>(variables.size());
  const int chunks = std::max(1, (n_vars + kDualLanes - 1) / kDualLanes);
  std::vector<DualRun> runs(static_cast<std::size_t>(chunks));
  std::vector<char> ok(static_cast<std::size_t>(chunks), 0);
  const auto work = [&](int first, int stride) {
    for (int c = first; c < chunks; c += stride) {
      // Lane l of chunk c carries variable variables[c·kDualLanes + l].
      control::kernels::FstsmcGainsOf<Dual> g;
      Vec6<Dual>* vec[kGainsPerDof] = {&g.c, &g.k1, &g.k2, &g.k3, &g.k4};
      const Vector6* value[kGainsPerDof] = {&gains.C, &gains.K1, &gains.K2, &gains.K3, &gains.K4};
      const auto lane_of = [&](int var) {
        for (int l = 0; l < kDualLanes; ++l) {
          const int k = c * kDualLanes + l;
          if (k < n_vars && variables[static_cast<std::size_t>(k)] == var) return l;
        }
        return -1;
      };
      for (int i = 0; i < kDof; ++i) {
        for (int j = 0; j < kGainsPerDof; ++j) (*vec[j])[i] = GainVariable((*value[j])[i], lane_of(kGainsPerDof * i + j));
      }
      const int m_lane = lane_of(kMIndex);
      DualLanes dm = DualLanes::Zero();
      if (m_lane >= 0) dm[m_lane] = 1.0;
      const Dual m(gains.m, dm);
      g.neg_inv_m = -1.0 / m;
      ok[static_cast<std::size_t>(c)] =
          RunDual(scenario_, vehicle_, layout_, options_, weights_, g, &runs[static_cast<std::size_t>(c)]) ? 1 : 0;
      ++simulations_;
    }
  };
  const int n_threads = std::max(1, std::min({threads, chunks, 64}));
  std::vector<std::thread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(work, t, n_threads);
  work(0, n_threads);
  for (std::thread& t : pool) t.join();
  for (char o : ok) {
    if (!o) return std::nullopt;
  }

  TrackingJacobian out;
  for (int c = 0; c < chunks; ++c) {
    const DualRun& r = runs[static_cast<std::size_t>(c)];
    if (r.samples == 0) return std::nullopt;
    const double n = static_cast<double>(r.samples);
    const double duration = n * r.sample_period;
    Vec6<Dual> rmse;
    for (int i = 0; i < kDof; ++i) rmse[i] = ScalarOps<Dual>::Sqrt(Dual(r.sums.e2[i] / n));
    const Dual smooth = r.sums.smooth / n;
    Dual tv(0.0, DualLanes::Zero());
    for (Eigen::Index i = 0; i < r.total_variation.size(); ++i) tv += r.total_variation[i] / duration;
    if (c == 0) {
      out.terms.rmse = ValuesOf(rmse);
      out.terms.itse = ValuesOf(r.sums.te2);
      out.terms.smooth_saturation = smooth.value();
      out.terms.total_variation = tv.value();
    }
    for (int l = 0; l < kDualLanes; ++l) {
      const int k = c * kDualLanes + l;
      if (k >= n_vars) break;
      const int j = variables[static_cast<std::size_t>(k)];
      for (int i = 0; i < kDof; ++i) {
        out.rmse(i, j) = rmse[i].derivatives()[l];
        out.itse(i, j) = r.sums.te2[i].derivatives()[l];
      }
      out.total_variation[j] = tv.derivatives()[l];
      out.smooth_saturation[j] = smooth.derivatives()[l];
    }
  }
  if (!(out.terms.rmse.allFinite() && out.rmse.allFinite() && out.itse.allFinite() &&
        out.total_variation.allFinite() && out.smooth_saturation.allFinite())) {
    return std::nullopt;
  }
  return out;
}

}  // namespace uuvsmc::tune
