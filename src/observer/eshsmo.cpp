#include "uuvsmc/observer/eshsmo.hpp"

#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::observer {
namespace {

[[nodiscard]] const EshsmoGains& Validated(const EshsmoGains& gains) {
  gains.Validate();
  return gains;
}

}  // namespace

Eshsmo::Eshsmo(const model::Vehicle& vehicle, const EshsmoGains& gains)
    : vehicle_(vehicle), gains_(Validated(gains)) {}

void Eshsmo::Reset(const Vector6& eta0, const Vector6& v_r0) noexcept {
  // x̂₁(0) = x₁(0), x̂₂(0) = 0, ∫sgn states 0 [docs/equations.md §5.2, [A] initial conditions].
  eta_hat_ = eta0;
  v_r_hat_ = v_r0;
  int_sgn_eta_.setZero();
  int_sgn_v_.setZero();
  estimate_ = signals::ObserverEstimate{};
}

StepStatus Eshsmo::Step(const Vector6& eta_meas, const Vector6& v_r_meas, const Vector6& tau_applied,
                        double dt) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0) || !eta_meas.allFinite() || !v_r_meas.allFinite() ||
      !tau_applied.allFinite()) {
    return StepStatus::kNonFinite;
  }
  Matrix6 j_hat;  // J(η̂): f₁ is evaluated at the estimate [docs/equations.md §5.2]
  const StepStatus kinematics_status = model::Jacobian(eta_hat_, &j_hat);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const EshsmoGains& g = gains_;
  const Vector6 e_eta = PoseError(eta_meas, eta_hat_);  // e_η = η − η̂, angles wrapped
  const Vector6 e_v = v_r_meas - v_r_hat_;              // e_v = v_r − v̂_r
  const Vector6 sgn_eta = Sgn<kDof>(e_eta);             // sgn(0) = 0
  const Vector6 sgn_v = Sgn<kDof>(e_v);
  const Vector6& v_f_hat = estimate_.v_f_hat;
  const Vector6& tau_md_hat = estimate_.tau_md_hat;

  // Right-hand side of (12) in component form, at the state before the step [Paper, Eq. (12)], docs/equations.md §5.2.
  // J(η̂) v̂_r block by block (J = blockdiag(R, T)); f₁'s g(η̂) from R's third row, Rᵀe_z, without more trigonometry.
  Vector6 j_v_r_hat;
  j_v_r_hat.head<3>().noalias() = j_hat.topLeftCorner<3, 3>() * v_r_hat_.head<3>();
  j_v_r_hat.tail<3>().noalias() = j_hat.bottomRightCorner<3, 3>() * v_r_hat_.tail<3>();
  const Vector3 down_hat = j_hat.block<1, 3>(2, 0).transpose();
  const Vector6 eta_hat_dot = j_v_r_hat + v_f_hat + g.l1 * e_eta + g.beta1 * sgn_eta;  // [Paper, Eq. (12)]
  const Vector6 v_r_hat_dot =
      vehicle_.mass_matrix_inverse() * (tau_applied - vehicle_.FWithDown(v_r_hat_, down_hat)) + tau_md_hat +
      g.l1 * e_v + g.beta1 * sgn_v;  // [Paper, Eq. (12)]
  const Vector6 v_f_hat_dot = g.l2 * e_eta + g.beta2 * sgn_eta + g.beta3 * int_sgn_eta_;      // [Paper, Eq. (12)]
  const Vector6 tau_md_hat_dot = g.l2 * e_v + g.beta2 * sgn_v + g.beta3 * int_sgn_v_;         // [Paper, Eq. (12)]

  // Forward Euler on all 36 states (docs/controllers.md, "Time stepping").
  const Vector6 eta_hat_next = eta_hat_ + dt * eta_hat_dot;
  const Vector6 v_r_hat_next = v_r_hat_ + dt * v_r_hat_dot;
  const Vector6 v_f_hat_next = v_f_hat + dt * v_f_hat_dot;
  const Vector6 tau_md_hat_next = tau_md_hat + dt * tau_md_hat_dot;
  if (!eta_hat_next.allFinite() || !v_r_hat_next.allFinite() || !v_f_hat_next.allFinite() ||
      !tau_md_hat_next.allFinite()) {
    return StepStatus::kNonFinite;
  }
  eta_hat_ = eta_hat_next;
  v_r_hat_ = v_r_hat_next;
  int_sgn_eta_ += dt * sgn_eta;  // ∫₀ᵗ sgn(e_η) dτ
  int_sgn_v_ += dt * sgn_v;      // ∫₀ᵗ sgn(e_v) dτ
  estimate_.v_f_hat = v_f_hat_next;
  estimate_.tau_md_hat = tau_md_hat_next;
  estimate_.v_f_hat_dot = v_f_hat_dot;
  return StepStatus::kOk;
}

Vector6 Eshsmo::tau_d_hat() const noexcept {
  return vehicle_.mass_matrix() * estimate_.tau_md_hat;  // τ̂_D = M₀ τ̂_MD [docs/equations.md §5.1]
}

}  // namespace uuvsmc::observer
