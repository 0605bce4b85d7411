// The exact gradient of the tracking objective (docs/tuning.md "Exact gradient"): forward-mode AD (core/dual.hpp)
// through the discretised closed loop the objective simulates, with the library's own kernels instantiated for
// Dual: RK4 (sim::Rk4Step, sim::PlantModel::DerivativeOf), FSTSMC (control::kernels::FstsmcLaw), allocation with
// clipping (model::detail::AllocateOf) and the tracking sums (TrackingSums). The sequencing is that of
// sim::RunClosedLoop for the objective's settings (RK4 with one step per control period, no observer, no noise).
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>

#include <vector>

#include "parallel.hpp"
#include "tracking.hpp"
#include "uuvsmc/control/fstsmc_kernels.hpp"
#include "uuvsmc/core/dual.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::tune {
namespace {

template <class S>
using ThrustOf = typename model::AllocationOf<S>::Thrust;

/// The terms of one run as scalars S (before the square roots and the division by the sample count).
template <class S>
struct RunOf {
  TrackingSums<S> sums;
  ThrustOf<S> total_variation;
  long samples{0};
  long saturated{0};  ///< samples with a thruster at its limit (the exact clip's mask)
  Vec6<double> s2{Vec6<double>::Zero()};  ///< Σ s_i² over the samples (values): the scale of ε
  double sample_period{0.0};
};

/// RunLoopOf's per-sample hook when nothing but the sums is wanted (the plain runs: no cost).
struct NoHook {};

/// RunLoopOf's hook of a Dual run with L lanes that accumulates the Gauss-Newton matrices of the sums
/// (docs/tuning.md "Gauss-Newton Hessian"): Σ_t φ''(r_t) ∇r_t ∇r_tᵀ per sum, in the lanes (L × L, fixed size: no
/// allocation per sample).
template <int L>
struct GaussNewtonHook {
  using D = DualOf<L>;
  using M = Eigen::Matrix<double, L, L>;
  std::array<M, kDof> e2;   ///< φ = e², φ'' = 2
  std::array<M, kDof> te2;  ///< φ = t e² Δt_s, φ'' = 2 t Δt_s
  M tv{M::Zero()};          ///< φ = √(Δu² + δ²) − δ, φ'' = δ²/(Δu² + δ²)^(3/2); 0 for the exact |Δu| (δ = 0)
  M smooth{M::Zero()};      ///< φ = σ(x/w), φ'' = σ(1−σ)(1−2σ)/w² where ≥ 0 (x ≤ 0), else dropped
  double saturation_width{1.0};
  double tv_delta{0.0};
  GaussNewtonHook() {
    for (M& m : e2) m.setZero();
    for (M& m : te2) m.setZero();
  }
  void OnSample(double t, double sample_period, const Vec6<D>& e, const D& excess) noexcept {
    for (int i = 0; i < kDof; ++i) {
      const auto& g = e[i].derivatives();
      e2[static_cast<std::size_t>(i)].noalias() += 2.0 * g * g.transpose();
      te2[static_cast<std::size_t>(i)].noalias() += (2.0 * t * sample_period) * g * g.transpose();
    }
    const double w = saturation_width;
    const double sigma = 1.0 / (1.0 + std::exp(-excess.value() / w));
    const double curvature = sigma * (1.0 - sigma) * (1.0 - 2.0 * sigma) / (w * w);
    if (curvature > 0.0) smooth.noalias() += curvature * excess.derivatives() * excess.derivatives().transpose();
  }
  void OnDeltaU(const D& d) noexcept {
    if (!(tv_delta > 0.0)) return;
    const double q = d.value() * d.value() + tv_delta * tv_delta;
    const double curvature = tv_delta * tv_delta / (q * std::sqrt(q));
    tv.noalias() += curvature * d.derivatives() * d.derivatives().transpose();
  }
};

/// RunLoopOf's hook of a double run that records the per-sample quantities (TrackingEvaluator::SampleResiduals).
struct RecordHook {
  TrackingResiduals* out;
  void OnSample(double t, double, const Vec6<double>& e, double excess) {
    out->t.push_back(t);
    out->error.push_back(e);
    out->excess.push_back(excess);
  }
  void OnDeltaU(const Eigen::VectorXd& d) { out->delta_u.push_back(d); }
};

/// sp_w(z) = w ln(1 + e^(z/w)), formed without overflow.
template <class S>
S Softplus(const S& z, double w) noexcept {
  const double v = ScalarOps<S>::Value(z);
  if (v > 0.0) return z + w * ScalarOps<S>::Log(S(1.0 + ScalarOps<S>::Exp(S(-z / w))));
  return w * ScalarOps<S>::Log(S(1.0 + ScalarOps<S>::Exp(S(z / w))));
}

/// The closed loop of sim::detail::RunLoop for the tracking objective's settings (RK4 with h_max = dt/rk4_substeps,
/// no observer, no noise, Euler attitude), with every quantity that depends on the gains an S (double: the tuner's
/// own double run of the surrogate; a Dual: its exact gradient), and the smooth surrogate's pieces where
/// `smoothing` has a width (`epsilon` the absolute ε_i, or nullptr). false when the run stops (a state check, a
/// kinematics singularity or a non-finite value), as the double run would. `hook` (a Hook other than NoHook, not
/// null) sees every sample's errors and excess and every Δu of the total variation.
/// `plant_vehicle`: the vehicle the plant integrates (`vehicle` itself without model mismatch).
template <class S, class Hook = NoHook>
bool RunLoopOf(const scenario::Scenario& sc, const model::Vehicle& vehicle, const model::Vehicle& plant_vehicle,
               const model::ThrusterLayout& layout,
               const sim::SimOptions& options, const TrackingWeights& weights, const TrackingSmoothing& smoothing,
               const Vector6* epsilon, const control::kernels::FstsmcGainsOf<S>& gains, RunOf<S>* out,
               Hook* hook = nullptr) {
  constexpr bool kHooked = !std::is_same_v<Hook, NoHook>;
  const double dt = sc.dt;
  const int n_sub = sc.observer_substeps;
  const double h_sub = dt / static_cast<double>(n_sub);
  const long n_periods = sim::detail::NumberOfPeriods(sc.t_end, dt);
  const double max_step = dt / static_cast<double>(options.rk4_substeps);
  // The controller uses `vehicle` (the nominal model), the plant integrates `plant_vehicle` (the same vehicle
  // unless the evaluator has a model mismatch, as registry::RunClosedLoop's two-vehicle form).
  const sim::PlantModel plant(plant_vehicle, sc.current, sc.disturbance);
  const ThrusterVector& lo = layout.min_thrust();
  const ThrusterVector& hi = layout.max_thrust();
  const double w_clip = smoothing.clip_width;
  const double delta = smoothing.tv_delta;
  Vector12 x0;
  x0 << sc.eta0, sc.v_r0;
  Vec12<S> x = Lift<S>(x0);
  double t_plant = 0.0;
  const Vec6<S> zero = Lift<S>(Vector6(Vector6::Zero()));
  Vec6<S> zeta = zero;
  ThrustOf<S> last_u;
  out->sample_period = dt * kTrackingLogStride;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (sim::detail::CheckState(ValuesOf(x), options.divergence, true) != sim::RunStatusCode::kOk) return false;
    // The measurement is the state (no noise); without an observer every estimate, hence v̂̇_f, is 0.
    const Vec6<S> eta = x.template head<6>();
    const Vec6<S> v_r = x.template tail<6>();
    const signals::Reference ref = sc.reference->Evaluate(t);
    control::kernels::FstsmcStepOf<S> step;
    if (control::kernels::FstsmcLaw<S>(vehicle, gains, eta, v_r, ref, zero, zero, zero, zeta, &step, epsilon) !=
        StepStatus::kOk) {
      return false;
    }
    model::AllocationOf<S> alloc = model::detail::AllocateOf<S>(layout, step.tau);
    if (w_clip > 0.0) {
      // The smooth clip u − sp(u − hi) + sp(lo − u) and τ = B u (docs/tuning.md "Smooth surrogate").
      const auto& b = layout.configuration();
      Vec6<S> tau = zero;
      for (Eigen::Index i = 0; i < alloc.u_command.size(); ++i) {
        const S ui = alloc.u_command[i];
        alloc.u[i] = ui - Softplus<S>(S(ui - hi[i]), w_clip) + Softplus<S>(S(lo[i] - ui), w_clip);
        for (int r = 0; r < 6; ++r) tau[r] += b(r, i) * alloc.u[i];
      }
      alloc.tau_applied = tau;
    }
    if (!AllFiniteOf(alloc.u) || !AllFiniteOf(alloc.tau_applied)) return false;
    if (k % kTrackingLogStride == 0) {
      // The error of the row (η − η_d of the true state) is the controller's e: the measurement is the state.
      const S excess = out->sums.Add(t, step.e, alloc.u_command, layout, weights.saturation_width,
                                     out->sample_period, smoothing.excess_width);
      if constexpr (kHooked) hook->OnSample(t, out->sample_period, step.e, excess);
      for (int i = 0; i < kDof; ++i) out->s2[i] += ValueOf(step.s[i]) * ValueOf(step.s[i]);
      if (alloc.saturated_mask != 0) ++out->saturated;
      if (out->samples == 0) {
        out->total_variation = ThrustOf<S>::Constant(alloc.u.size(), ScalarOps<S>::Constant(0.0));
      } else {
        if constexpr (std::is_same_v<Hook, RecordHook>) hook->OnDeltaU(Eigen::VectorXd(alloc.u - last_u));
        for (Eigen::Index i = 0; i < alloc.u.size(); ++i) {
          const S d = alloc.u[i] - last_u[i];
          if constexpr (kHooked && !std::is_same_v<Hook, RecordHook>) hook->OnDeltaU(d);
          out->total_variation[i] +=
              delta > 0.0 ? S(ScalarOps<S>::Sqrt(S(d * d + delta * delta)) - delta) : ScalarOps<S>::Abs(d);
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
        const auto rhs = [&](int stage, const Vec12<S>& at, Vec12<S>* kk) noexcept {
          if (stage == 0) return plant.DerivativeOf<S>(at, alloc.tau_applied, plant.EvaluateSignals(ti), kk);
          if (stage == 1) mid = plant.EvaluateSignals(ti + 0.5 * h);
          if (stage < 3) return plant.DerivativeOf<S>(at, alloc.tau_applied, mid, kk);
          return plant.DerivativeOf<S>(at, alloc.tau_applied, plant.EvaluateSignals(ti + h), kk);
        };
        Vec12<S> xs;
        if (sim::Rk4Step(&x, h, rhs, &xs).stage >= 0) return false;
        t_plant = i + 1 == n ? t_sub : t0 + static_cast<double>(i + 1) * h;
      }
    }
    zeta += dt * step.zeta_dot;  // ζ_{k+1} = ζ_k + Δt ζ̇_k [Paper, Eq. (41)]
  }
  return true;
}

/// The gain of x_j as a Dual of L lanes: value e^(x_j) (GainsOf), derivative e^(x_j) in `lane` (∂e^y/∂y), or none.
template <int L>
DualOf<L> GainVariable(double gain, int lane) {
  Eigen::Matrix<double, L, 1> d = Eigen::Matrix<double, L, 1>::Zero();
  if (lane >= 0) d[lane] = gain;
  return DualOf<L>(gain, d);
}

/// The double gains of (41).
control::kernels::FstsmcGainsOf<double> DoubleGains(const control::FstsmcGains& g) {
  control::kernels::FstsmcGainsOf<double> k;
  k.c = g.C;
  k.k1 = g.K1;
  k.k2 = g.K2;
  k.k3 = g.K3;
  k.k4 = g.K4;
  k.neg_inv_m = -1.0 / g.m;
  return k;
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

namespace {

/// The terms of a finished double run of RunLoopOf.
TrackingTerms TermsOf(const RunOf<double>& r) {
  TrackingTerms t;
  const double n = static_cast<double>(r.samples);
  for (int i = 0; i < kDof; ++i) t.rmse[i] = std::sqrt(r.sums.e2[i] / n);
  t.itse = r.sums.te2;
  t.smooth_saturation = r.sums.smooth / n;
  const double duration = n * r.sample_period;
  double tv = 0.0;
  for (Eigen::Index i = 0; i < r.total_variation.size(); ++i) tv += r.total_variation[i] / duration;
  t.total_variation = tv;
  t.saturation_fraction = static_cast<double>(r.saturated) / n;
  return t;
}

}  // namespace

std::optional<TrackingTerms> TrackingEvaluator::SimulateOwnLoop(const control::FstsmcGains& gains) {
  ++simulations_;
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  RunOf<double> r;
  if (!RunLoopOf<double>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, smoothing_,
                         smoothing_.epsilon > 0.0 ? &epsilon_ : nullptr, DoubleGains(gains), &r) ||
      r.samples == 0) {
    return std::nullopt;
  }
  TrackingTerms t = TermsOf(r);
  if (!(t.rmse.allFinite() && t.itse.allFinite() && std::isfinite(t.total_variation) &&
        std::isfinite(t.smooth_saturation))) {
    return std::nullopt;
  }
  return t;
}

std::optional<Vector6> TrackingEvaluator::SlidingScale(const control::FstsmcGains& gains) {
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  RunOf<double> r;
  if (!RunLoopOf<double>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, TrackingSmoothing{}, nullptr,
                         DoubleGains(gains), &r) ||
      r.samples == 0) {
    return std::nullopt;
  }
  return Vector6((r.s2 / static_cast<double>(r.samples)).cwiseSqrt());
}

