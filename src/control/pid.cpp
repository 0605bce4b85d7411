// Task-space computed-torque PID baseline (control/pid.hpp).
#include "uuvsmc/control/pid.hpp"

#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::control {

Pid::Pid(const model::Vehicle& vehicle, const PidGains& gains) : vehicle_(vehicle), gains_(gains) {
  gains_.Validate();
}

void Pid::Reset(const ControlInput& /*first*/) noexcept {
  integral_.setZero();
  e_.setZero();
  e_dot_.setZero();
}

StepStatus Pid::Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0) || !in.eta.allFinite() || !in.v_r.allFinite() || !in.ref.eta_d.allFinite() ||
      !in.ref.eta_d_dot.allFinite() || !in.ref.eta_d_ddot.allFinite() || !in.estimate.v_f_hat.allFinite() ||
      !in.estimate.tau_md_hat.allFinite()) {
    return StepStatus::kNonFinite;
  }
  model::KinematicsTerms kin;
  if (const StepStatus s = model::ComputeKinematics(in.eta, in.v_r, &kin); s != StepStatus::kOk) return s;

  const Vector6 e = PoseError(in.eta, in.ref.eta_d);                              // e = η − η_d, wrapped
  const Vector6 e_dot = kin.j * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;  // ė = J v_r + v̂_f − η̇_d, (6)
  // Desired task-space acceleration: η̈_d − J̇ v_r − K_d ė − K_p e − K_i ∫e.
  const Vector6 a = in.ref.eta_d_ddot - kin.j_dot * in.v_r - gains_.kd.cwiseProduct(e_dot) - gains_.kp.cwiseProduct(e) -
                    gains_.ki.cwiseProduct(integral_);
  const Matrix6& m0 = vehicle_.mass_matrix();
  // τ = f(v_r, η) − M₀ τ̂_MD + M₀ J⁻¹ a: inverts (8)–(9) with the nominal model [Paper, Eq. (9)].
  const Vector6 tau = vehicle_.F(in.v_r, in.eta) - m0 * in.estimate.tau_md_hat + m0 * (kin.j_inv * a);
  const Vector6 integral_next = integral_ + dt * e;
  if (!tau.allFinite() || !integral_next.allFinite()) return StepStatus::kNonFinite;

  *tau_out = tau;
  integral_ = integral_next;
  e_ = e;
  e_dot_ = e_dot;
  return StepStatus::kOk;
}

}  // namespace uuvsmc::control
