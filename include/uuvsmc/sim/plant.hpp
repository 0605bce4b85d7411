/// @file
/// The continuous plant of the closed loop and its three integrators: CVODE (adaptive multistep, the default),
/// ARKODE's ERKStep (adaptive explicit Runge–Kutta) and fixed-step RK4.
///
/// State x = [η; v_r] ∈ R¹² (NED pose in m and rad, body velocity relative to the water in m/s and rad/s):
///   η̇   = J(η) v_r + v_f(t)                              [Paper, Eq. (6)]
///   v̇_r = M⁻¹ (τ_applied + τ_E(t) − f(v_r, η))           [Paper, Eq. (8)], docs/equations.md §3.3 items 1–2
/// with τ_applied the thrust wrench held constant over each control period (zero-order hold), v_f(t) the
/// scenario's current and τ_E(t) its disturbance.
///
/// With SimOptions::attitude = AttitudeKind::kQuaternion every integrator integrates z = [p_N; q; v_r] ∈ R¹³
/// instead (docs/equations.md §2.1), regular at θ = ±90°:
///   ṗ_N = R(q) v_r,lin + v_f,lin,   q̇ = ½ q ⊗ [0, ω],  ω = v_r,ang + T⁻¹(Θ(q)) v_f,ang   [Fossen 2011, Eq. (2.87)]
///   v̇_r as above, the restoring forces from the down axis R(q)ᵀe_z.
/// Normalisation policy: q ← q/‖q‖ at the start of every control period (BeginPeriod, where CVODE re-initialises
/// and ARKODE resets anyway), so within a period the solvers integrate the unconstrained ODE and their error test
/// covers all 13 components. The plant still reports the 12-vector x = [η; v_r] (state()), η's Euler angles
/// Θ(q) by the ZYX convention of model/kinematics.hpp with φ and ψ unwrapped to the multiple of 2π nearest their
/// previous values (a helix's ψ keeps turning as with kEuler), and q itself (quaternion()). No right-hand side of
/// this form refuses at θ = ±90° (no kEulerSingularity from the plant).
///
/// All integrators satisfy the concept sim::Plant at the end of this header (Reset, BeginPeriod, AdvanceTo, time,
/// state, stats, solver_message). Every call but solver_message is noexcept and allocation-free and the three
/// stepping calls return a PlantStatus; Describe() turns a failed one into the one-line message of a RunStatus
/// (and allocates).
#pragma once

#include <concepts>
#include <memory>
#include <string>

#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/kinematics_kernels.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::sim {

/// The right-hand side of (6) + (8). Holds copies of the vehicle and of the two scenario signals.
class PlantModel {
 public:
  PlantModel(const model::Vehicle& vehicle, const scenario::Signal6& current, const scenario::Signal6& disturbance);

  /// ẋ at time t (s) for the held wrench tau_applied (N, N·m).
  /// @returns kEulerSingularity when |cos θ| ≤ model::kEulerCosThreshold (T(Θ) in J is singular), kNonFinite for a
  ///          non-finite x, v_f(t), τ_E(t) or result; *x_dot_out is untouched then.
  [[nodiscard]] StepStatus Derivative(double t, const Vector12& x, const Vector6& tau_applied,
                                      Vector12* x_dot_out) const noexcept;

  /// ż at time t for z = [p_N; q; v_r] (the quaternion attitude; header comment). Regular for every attitude.
  /// @returns kNonFinite for a non-finite z, v_f(t), τ_E(t) or result; *z_dot_out is untouched then.
  [[nodiscard]] StepStatus QuaternionDerivative(double t, const Vector13& z, const Vector6& tau_applied,
                                                Vector13* z_dot_out) const noexcept;

  /// The two time signals of the right-hand side at one time: v_f(t) and τ_E(t).
  struct Signals {
    Vector6 v_f;
    Vector6 tau_e;
  };
  [[nodiscard]] Signals EvaluateSignals(double t) const noexcept {
    return {current_.Evaluate(t), disturbance_.Evaluate(t)};
  }
  /// Derivative and QuaternionDerivative with the signals of their time given (EvaluateSignals(t)): the same
  /// numbers, for a caller that evaluates several states at one time (RK4's two midpoint stages).
  [[nodiscard]] StepStatus Derivative(const Vector12& x, const Vector6& tau_applied, const Signals& signals,
                                      Vector12* x_dot_out) const noexcept;
  [[nodiscard]] StepStatus QuaternionDerivative(const Vector13& z, const Vector6& tau_applied,
                                                const Signals& signals, Vector13* z_dot_out) const noexcept;

