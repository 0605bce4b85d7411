// The plant right-hand side (6) + (8) and the fixed-step RK4 integrator.
#include "uuvsmc/sim/plant.hpp"

#include <cmath>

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

}  // namespace

PlantModel::PlantModel(const model::Vehicle& vehicle, const scenario::Signal6& current,
                       const scenario::Signal6& disturbance)
    : vehicle_(vehicle), current_(current), disturbance_(disturbance) {}

StepStatus PlantModel::Derivative(double t, const Vector12& x, const Vector6& tau_applied,
                                  Vector12* x_dot_out) const noexcept {
  if (!x.allFinite() || !tau_applied.allFinite()) return StepStatus::kNonFinite;
  const Vector6 eta = x.head<6>();
  const Vector6 v_r = x.tail<6>();
  const Vector6 v_f = current_.Evaluate(t);        // inertial current v_f(t)
  const Vector6 tau_e = disturbance_.Evaluate(t);  // environmental wrench τ_E(t) = τ_D(t), docs/equations.md §3.3
  if (!v_f.allFinite()) return StepStatus::kNonFinite;
  // One evaluation of the angles' trigonometry for both equations: J(η) = blockdiag(R, T), and g(η) reads the
  // down axis Rᵀe_z off R's third row. kEulerSingularity at |cos θ| ≤ kEulerCosThreshold.
  Matrix6 j;
  if (const StepStatus s = model::Jacobian(eta, &j); s != StepStatus::kOk) return s;
  // η̇ = J(η) v_r + v_f   [Paper, Eq. (6)], block by block.
  Vector6 eta_dot;
  eta_dot.head<3>().noalias() = j.topLeftCorner<3, 3>() * v_r.head<3>();
  eta_dot.tail<3>().noalias() = j.bottomRightCorner<3, 3>() * v_r.tail<3>();
  eta_dot += v_f;
  // v̇_r = M⁻¹ (τ_applied + τ_E − C(v_r)v_r − D(v_r)v_r − g(η))   [Paper, Eq. (8)]
  const Vector3 down = j.block<1, 3>(2, 0).transpose();  // Rᵀe_z = third row of R(Θ)
  const Vector6 v_r_dot = vehicle_.AccelerationWithDown(v_r, down, tau_applied + tau_e);
  if (!eta_dot.allFinite() || !v_r_dot.allFinite()) return StepStatus::kNonFinite;
  x_dot_out->head<6>() = eta_dot;
  x_dot_out->tail<6>() = v_r_dot;
  return StepStatus::kOk;
}

Rk4Plant::Rk4Plant(const PlantModel& model, double max_step) : model_(model), max_step_(max_step) {
  if (!(std::isfinite(max_step) && max_step > 0.0)) {
    throw InputError("sim.rk4_substeps", FormatValue(max_step), "an RK4 step dt / rk4_substeps that is finite and > 0");
  }
}

PlantStatus Rk4Plant::Reset(double t0, const Vector12& x0) noexcept {
  t_ = t0;
  t_period_end_ = t0;
  x_ = x0;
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
  const double span = t - t_;
  if (span > 0.0) {
    // ⌈span/h_max⌉, ignoring the rounding of t_{k+1} − t_k (≤ 1e-10 relative for t ≤ 1e5 s, dt ≥ 1e-6 s).
    const double n_real = std::ceil(span / max_step_ - 1e-6);
    const long n = n_real < 1.0 ? 1 : static_cast<long>(n_real);
    const double h = span / static_cast<double>(n);
    const double t0 = t_;
    Vector12 x = x_;
    Vector12 k1, k2, k3, k4;
    for (long i = 0; i < n; ++i) {
      const double ti = t0 + static_cast<double>(i) * h;
      // Classical RK4 stages; the wrench is held (ZOH), v_f(t) and τ_E(t) are evaluated at the stage times.
      StepStatus s = model_.Derivative(ti, x, tau_, &k1);
      if (s != StepStatus::kOk) return Rk4Error(FromStep(s), ti, x, s, t);
      Vector12 xs = x + 0.5 * h * k1;
      s = model_.Derivative(ti + 0.5 * h, xs, tau_, &k2);
      if (s != StepStatus::kOk) return Rk4Error(FromStep(s), ti + 0.5 * h, xs, s, t);
      xs = x + 0.5 * h * k2;
      s = model_.Derivative(ti + 0.5 * h, xs, tau_, &k3);
      if (s != StepStatus::kOk) return Rk4Error(FromStep(s), ti + 0.5 * h, xs, s, t);
      xs = x + h * k3;
      s = model_.Derivative(ti + h, xs, tau_, &k4);
      if (s != StepStatus::kOk) return Rk4Error(FromStep(s), ti + h, xs, s, t);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      // Commit each completed step, so a failure later in the interval leaves the last good point.
      x_ = x;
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

}  // namespace uuvsmc::sim
