#include "uuvsmc/control/fstsmc.hpp"

#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::control {
namespace {

[[nodiscard]] const FstsmcGains& Validated(const FstsmcGains& gains) {
  gains.Validate();
  return gains;
}

}  // namespace

bool IsFinite(const ControlInput& in) noexcept {
  return in.eta.allFinite() && in.v_r.allFinite() && in.ref.eta_d.allFinite() && in.ref.eta_d_dot.allFinite() &&
         in.ref.eta_d_ddot.allFinite() && in.estimate.v_f_hat.allFinite() && in.estimate.tau_md_hat.allFinite() &&
         in.estimate.v_f_hat_dot.allFinite();
}

Vector6 VfDotFeed::Evaluate(const Vector6& raw, double dt, Vector6* next_state) const noexcept {
  switch (mode_) {
    case VfDotMode::kLiteral:
      *next_state = raw;
      return raw;
    case VfDotMode::kOmit:
      *next_state = raw;
      return Vector6::Zero();
    case VfDotMode::kFiltered: {
      // First-order low-pass T_f ẏ = x − y, exact for x held over dt [equations.md §6.2 item 2].
      const double gain = -std::expm1(-dt / time_constant_);  // 1 − exp(−Δt/T_f), accurate for small Δt/T_f
      *next_state = state_ + gain * (raw - state_);
      return *next_state;
    }
  }
  *next_state = raw;
  return raw;
}

Fstsmc::Fstsmc(const model::Vehicle& vehicle, const FstsmcGains& gains)
    : vehicle_(vehicle),
      gains_(Validated(gains)),
      exponent1_((gains.m - 1.0) / gains.m),
      exponent2_((gains.m - 2.0) / gains.m),
      feed_(gains.vf_dot_mode, gains.vf_dot_filter_time_constant) {}

void Fstsmc::Reset(const ControlInput& first) noexcept {
  zeta_.setZero();  // ζ(0) = 0 [Paper, Eq. (41)]
  zeta_used_.setZero();
  feed_.Reset(first.estimate.v_f_hat_dot);
  vf_dot_used_ = gains_.vf_dot_mode == VfDotMode::kOmit ? Vector6::Zero() : first.estimate.v_f_hat_dot;
  e_ = PoseError(first.eta, first.ref.eta_d);
  model::KinematicsTerms kin;
  if (model::ComputeKinematics(first.eta, first.v_r, &kin) == StepStatus::kOk) {
    s_ = kin.j * first.v_r + first.estimate.v_f_hat - first.ref.eta_d_dot + gains_.C.cwiseProduct(e_);
  } else {
    s_.setZero();
  }
}

StepStatus Fstsmc::Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0) || !IsFinite(in)) return StepStatus::kNonFinite;
  model::KinematicsTerms kin;  // J(η), J(η)⁻¹ (closed form), J̇(η, v_r) at the measured η [equations.md §2]
  const StepStatus kinematics_status = model::ComputeKinematics(in.eta, in.v_r, &kin);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const Vector6 e = PoseError(in.eta, in.ref.eta_d);                                // [Paper, Eq. (34)]
  const Vector6 e_dot_hat = kin.j * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;  // [Paper, Eq. (35)]
  const Vector6 s = e_dot_hat + gains_.C.cwiseProduct(e);                           // [Paper, Eqs. (36)–(37)]

  Vector6 feed_next;
  const Vector6 vf_dot = feed_.Evaluate(in.estimate.v_f_hat_dot, dt, &feed_next);  // equations.md §6.2 item 2

  // K₁⌈s⌋^((m−1)/m) + K₂ s, the proportional part of the reaching law [Paper, Eq. (40)].
  const Vector6 reaching = gains_.K1.cwiseProduct(SignedPow<kDof>(s, exponent1_)) + gains_.K2.cwiseProduct(s);
  // J̇v_r + v̂̇_f − η̈_d + C ė̂ + K₁⌈s⌋^((m−1)/m) + K₂s + ζ: everything (41) multiplies by −M₀J⁻¹.
  const Vector6 bracket = kin.j_dot * in.v_r + vf_dot - in.ref.eta_d_ddot + gains_.C.cwiseProduct(e_dot_hat) +
                          reaching + zeta_;                                          // [Paper, Eq. (41)]
  const Matrix6& m0 = vehicle_.mass_matrix();
  const Vector6 tau =
      vehicle_.F(in.v_r, in.eta) - m0 * in.estimate.tau_md_hat - m0 * (kin.j_inv * bracket);  // [Paper, Eq. (41)]
  if (!tau.allFinite()) return StepStatus::kNonFinite;

  // ζ̇ = K₃⌈s⌋^((m−2)/m) + K₄ s, explicit Euler over the control period [Paper, Eq. (41)].
  const Vector6 zeta_dot = gains_.K3.cwiseProduct(SignedPow<kDof>(s, exponent2_)) + gains_.K4.cwiseProduct(s);
  zeta_used_ = zeta_;
  zeta_ += dt * zeta_dot;
  feed_.Commit(feed_next);
  s_ = s;
  e_ = e;
  vf_dot_used_ = vf_dot;
  *tau_out = tau;
  return StepStatus::kOk;
}

}  // namespace uuvsmc::control