  /// Derivative for a scalar type S (double, or core/dual.hpp's Dual for the tracking objective's exact gradient):
  /// the double Derivative is this template at double (definition below).
  template <class S>
  [[nodiscard]] StepStatus DerivativeOf(const Vec12<S>& x, const Vec6<S>& tau_applied, const Signals& signals,
                                        Vec12<S>* x_dot_out) const noexcept;

  [[nodiscard]] const model::Vehicle& vehicle() const noexcept { return vehicle_; }
  [[nodiscard]] const scenario::Signal6& current() const noexcept { return current_; }
  [[nodiscard]] const scenario::Signal6& disturbance() const noexcept { return disturbance_; }

 private:
  model::Vehicle vehicle_;
  scenario::Signal6 current_;
  scenario::Signal6 disturbance_;
};

template <class S>
StepStatus PlantModel::DerivativeOf(const Vec12<S>& x, const Vec6<S>& tau_applied, const Signals& signals,
                                    Vec12<S>* x_dot_out) const noexcept {
  if (!AllFiniteOf(x) || !AllFiniteOf(tau_applied)) return StepStatus::kNonFinite;
  const Vec6<S> eta = x.template head<6>();
  const Vec6<S> v_r = x.template tail<6>();
  const Vector6& v_f = signals.v_f;        // inertial current v_f(t)
  const Vector6& tau_e = signals.tau_e;    // environmental wrench τ_E(t) = τ_D(t), docs/equations.md §3.3
  if (!v_f.allFinite()) return StepStatus::kNonFinite;
  // One evaluation of the angles' trigonometry for both equations: J(η) = blockdiag(R, T), and g(η) reads the
  // down axis Rᵀe_z off R's third row. kEulerSingularity at |cos θ| ≤ kEulerCosThreshold.
  Mat6<S> j;
  if (const StepStatus s = model::kernels::JacobianOf<S>(eta, &j); s != StepStatus::kOk) return s;
  // η̇ = J(η) v_r + v_f   [Paper, Eq. (6)], block by block.
  Vec6<S> eta_dot;
  eta_dot.template head<3>().noalias() = j.template topLeftCorner<3, 3>() * v_r.template head<3>();
  eta_dot.template tail<3>().noalias() = j.template bottomRightCorner<3, 3>() * v_r.template tail<3>();
  eta_dot += v_f.template cast<S>();
  // v̇_r = M⁻¹ (τ_applied + τ_E − C(v_r)v_r − D(v_r)v_r − g(η))   [Paper, Eq. (8)]
  const Vec3<S> down = j.template block<1, 3>(2, 0).transpose();  // Rᵀe_z = third row of R(Θ)
  const Vec6<S> v_r_dot =
      vehicle_.AccelerationWithDownOf<S>(v_r, down, Vec6<S>(tau_applied + tau_e.template cast<S>()));
  if (!AllFiniteOf(eta_dot) || !AllFiniteOf(v_r_dot)) return StepStatus::kNonFinite;
  x_dot_out->template head<6>() = eta_dot;
  x_dot_out->template tail<6>() = v_r_dot;
  return StepStatus::kOk;
}

/// Where one classical RK4 step failed: the stage (0…3; −1 for none) and its right-hand side's status.
struct Rk4StageFailure {
  int stage{-1};
  StepStatus status{StepStatus::kOk};
};

