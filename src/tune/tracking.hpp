// Internal: the tracking objective's simulator, set up once (vehicle, thruster layout, scenario, options) and run
// once per evaluation.
#pragma once

#include <array>
#include <atomic>
#include <limits>
#include <optional>
#include <vector>

#include "uuvsmc/core/dual.hpp"
#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/run_types.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

/// Sample stride of the tracking terms: every kTrackingLogStride-th control period (an odd stride keeps period-2
/// chattering visible in the total variation; docs/tuning.md).
inline constexpr int kTrackingLogStride = 5;

/// The per-sample sums of the tracking terms, for a scalar type S (double in the objective's sink, Dual in its
/// exact gradient): Σe², Σ t e² Δt_s (ITSE, rectangle rule on the samples) and the smooth count of saturated
/// samples Σσ(excess/w_σ), σ(x) = 1/(1 + e^(−x)), with the excess of the command u = B_W⁺τ_cmd over its range,
/// max_i max(u_i − max_i, min_i − u_i) (for symmetric equal limits ±u_max it is max_i |u_i| − u_max bit for bit:
/// each term is |u_i| − u_max, and rounding x − u_max is monotone in x).
template <class S>
struct TrackingSums {
  Vec6<S> e2{Vec6<S>::Zero()};
  Vec6<S> te2{Vec6<S>::Zero()};
  S smooth{0.0};

  /// `excess_width` > 0 (the smooth surrogate, TrackingSmoothing::excess_width) replaces the max of the excess
  /// by its log-sum-exp over the 2n terms, w·ln Σ e^(x_j/w) (formed about the max: ≥ the max, by ≤ w ln 2n).
  /// Returns the sample's excess (the argument of σ; the Gauss-Newton Hessian's residual).
  template <class U>
  S Add(double t, const Vec6<S>& error, const U& u_command, const model::ThrusterLayout& layout,
           double saturation_width, double sample_period, double excess_width = 0.0) noexcept {
    for (int i = 0; i < kDof; ++i) {
      const S ei2 = error[i] * error[i];
      e2[i] += ei2;
      te2[i] += t * ei2 * sample_period;  // ∫ t e² dt, rectangle rule on the control samples
    }
    const auto max = [](const S& a, const S& b) { return a < b ? b : a; };  // std::max's choice
    const ThrusterVector& lo = layout.min_thrust();
    const ThrusterVector& hi = layout.max_thrust();
    S excess = ScalarOps<S>::Constant(-std::numeric_limits<double>::infinity());
    for (Eigen::Index i = 0; i < u_command.size(); ++i) {
      const S ui = u_command[i];
      excess = max(excess, max(S(ui - hi[i]), S(lo[i] - ui)));
    }
    if (excess_width > 0.0) {
      const double top = ScalarOps<S>::Value(excess);
      S sum = ScalarOps<S>::Constant(0.0);
      for (Eigen::Index i = 0; i < u_command.size(); ++i) {
        const S ui = u_command[i];
        sum += ScalarOps<S>::Exp(S((ui - hi[i] - top) / excess_width)) +
               ScalarOps<S>::Exp(S((lo[i] - ui - top) / excess_width));
      }
      excess = top + excess_width * ScalarOps<S>::Log(sum);
    }
    smooth += 1.0 / (1.0 + ScalarOps<S>::Exp(S(-excess / saturation_width)));
    return excess;
  }
};

/// A Hessian (or its approximation) ∇²T in x (VariablesOf) of each term T of TrackingTerms, rows and columns of
/// variables not differentiated 0. Two sources: the generalised Gauss-Newton (GGN) matrices of the gradient's Dual
/// run (docs/tuning.md "Gauss-Newton Hessian"; positive semidefinite: each sum Σ_t φ(r_t) contributes
/// Σ_t φ''(r_t) ∇r_t ∇r_tᵀ, RMSE = √(Σe²/N) gets its outer chain rule, (G_Ē/2 − ∇RMSE ∇RMSEᵀ)/RMSE, PSD by
/// Cauchy–Schwarz), or forward differences of the exact Jacobian (GainProblem, "Differenced exact gradient").
struct TrackingTermHessians {
  using Matrix = Eigen::Matrix<double, kVariables, kVariables>;
  std::array<Matrix, kDof> rmse;
  std::array<Matrix, kDof> itse;
  Matrix total_variation{Matrix::Zero()};
  Matrix smooth_saturation{Matrix::Zero()};
  TrackingTermHessians() {
    for (Matrix& m : rmse) m.setZero();
    for (Matrix& m : itse) m.setZero();
  }
  /// Σ_k (∂f/∂T_k) H_k for f affine in the terms (TrackingCost, the performance rows): ∂f/∂T_k = f(unit_k) − f(0).
  template <class F>
  [[nodiscard]] Matrix Combine(F&& f) const {
    const double f0 = f(TrackingTerms{});
    Matrix out = Matrix::Zero();
    const auto add = [&](TrackingTerms unit, const Matrix& h) {
      const double c = f(unit) - f0;
      if (c != 0.0) out += c * h;
    };
    for (int i = 0; i < kDof; ++i) {
      TrackingTerms u;
      u.rmse[i] = 1.0;
      add(u, rmse[static_cast<std::size_t>(i)]);
      TrackingTerms v;
      v.itse[i] = 1.0;
      add(v, itse[static_cast<std::size_t>(i)]);
    }
    TrackingTerms tv;
    tv.total_variation = 1.0;
    add(tv, total_variation);
    TrackingTerms sat;
    sat.smooth_saturation = 1.0;
    add(sat, smooth_saturation);
    return out;
  }
};