std::optional<TrackingResiduals> TrackingEvaluator::SampleResiduals(const control::FstsmcGains& gains) {
  try {
    gains.Validate();
  } catch (const InputError&) {
    return std::nullopt;
  }
  TrackingResiduals res;
  RecordHook hook{&res};
  RunOf<double> r;
  if (!RunLoopOf<double, RecordHook>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, smoothing_,
                                     smoothing_.epsilon > 0.0 ? &epsilon_ : nullptr, DoubleGains(gains), &r, &hook) ||
      r.samples == 0) {
    return std::nullopt;
  }
  res.samples = r.samples;
  res.sample_period = r.sample_period;
  return res;
}

void TrackingEvaluator::SetSmoothing(const TrackingSmoothing& smoothing, const control::FstsmcGains& reference) {
  if (!smoothing.active()) {
    smoothing_ = TrackingSmoothing{};
    epsilon_.setZero();
    return;
  }
  if (!Differentiable()) {
    throw InputError("--smoothing", FormatValue(smoothing.epsilon),
                     "0 for scenario " + scenario_.name +
                         " (the smooth surrogate needs observer none and no measurement noise)");
  }
  epsilon_.setZero();
  if (smoothing.epsilon > 0.0) {
    const std::optional<Vector6> scale = SlidingScale(reference);
    if (!scale || !scale->allFinite()) throw InputError("reference", "gains", "reference gains whose tracking run succeeds");
    for (int i = 0; i < kDof; ++i) epsilon_[i] = smoothing.epsilon * ((*scale)[i] > 0.0 ? (*scale)[i] : 1.0);
  }
  smoothing_ = smoothing;
}