/// One classical RK4 step of length h from *x (Butcher tableau 0, ½, ½, 1; weights 1/6, 1/3, 1/3, 1/6), for any
/// state type X (Vector12, Vector13, or a Dual vector): `f(stage, xs, &k)` evaluates the right-hand side at
/// stage 0…3 (times t, t + h/2, t + h/2, t + h) and state xs. On success *x becomes x + h/6 (k₁ + 2k₂ + 2k₃ + k₄);
/// on failure *x is unchanged and *xs holds the failing stage's state. Rk4Plant and the tracking gradient both
/// step with it.
template <class X, class F>
[[nodiscard]] Rk4StageFailure Rk4Step(X* x, double h, F&& f, X* xs) noexcept {
  X k1, k2, k3, k4;
  *xs = *x;
  if (const StepStatus s = f(0, *xs, &k1); s != StepStatus::kOk) return {0, s};
  *xs = *x + 0.5 * h * k1;
  if (const StepStatus s = f(1, *xs, &k2); s != StepStatus::kOk) return {1, s};
  *xs = *x + 0.5 * h * k2;
  if (const StepStatus s = f(2, *xs, &k3); s != StepStatus::kOk) return {2, s};
  *xs = *x + h * k3;
  if (const StepStatus s = f(3, *xs, &k4); s != StepStatus::kOk) return {3, s};
  *x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return {};
}

/// z = [p_N; q(Θ); v_r] of x = [η; v_r] (model::QuaternionFromEuler).
[[nodiscard]] Vector13 QuaternionState(const Vector12& x) noexcept;

/// x = [p_N; Θ(q); v_r] of z (model::EulerFromQuaternion), with φ and ψ moved by the multiple of 2π that brings them
/// nearest to reference[3] and reference[5] (the previous state), so that they stay continuous.
[[nodiscard]] Vector12 EulerState(const Vector13& z, const Vector12& reference) noexcept;

/// Outcome of one plant call. On failure `t` and `state` say where it stopped: for a failing right-hand side the
/// time and state of that evaluation (e.g. θ at the singularity), otherwise the last point reached.
struct PlantStatus {
  RunStatusCode code{RunStatusCode::kOk};
  double t{0.0};
  Vector12 state{Vector12::Zero()};
  const char* call{""};             ///< the SUNDIALS function (or "RK4") that failed, a static string
  int flag{0};                      ///< its return flag (CVODE or ARKODE), 0 for RK4
  StepStatus rhs{StepStatus::kOk};  ///< the right-hand-side failure behind it, kOk if none
  double t_target{0.0};             ///< the time the call was integrating to
  bool rhs_threw{false};            ///< the right-hand side threw (mapped to −1, unrecoverable)
  const char* note{""};             ///< an extra static explanation for the message, or ""
  [[nodiscard]] bool ok() const noexcept { return code == RunStatusCode::kOk; }
};

/// "Euler singularity at t=0.1234 s (theta = 89.95 deg, |cos theta| <= 0.001 in the plant right-hand side); CVode
/// returned CV_CONV_FAILURE (flag -4) ..." — one line, for RunStatus::message.
/// @param solver_message the last message CVODE's error handler recorded (may be empty).
[[nodiscard]] std::string Describe(const PlantStatus& status, const std::string& solver_message = {});

/// Fixed-step classical RK4 (Butcher tableau 0, ½, ½, 1; weights 1/6, 1/3, 1/3, 1/6). AdvanceTo(t) takes
/// ⌈(t − t_now)/h_max⌉ equal steps, so with one AdvanceTo per period it takes rk4_substeps steps per period, and
/// with observer sub-intervals it takes at least one step per sub-interval.
class Rk4Plant {
 public:
  /// @param max_step h_max (s), e.g. dt / rk4_substeps; must be finite and positive.
  /// @param attitude the attitude coordinates integrated (AttitudeKind::kQuaternion: z ∈ R¹³, header comment).
  /// @throws InputError ("sim.rk4_substeps") for a non-positive or non-finite max_step.
  Rk4Plant(const PlantModel& model, double max_step, AttitudeKind attitude = AttitudeKind::kEuler);

