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

// a v for a = blockdiag(a₁₁, a₂₂) of 3×3 blocks, as J, J⁻¹ and J̇ are [docs/equations.md §2]: two 3×3 products.
[[nodiscard]] Vector6 BlockDiagonalTimes(const Matrix6& a, const Vector6& v) noexcept {
  Vector6 out;
  out.head<3>().noalias() = a.topLeftCorner<3, 3>() * v.head<3>();
  out.tail<3>().noalias() = a.bottomRightCorner<3, 3>() * v.tail<3>();
  return out;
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
      // First-order low-pass T_f ẏ = x − y, exact for x held over dt [docs/equations.md §6.2 item 2].
      if (dt != gain_dt_) {  // the control period is fixed in a run: one expm1 per run, not per period
        gain_ = -std::expm1(-dt / time_constant_);  // 1 − exp(−Δt/T_f), accurate for small Δt/T_f
        gain_dt_ = dt;
      }
      *next_state = state_ + gain_ * (raw - state_);
      return *next_state;
    }
  }
  *next_state = raw;
  return raw;
}

Fstsmc::Fstsmc(const model::Vehicle& vehicle, const FstsmcGains& gains)
    : vehicle_(vehicle),
      gains_(Validated(gains)),
      neg_inv_m_(-1.0 / gains.m),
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
  model::KinematicsTerms kin;  // J(η), J(η)⁻¹ (closed form), J̇(η, v_r) at the measured η [docs/equations.md §2]
  const StepStatus kinematics_status = model::ComputeKinematics(in.eta, in.v_r, &kin);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const Vector6 e = PoseError(in.eta, in.ref.eta_d);  // [Paper, Eq. (34)]
  const Vector6 e_dot_hat =
      BlockDiagonalTimes(kin.j, in.v_r) + in.estimate.v_f_hat - in.ref.eta_d_dot;  // [Paper, Eq. (35)]
  const Vector6 s = e_dot_hat + gains_.C.cwiseProduct(e);                          // [Paper, Eqs. (36)–(37)]

  Vector6 feed_next;
  const Vector6 vf_dot = feed_.Evaluate(in.estimate.v_f_hat_dot, dt, &feed_next);  // docs/equations.md §6.2 item 2

  // ⌈s⌋^((m−1)/m) and ⌈s⌋^((m−2)/m) per DOF from one pow (core/math.hpp SignedPowsOfM) [Paper, Eqs. (40)–(41)].
  Vector6 pow1;
  Vector6 pow2;
  for (int i = 0; i < kDof; ++i) {
    const SignedPowPair p = SignedPowsOfM(s[i], neg_inv_m_);
    pow1[i] = p.first;
    pow2[i] = p.second;
  }
  // K₁⌈s⌋^((m−1)/m) + K₂ s, the proportional part of the reaching law [Paper, Eq. (40)].
  const Vector6 reaching = gains_.K1.cwiseProduct(pow1) + gains_.K2.cwiseProduct(s);
  // J̇v_r + v̂̇_f − η̈_d + C ė̂ + K₁⌈s⌋^((m−1)/m) + K₂s + ζ: everything (41) multiplies by −M₀J⁻¹.
  const Vector6 bracket = BlockDiagonalTimes(kin.j_dot, in.v_r) + vf_dot - in.ref.eta_d_ddot +
                          gains_.C.cwiseProduct(e_dot_hat) + reaching + zeta_;  // [Paper, Eq. (41)]
  // τ = f(v_r, η) − M₀ (τ̂_MD + J⁻¹ bracket), one M₀ product; g(η) from J's third row (Rᵀe_z), no trigonometry.
  const Matrix6& m0 = vehicle_.mass_matrix();
  const Vector3 down = kin.j.block<1, 3>(2, 0).transpose();
  const Vector6 tau = vehicle_.FWithDown(in.v_r, down) -
                      m0 * (in.estimate.tau_md_hat + BlockDiagonalTimes(kin.j_inv, bracket));  // [Paper, Eq. (41)]
  if (!tau.allFinite()) return StepStatus::kNonFinite;

  // ζ̇ = K₃⌈s⌋^((m−2)/m) + K₄ s, explicit Euler over the control period [Paper, Eq. (41)].
  const Vector6 zeta_dot = gains_.K3.cwiseProduct(pow2) + gains_.K4.cwiseProduct(s);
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
