// The plant right-hand side (6) + (8) and the fixed-step RK4 integrator.
#include "uuvsmc/sim/plant.hpp"

#include <cmath>

#include <numbers>
#include <type_traits>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::sim {
namespace {

RunStatusCode FromStep(StepStatus s) noexcept {
  return s == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
}

PlantStatus Rk4Error(RunStatusCode code, double t, const Vector12& x, StepStatus rhs, double t_target) noexcept {
  PlantStatus s;
  s.code = code;
  s.t = t;
  s.state = x;
  s.call = "RK4";
  s.rhs = rhs;
  s.t_target = t_target;
  return s;
}

// The right-hand side of the integrated state: (6) + (8) for x ∈ R¹², the quaternion form for z ∈ R¹³.
StepStatus Evaluate(const PlantModel& model, const PlantModel::Signals& signals, const Vector12& x,
                    const Vector6& tau, Vector12* x_dot) noexcept {
  return model.Derivative(x, tau, signals, x_dot);
}
StepStatus Evaluate(const PlantModel& model, const PlantModel::Signals& signals, const Vector13& z,
                    const Vector6& tau, Vector13* z_dot) noexcept {
  return model.QuaternionDerivative(z, tau, signals, z_dot);
}

/// angle + 2πn with n the integer that brings it nearest to reference.
double UnwrapNear(double angle, double reference) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

}  // namespace

Vector13 QuaternionState(const Vector12& x) noexcept {
  Vector13 z;
  z.head<3>() = x.head<3>();
  z.segment<4>(3) = model::QuaternionFromEuler(x.segment<3>(3));
  z.tail<6>() = x.tail<6>();
  return z;
}

Vector12 EulerState(const Vector13& z, const Vector12& reference) noexcept {
  const Vector3 theta = model::EulerFromQuaternion(z.segment<4>(3));
  Vector12 x;
  x.head<3>() = z.head<3>();
  x[3] = UnwrapNear(theta[0], reference[3]);
  x[4] = theta[1];
  x[5] = UnwrapNear(theta[2], reference[5]);
  x.tail<6>() = z.tail<6>();
  return x;
}

PlantModel::PlantModel(const model::Vehicle& vehicle, const scenario::Signal6& current,
                       const scenario::Signal6& disturbance)
    : vehicle_(vehicle), current_(current), disturbance_(disturbance) {}

StepStatus PlantModel::Derivative(double t, const Vector12& x, const Vector6& tau_applied,
                                  Vector12* x_dot_out) const noexcept {
  return Derivative(x, tau_applied, EvaluateSignals(t), x_dot_out);
}

StepStatus PlantModel::Derivative(const Vector12& x, const Vector6& tau_applied, const Signals& signals,
                                  Vector12* x_dot_out) const noexcept {
  return DerivativeOf<double>(x, tau_applied, signals, x_dot_out);
}

StepStatus PlantModel::QuaternionDerivative(double t, const Vector13& z, const Vector6& tau_applied,
                                            Vector13* z_dot_out) const noexcept {
  return QuaternionDerivative(z, tau_applied, EvaluateSignals(t), z_dot_out);
}

StepStatus PlantModel::QuaternionDerivative(const Vector13& z, const Vector6& tau_applied, const Signals& signals,
                                            Vector13* z_dot_out) const noexcept {
  if (!z.allFinite() || !tau_applied.allFinite()) return StepStatus::kNonFinite;
  const Vector4 q = z.segment<4>(3);
  const Vector6 v_r = z.tail<6>();
  const Vector6& v_f = signals.v_f;
  const Vector6& tau_e = signals.tau_e;
  if (!v_f.allFinite()) return StepStatus::kNonFinite;
  const Matrix3 r = model::QuaternionRotation(q);
  // v_f's angular part is an Euler-angle rate in (6) (zero in every scenario): as a body rate it is T⁻¹(Θ) v_f,ang.
  Vector3 omega = v_r.tail<3>();
  if (!v_f.tail<3>().isZero(0.0)) {
    omega.noalias() += model::EulerRateMatrixInverse(model::EulerFromQuaternion(q)) * v_f.tail<3>();
  }
  Vector13 z_dot;
  z_dot.head<3>().noalias() = r * v_r.head<3>();                  // ṗ_N = R(q) v_r,lin + v_f,lin
  z_dot.head<3>() += v_f.head<3>();
  z_dot.segment<4>(3) = model::QuaternionRate(q, omega);          // q̇ = ½ q ⊗ [0, ω]   [Fossen 2011, Eq. (2.87)]
  const Vector3 down = r.row(2).transpose();                      // R(q)ᵀe_z = third row of R(q)
  z_dot.tail<6>() = vehicle_.AccelerationWithDown(v_r, down, tau_applied + tau_e);  // [Paper, Eq. (8)]
  if (!z_dot.allFinite()) return StepStatus::kNonFinite;
  *z_dot_out = z_dot;
  return StepStatus::kOk;
}