namespace {

/// The Dual runs of SimulateWithGradient with L lanes per run.
template <int L>
std::optional<TrackingJacobian> GradientWithLanes(const scenario::Scenario& sc, const model::Vehicle& vehicle,
                                                  const model::Vehicle& plant_vehicle,
                                                  const model::ThrusterLayout& layout,
                                                  const sim::SimOptions& options, const TrackingWeights& weights,
                                                  const TrackingSmoothing& smoothing, const Vector6* epsilon,
                                                  const control::FstsmcGains& gains,
                                                  const std::vector<int>& variables, int threads,
                                                  std::atomic<int>* simulations, TrackingTermHessians* gauss_newton) {
  using D = DualOf<L>;
  using Lanes = Eigen::Matrix<double, L, 1>;
  const int n_vars = static_cast<int>(variables.size());
  const int chunks = std::max(1, (n_vars + L - 1) / L);
  std::vector<RunOf<D>> runs(static_cast<std::size_t>(chunks));
  std::vector<char> ok(static_cast<std::size_t>(chunks), 0);
  // The Gauss-Newton matrices need every variable in one run (the cross terms of two runs' lanes are not formed).
  std::unique_ptr<GaussNewtonHook<L>> hook;
  if (gauss_newton != nullptr) {
    hook = std::make_unique<GaussNewtonHook<L>>();
    hook->saturation_width = weights.saturation_width;
    hook->tv_delta = smoothing.tv_delta;
  }
  ParallelFor(static_cast<std::size_t>(chunks), threads, [&](std::size_t chunk) {
    const int c = static_cast<int>(chunk);
    // Lane l of chunk c carries variable variables[c·L + l].
    control::kernels::FstsmcGainsOf<D> g;
    Vec6<D>* vec[kGainsPerDof] = {&g.c, &g.k1, &g.k2, &g.k3, &g.k4};
    const Vector6* value[kGainsPerDof] = {&gains.C, &gains.K1, &gains.K2, &gains.K3, &gains.K4};
    const auto lane_of = [&](int var) {
      for (int l = 0; l < L; ++l) {
        const int k = c * L + l;
        if (k < n_vars && variables[static_cast<std::size_t>(k)] == var) return l;
      }
      return -1;
    };
    for (int i = 0; i < kDof; ++i) {
      for (int j = 0; j < kGainsPerDof; ++j) {
        (*vec[j])[i] = GainVariable<L>((*value[j])[i], lane_of(kGainsPerDof * i + j));
      }
    }
    const int m_lane = lane_of(kMIndex);
    Lanes dm = Lanes::Zero();
    if (m_lane >= 0) dm[m_lane] = 1.0;
    const D m(gains.m, dm);
    g.neg_inv_m = -1.0 / m;
    ok[static_cast<std::size_t>(c)] =
        (hook ? RunLoopOf<D, GaussNewtonHook<L>>(sc, vehicle, plant_vehicle, layout, options, weights, smoothing, epsilon, g,
                                                &runs[static_cast<std::size_t>(c)], hook.get())
              : RunLoopOf<D>(sc, vehicle, plant_vehicle, layout, options, weights, smoothing, epsilon, g,
                             &runs[static_cast<std::size_t>(c)]))
            ? 1
            : 0;
    ++*simulations;
  });
  for (char o : ok) {
    if (!o) return std::nullopt;
  }

  TrackingJacobian out;
  for (int c = 0; c < chunks; ++c) {
    const RunOf<D>& r = runs[static_cast<std::size_t>(c)];
    if (r.samples == 0) return std::nullopt;
    const double n = static_cast<double>(r.samples);
    const double duration = n * r.sample_period;
    Vec6<D> rmse;
    for (int i = 0; i < kDof; ++i) rmse[i] = ScalarOps<D>::Sqrt(D(r.sums.e2[i] / n));
    const D smooth = r.sums.smooth / n;
    D tv(0.0, Lanes::Zero());
    for (Eigen::Index i = 0; i < r.total_variation.size(); ++i) tv += r.total_variation[i] / duration;
    if (c == 0) {
      out.terms.rmse = ValuesOf(rmse);
      out.terms.itse = ValuesOf(r.sums.te2);
      out.terms.smooth_saturation = smooth.value();
      out.terms.total_variation = tv.value();
      out.terms.saturation_fraction = static_cast<double>(r.saturated) / n;
    }
    for (int l = 0; l < L; ++l) {
      const int k = c * L + l;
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
  if (hook) {
    // The sums' matrices through the outer functions (docs/tuning.md "Gauss-Newton Hessian"), lane l → x_{variables[l]}.
    const RunOf<D>& r = runs[0];
    const double n = static_cast<double>(r.samples);
    const double duration = n * r.sample_period;
    TrackingTermHessians& gn = *gauss_newton;
    gn = TrackingTermHessians{};
    const auto scatter = [&](const Eigen::Matrix<double, L, L>& lanes, TrackingTermHessians::Matrix* to) {
      for (int a = 0; a < n_vars; ++a) {
        for (int b = 0; b < n_vars; ++b) {
          (*to)(variables[static_cast<std::size_t>(a)], variables[static_cast<std::size_t>(b)]) = lanes(a, b);
        }
      }
    };
    for (int i = 0; i < kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      // RMSE = √Ē, Ē = Σe²/N: ∇²RMSE ≈ (G_Ē/2 − ∇RMSE ∇RMSEᵀ)/RMSE (the GGN of ‖e‖/√N, PSD).
      const double rmse = out.terms.rmse[i];
      if (rmse > 0.0) {
        Lanes grad = Lanes::Zero();
        for (int l = 0; l < n_vars; ++l) grad[l] = out.rmse(i, variables[static_cast<std::size_t>(l)]);
        const Eigen::Matrix<double, L, L> h = (hook->e2[k] / (2.0 * n) - grad * grad.transpose()) / rmse;
        scatter(h, &gn.rmse[k]);
      }
      scatter(hook->te2[k], &gn.itse[k]);
    }
    scatter(Eigen::Matrix<double, L, L>(hook->tv / duration), &gn.total_variation);
    scatter(Eigen::Matrix<double, L, L>(hook->smooth / n), &gn.smooth_saturation);
  }
  return out;
}

}  // namespace

std::optional<TrackingJacobian> TrackingEvaluator::SimulateWithGradient(const control::FstsmcGains& gains,
                                                                        const std::vector<int>& variables,
                                                                        int threads, int lanes,
                                                                        TrackingTermHessians* gauss_newton) {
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
  const Vector6* eps = smoothing_.epsilon > 0.0 ? &epsilon_ : nullptr;
  const int run_lanes = lanes == 16 || lanes == 32 ? lanes : kDualLanes;
  if (gauss_newton != nullptr && static_cast<int>(variables.size()) > run_lanes) {
    throw InputError("--hessian", "gauss-newton",
                     "lbfgs for " + std::to_string(variables.size()) + " free variables in runs of " +
                         std::to_string(run_lanes) + " lanes (gauss-newton needs all of them in one Dual run)");
  }
  switch (lanes) {
    case 16:
      return GradientWithLanes<16>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, smoothing_, eps, gains,
                                   variables, threads, &simulations_, gauss_newton);
    case 32:
      return GradientWithLanes<32>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, smoothing_, eps, gains,
                                   variables, threads, &simulations_, gauss_newton);
    default:
      return GradientWithLanes<kDualLanes>(scenario_, vehicle_, PlantVehicle(), layout_, options_, weights_, smoothing_, eps, gains,
                                           variables, threads, &simulations_, gauss_newton);
  }
}

}  // namespace uuvsmc::tune
