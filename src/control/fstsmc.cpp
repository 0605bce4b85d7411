#include "uuvsmc/control/fstsmc.hpp"

#include "uuvsmc/control/fstsmc_kernels.hpp"

#include <cmath>


#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::control {
namespace {

[[nodiscard]] const FstsmcGains& Validated(const FstsmcGains& gains) {
  gains.Validate();
  return gains;
}

[[nodiscard]] kernels::FstsmcGainsOf<double> LawGains(const FstsmcGains& gains) {
  return {gains.C, gains.K1, gains.K2, gains.K3, gains.K4, -1.0 / gains.m};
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
      law_gains_(LawGains(gains)),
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
  Vector6 feed_next;
  const Vector6 vf_dot = feed_.Evaluate(in.estimate.v_f_hat_dot, dt, &feed_next);  // docs/equations.md §6.2 item 2
  // (41) at this sample: control/fstsmc_kernels.hpp, the template the tracking gradient differentiates.
  kernels::FstsmcStepOf<double> step;
  const StepStatus status = kernels::FstsmcLaw<double>(vehicle_, law_gains_, in.eta, in.v_r, in.ref,
                                                       in.estimate.v_f_hat, in.estimate.tau_md_hat, vf_dot, zeta_,
                                                       &step);
  if (status != StepStatus::kOk) return status;

  // ζ_{k+1} = ζ_k + Δt ζ̇_k, explicit Euler over the control period [Paper, Eq. (41)].
  zeta_used_ = zeta_;
  zeta_ += dt * step.zeta_dot;
  feed_.Commit(feed_next);
  s_ = step.s;
  e_ = step.e;
  vf_dot_used_ = vf_dot;
  *tau_out = step.tau;
  return StepStatus::kOk;
}

}  // namespace uuvsmc::control