Rk4Plant::Rk4Plant(const PlantModel& model, double max_step, AttitudeKind attitude)
    : model_(model), max_step_(max_step), attitude_(attitude) {
  if (!(std::isfinite(max_step) && max_step > 0.0)) {
    throw InputError("sim.rk4_substeps", FormatValue(max_step), "an RK4 step dt / rk4_substeps that is finite and > 0");
  }
}

PlantStatus Rk4Plant::Reset(double t0, const Vector12& x0) noexcept {
  t_ = t0;
  t_period_end_ = t0;
  x_ = x0;
  z_ = QuaternionState(x0);
  tau_.setZero();
  stats_ = IntegratorStats{};
  PlantStatus s;
  s.t = t0;
  s.state = x0;
  if (!std::isfinite(t0) || !x0.allFinite())
    s = Rk4Error(RunStatusCode::kNonFinite, t0, x0, StepStatus::kNonFinite, t0);
  return s;
}

PlantStatus Rk4Plant::BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept {
  if (!(t_period_end > t_) || !std::isfinite(t_period_end)) {
    PlantStatus s = Rk4Error(RunStatusCode::kIntegratorFailure, t_, x_, StepStatus::kOk, t_period_end);
    s.note = "a period must end after the current time";
    return s;
  }
  tau_ = tau_applied;  // zero-order hold over [t_, t_period_end]
  t_period_end_ = t_period_end;
  if (attitude_ == AttitudeKind::kQuaternion) z_.segment<4>(3).normalize();  // the normalisation policy (header)
  PlantStatus s;
  s.t = t_;
  s.state = x_;
  return s;
}

PlantStatus Rk4Plant::AdvanceTo(double t) noexcept {
  // A target beyond the held period, or behind the current time, is a caller error.
  if (!(t >= t_) || t > t_period_end_) {
    PlantStatus s = Rk4Error(RunStatusCode::kIntegratorFailure, t_, x_, StepStatus::kOk, t);
    s.note = "a target time outside the held period";
    return s;
  }
  return attitude_ == AttitudeKind::kQuaternion ? Integrate(t, &z_) : Integrate(t, &x_);
}

template <class X>
PlantStatus Rk4Plant::Integrate(double t, X* state) noexcept {
  const double span = t - t_;
  if (span > 0.0) {
    // ⌈span/h_max⌉, ignoring the rounding of t_{k+1} − t_k (≤ 1e-10 relative for t ≤ 1e5 s, dt ≥ 1e-6 s).
    const double n_real = std::ceil(span / max_step_ - 1e-6);
    const long n = n_real < 1.0 ? 1 : static_cast<long>(n_real);
    const double h = span / static_cast<double>(n);
    const double t0 = t_;
    X x = *state;
    X xs;
    for (long i = 0; i < n; ++i) {
      const double ti = t0 + static_cast<double>(i) * h;
      // Classical RK4 stages; the wrench is held (ZOH), v_f(t) and τ_E(t) are evaluated at the stage times.
      // The two midpoint stages share one time, so one evaluation of the signals (the same values either way).
      PlantModel::Signals mid;
      const auto rhs = [&](int stage, const X& at, X* k) noexcept {
        if (stage == 0) return Evaluate(model_, model_.EvaluateSignals(ti), at, tau_, k);
        if (stage == 1) mid = model_.EvaluateSignals(ti + 0.5 * h);
        if (stage < 3) return Evaluate(model_, mid, at, tau_, k);
        return Evaluate(model_, model_.EvaluateSignals(ti + h), at, tau_, k);
      };
      if (const Rk4StageFailure f = Rk4Step(&x, h, rhs, &xs); f.stage >= 0) {
        const double stage_time = f.stage == 0 ? ti : (f.stage < 3 ? ti + 0.5 * h : ti + h);
        return Rk4Error(FromStep(f.status), stage_time, Reported(xs), f.status, t);
      }
      // Commit each completed step, so a failure later in the interval leaves the last good point.
      *state = x;
      if constexpr (std::is_same_v<X, Vector13>) x_ = EulerState(z_, x_);
      t_ = i + 1 == n ? t : t0 + static_cast<double>(i + 1) * h;
      ++stats_.steps;
      stats_.rhs_evals += 4;
    }
  }
  PlantStatus s;
  s.t = t_;
  s.state = x_;
  s.t_target = t;
  return s;
}

Vector4 Rk4Plant::quaternion() const noexcept {
  if (attitude_ == AttitudeKind::kQuaternion) return z_.segment<4>(3);
  return model::QuaternionFromEuler(x_.segment<3>(3));
}

}  // namespace uuvsmc::sim