  [[nodiscard]] PlantStatus Reset(double t0, const Vector12& x0) noexcept;
  [[nodiscard]] PlantStatus BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept;
  [[nodiscard]] PlantStatus AdvanceTo(double t) noexcept;

  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] const Vector12& state() const noexcept { return x_; }
  /// The attitude as a quaternion [w, x, y, z]: the integrated q (kQuaternion) or q(Θ) of state() (kEuler).
  [[nodiscard]] Vector4 quaternion() const noexcept;
  [[nodiscard]] const IntegratorStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const PlantModel& model() const noexcept { return model_; }
  /// Always empty (RK4 has no solver messages); present for interface symmetry with CvodePlant.
  [[nodiscard]] std::string solver_message() const { return {}; }

 private:
  /// AdvanceTo's steps on the integrated state (x_ with kEuler, z_ with kQuaternion, X its type).
  template <class X>
  [[nodiscard]] PlantStatus Integrate(double t, X* state) noexcept;
  /// The reported 12-vector of an integrated state (x itself, or EulerState(z, x_)).
  [[nodiscard]] Vector12 Reported(const Vector12& x) const noexcept { return x; }
  [[nodiscard]] Vector12 Reported(const Vector13& z) const noexcept { return EulerState(z, x_); }

  PlantModel model_;
  double max_step_;
  AttitudeKind attitude_;
  double t_{0.0};
  double t_period_end_{0.0};
  Vector12 x_{Vector12::Zero()};
  Vector13 z_{Vector13::Zero()};  ///< the integrated state with kQuaternion
  Vector6 tau_{Vector6::Zero()};
  IntegratorStats stats_;
};

namespace detail {

struct SundialsCore;  // src/sim/sundials_common.hpp

/// What CvodePlant and ArkodePlant share: their SUNDIALS state in one heap block, which the solver's user data
/// points into (a stable address, so moves are safe), and the accessors. Move-only.
class SundialsPlant {
 public:
  [[nodiscard]] double time() const noexcept;
  [[nodiscard]] const Vector12& state() const noexcept;
  /// The attitude as a quaternion [w, x, y, z]: the integrated q (kQuaternion) or q(Θ) of state() (kEuler).
  [[nodiscard]] Vector4 quaternion() const noexcept;
  /// Steps, right-hand-side evaluations and error-test failures since Reset, cumulative over all
  /// re-initialisations (`reinitialisations` counts them, one per BeginPeriod), updated after every CVode or
  /// ERKStepEvolve call. CVODE also counts nonlinear convergence failures.
  [[nodiscard]] const IntegratorStats& stats() const noexcept;
  [[nodiscard]] const PlantModel& model() const noexcept;
  /// The last message SUNDIALS reported through its error handler (empty if none).
  [[nodiscard]] std::string solver_message() const;

 protected:
  explicit SundialsPlant(std::unique_ptr<SundialsCore> core) noexcept;
  ~SundialsPlant();
  SundialsPlant(const SundialsPlant&) = delete;
  SundialsPlant& operator=(const SundialsPlant&) = delete;
  SundialsPlant(SundialsPlant&&) noexcept;
  SundialsPlant& operator=(SundialsPlant&&) noexcept;

  std::unique_ptr<SundialsCore> core_;  ///< the derived class's Impl
};

}  // namespace detail

/// CVODE (SUNDIALS 6.4) on the serial N_Vector wrapping this object's state storage. Move-only RAII: the
/// SUNContext, the N_Vector, the CVODE memory, the nonlinear solver and, for BDF, the dense matrix and dense
/// linear solver are all created once in the constructor and freed in the destructor.
///
/// BeginPeriod calls CVodeReInit at the current (t, x) — the held input jumps there, so the multistep history
/// must restart — and CVodeSetStopTime(t_period_end); AdvanceTo(t) calls CVode(t, CV_NORMAL), which never steps
/// past the stop time and interpolates at interior t. Every SUNDIALS return flag is checked and a failure is
/// returned as kIntegratorFailure with the function and CVodeGetReturnFlagName. The right-hand-side trampoline is
/// noexcept and catches everything: a non-finite or near-singular evaluation returns +1 (recoverable: CVODE cuts
/// the step), anything else −1; the reason is recorded, so a failure caused by the Euler singularity (or a
/// non-finite value) is reported as kEulerSingularity (kNonFinite) at the time of that evaluation.
/// SUNDIALS' own error output is captured by an error handler (solver_message()), never printed.
class CvodePlant : public detail::SundialsPlant {
 public:
  /// @throws std::runtime_error naming the SUNDIALS call and flag if any creation or setup call fails;
  ///         InputError if options.Validate() does.
  CvodePlant(const PlantModel& model, const SimOptions& options);