/// The per-sample quantities r_t of the tracking sums of one double run of the tuner's own loop
/// (TrackingEvaluator::SampleResiduals; the second algorithm the Gauss-Newton test builds its matrices from).
struct TrackingResiduals {
  std::vector<double> t;          ///< sample times
  std::vector<Vector6> error;     ///< e_t
  std::vector<double> excess;     ///< the argument of σ
  std::vector<Eigen::VectorXd> delta_u;  ///< u_t − u_{t−1} per thruster (from the second sample on)
  long samples{0};
  double sample_period{0.0};
};

/// How the tracking objective's gradient is computed (TuneOptions::gradient).
class TrackingEvaluator {
 public:
  /// Simulates `vehicle` (plant and nominal model) with `layout`.
  /// @throws InputError from scenario.Validate() or the vehicle's, or naming "observer" when the scenario's default observer is not
  ///         a registered kind.
  TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights, const model::VehicleParams& vehicle,
                    model::ThrusterLayout layout);
  /// Model mismatch (robust tuning, docs/tuning.md "Robust objectives"): the controller and the observer use
  /// `nominal`, the plant integrates `plant` (registry::RunClosedLoop's two-vehicle form).
  TrackingEvaluator(scenario::Scenario scenario, TrackingWeights weights, const model::VehicleParams& nominal,
                    const model::VehicleParams& plant, model::ThrusterLayout layout);
  /// One run of FSTSMC with `gains` and the scenario's default observer (paper's observer gains), through the
  /// registry's dispatch (registry::RunClosedLoop); nullopt when the gains are invalid or the run fails.
  /// Thread-safe: the members are only read.
  [[nodiscard]] std::optional<TrackingTerms> Simulate(const control::FstsmcGains& gains);
  /// The terms at `gains` and their Jacobian with respect to the variables `variables` (indices into x of
  /// VariablesOf: log-gains, m) by forward-mode AD through the same discretised loop (RK4, one step per control
  /// period, FSTSMC, allocation with clipping, the tracking sums; docs/tuning.md "Exact gradient"): ⌈n/kDualLanes⌉
  /// runs, spread over `threads`. nullopt when the gains are invalid or the run fails.
  /// @throws InputError ("--gradient") when the scenario has an observer or measurement noise (not differentiated).
  /// `lanes`: derivative lanes per Dual run, 8 (kDualLanes), 16 or 32 (another value: 8); docs/tuning.md "cost
  /// per lane count". `gauss_newton` ≠ nullptr: also the terms' Gauss-Newton matrices from the same run (all
  /// `variables` in one run; @throws InputError ("--hessian") when they exceed `lanes`).
  [[nodiscard]] std::optional<TrackingJacobian> SimulateWithGradient(const control::FstsmcGains& gains,
                                                                     const std::vector<int>& variables,
                                                                     int threads, int lanes = kDualLanes,
                                                                     TrackingTermHessians* gauss_newton = nullptr);
  /// True when SimulateWithGradient can differentiate this scenario (observer none, no measurement noise).
  [[nodiscard]] bool Differentiable() const noexcept;
  /// From now on Simulate and SimulateWithGradient run the smooth surrogate (docs/tuning.md "Smooth surrogate"):
  /// the tuner's own loop (RK4, FSTSMC, allocation, the tracking sums) at double or Dual with the widths of
  /// `smoothing`, ε_i relative to the RMS of s_i in the exact run of `reference`. Inactive widths: the exact
  /// loop again. @throws InputError ("--smoothing") when the scenario is not Differentiable() or the reference
  /// run fails.
  void SetSmoothing(const TrackingSmoothing& smoothing, const control::FstsmcGains& reference);
  [[nodiscard]] const TrackingSmoothing& smoothing() const noexcept { return smoothing_; }
  /// The absolute boundary layers ε_i of ⌈s⌋^a (0 when the surrogate is off).
  [[nodiscard]] const Vector6& epsilon() const noexcept { return epsilon_; }
  /// One run of the exact loop (the registry's dispatch, as Simulate without smoothing), whatever the smoothing:
  /// the re-check of the returned gains.
  [[nodiscard]] std::optional<TrackingTerms> SimulateExact(const control::FstsmcGains& gains);
  /// One run of the tuner's own loop at double with the current smoothing (also with none: the second
  /// implementation of the exact loop that the tests compare Simulate with). nullopt as Simulate.
  [[nodiscard]] std::optional<TrackingTerms> SimulateOwnLoop(const control::FstsmcGains& gains);
  /// The RMS of each s_i over the samples of the own loop's exact run of `gains` (the scale of ε).
  [[nodiscard]] std::optional<Vector6> SlidingScale(const control::FstsmcGains& gains);
  /// The per-sample quantities of the own loop's double run at `gains` with the current smoothing; nullopt as
  /// SimulateOwnLoop.
  [[nodiscard]] std::optional<TrackingResiduals> SampleResiduals(const control::FstsmcGains& gains);
  [[nodiscard]] int simulations() const noexcept { return simulations_.load(); }

 private:
  scenario::Scenario scenario_;
  TrackingWeights weights_;
  model::Vehicle vehicle_;
  std::optional<model::Vehicle> plant_;  ///< the plant's vehicle under model mismatch
  /// The vehicle the plant integrates: plant_ under model mismatch, else vehicle_.
  [[nodiscard]] const model::Vehicle& PlantVehicle() const noexcept { return plant_ ? *plant_ : vehicle_; }
  model::ThrusterLayout layout_;
  sim::SimOptions options_;
  registry::GainSet gains_;  ///< the paper's observer gains; the controller's are set per run
  TrackingSmoothing smoothing_;
  Vector6 epsilon_{Vector6::Zero()};
  std::atomic<int> simulations_{0};  ///< Simulate is called from several threads (finite differences)
};

}  // namespace uuvsmc::tune