  [[nodiscard]] PlantStatus Reset(double t0, const Vector12& x0) noexcept;
  [[nodiscard]] PlantStatus BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept;
  [[nodiscard]] PlantStatus AdvanceTo(double t) noexcept;

 private:
  struct Impl;
};

/// ARKODE's ERKStep (SUNDIALS 6.4): an embedded explicit Runge–Kutta pair with error control, by default
/// Zonneveld 5-3-4 (ARKODE_ZONNEVELD_5_3_4: 5 stages, order 4, embedded order 3), with the same rtol and atol as
/// CVODE (SimOptions) and at most SimOptions::cvode_max_steps steps per ERKStepEvolve call. Move-only RAII like
/// CvodePlant: the SUNContext, the N_Vector (wrapping this object's state storage) and the ERKStep memory are
/// created once in the constructor and freed in the destructor.
///
/// BeginPeriod calls ERKStepReset at the current (t, x) — a one-step method loses nothing at the input jump —
/// then ERKStepSetInitStep(t_period_end − t), so that the first step tries the whole period, and
/// ERKStepSetStopTime(t_period_end). AdvanceTo(t) calls ERKStepEvolve(t, ARK_NORMAL), which never steps past the
/// stop time and interpolates at interior t (observer sub-samples). Every SUNDIALS return flag is checked and a
/// failure is returned as kIntegratorFailure with the function and ERKStepGetReturnFlagName. The right-hand-side
/// trampoline is CvodePlant's: a non-finite or near-singular evaluation returns +1, a throwing one −1, and the
/// cause is recorded; ERKStep cannot retry a step after a refusal (ARK_UNREC_RHSFUNC_ERR, or ARK_RHSFUNC_FAIL at
/// the first evaluation), and such a failure is reported as kEulerSingularity (kNonFinite) at the time and state
/// of the refusing evaluation. Any other failure reports the last accepted step's time and state. Statistics are
/// cumulative over the run (ERKStepReset keeps ARKODE's counters); SUNDIALS' messages go to solver_message().
class ArkodePlant : public detail::SundialsPlant {
 public:
  /// @throws std::runtime_error naming the SUNDIALS call and flag if any creation or setup call fails;
  ///         InputError if options.Validate() does.
  ArkodePlant(const PlantModel& model, const SimOptions& options);

  [[nodiscard]] PlantStatus Reset(double t0, const Vector12& x0) noexcept;
  [[nodiscard]] PlantStatus BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept;
  [[nodiscard]] PlantStatus AdvanceTo(double t) noexcept;

 private:
  struct Impl;
};

/// A plant integrator, as the closed loop drives it:
///   Reset(t0, x0)                          the state at the start of the run
///   BeginPeriod(tau_applied, t_period_end) a new held input; CVODE re-initialises here, ARKODE resets
///   AdvanceTo(t)                           t ≤ t_period_end, called one or more times per period
///   time(), state(), stats()               where it is and the work done so far
///   quaternion()                           the attitude as a unit quaternion (LogRow::q)
///   solver_message()                       the integrator's last message (may allocate; only on failure)
template <class P>
concept Plant = requires(P& p, const P& cp, double t, const Vector12& x, const Vector6& tau) {
  { p.Reset(t, x) } noexcept -> std::same_as<PlantStatus>;
  { p.BeginPeriod(tau, t) } noexcept -> std::same_as<PlantStatus>;
  { p.AdvanceTo(t) } noexcept -> std::same_as<PlantStatus>;
  { cp.time() } noexcept -> std::same_as<double>;
  { cp.state() } noexcept -> std::same_as<const Vector12&>;
  { cp.quaternion() } noexcept -> std::same_as<Vector4>;
  { cp.stats() } noexcept -> std::same_as<const IntegratorStats&>;
  { cp.solver_message() } -> std::same_as<std::string>;
};
static_assert(Plant<Rk4Plant> && Plant<CvodePlant> && Plant<ArkodePlant>);

}  // namespace uuvsmc::sim
