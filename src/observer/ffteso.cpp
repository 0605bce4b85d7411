#include "uuvsmc/observer/ffteso.hpp"

#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::observer {
namespace {

[[nodiscard]] const FftesoGains& Validated(const FftesoGains& gains) {
  gains.Validate();
  return gains;
}

}  // namespace

Ffteso::Ffteso(const model::Vehicle& vehicle, const FftesoGains& gains)
    : vehicle_(vehicle), gains_(Validated(gains)) {}

void Ffteso::Reset(const Vector6& eta0, const Vector6& v_r0) noexcept {
  // x̂₁(0) = x₁(0), x̂₂(0) = 0 [docs/baselines.md §4.6].
  eta_hat_ = eta0;
  v_r_hat_ = v_r0;
  estimate_ = signals::ObserverEstimate{};
}

StepStatus Ffteso::Step(const Vector6& eta_meas, const Vector6& v_r_meas, const Vector6& tau_applied,
                        double dt) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0) || !eta_meas.allFinite() || !v_r_meas.allFinite() ||
      !tau_applied.allFinite()) {
    return StepStatus::kNonFinite;
  }
  Matrix6 j_hat;  // J(η̂)
  const StepStatus kinematics_status = model::Jacobian(eta_hat_, &j_hat);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const FftesoGains& g = gains_;
  const double exponent1 = g.alpha;              // α
  const double exponent2 = 2.0 * g.alpha - 1.0;  // 2α − 1
  const Vector6 e_eta = PoseError(eta_meas, eta_hat_);
  const Vector6 e_v = v_r_meas - v_r_hat_;
  const Vector6& v_f_hat = estimate_.v_f_hat;
  const Vector6& tau_md_hat = estimate_.tau_md_hat;

  // [docs/baselines.md §4.2], component form.
  const Vector6 eta_hat_dot =
      j_hat * v_r_hat_ + v_f_hat + g.lambda1 * e_eta + g.k1 * SignedPow<kDof>(e_eta, exponent1);
  const Vector6 v_r_hat_dot = vehicle_.mass_matrix_inverse() * (tau_applied - vehicle_.F(v_r_hat_, eta_hat_)) +
                              tau_md_hat + g.lambda1 * e_v + g.k1 * SignedPow<kDof>(e_v, exponent1);
  const Vector6 v_f_hat_dot = g.lambda2 * e_eta + g.k2 * SignedPow<kDof>(e_eta, exponent2);
  const Vector6 tau_md_hat_dot = g.lambda2 * e_v + g.k2 * SignedPow<kDof>(e_v, exponent2);

  const Vector6 eta_hat_next = eta_hat_ + dt * eta_hat_dot;  // forward Euler, as Eshsmo
  const Vector6 v_r_hat_next = v_r_hat_ + dt * v_r_hat_dot;
  const Vector6 v_f_hat_next = v_f_hat + dt * v_f_hat_dot;
  const Vector6 tau_md_hat_next = tau_md_hat + dt * tau_md_hat_dot;
  if (!eta_hat_next.allFinite() || !v_r_hat_next.allFinite() || !v_f_hat_next.allFinite() ||
      !tau_md_hat_next.allFinite()) {
    return StepStatus::kNonFinite;
  }
  eta_hat_ = eta_hat_next;
  v_r_hat_ = v_r_hat_next;
  estimate_.v_f_hat = v_f_hat_next;
  estimate_.tau_md_hat = tau_md_hat_next;
  estimate_.v_f_hat_dot = v_f_hat_dot;
  return StepStatus::kOk;
}

Vector6 Ffteso::tau_d_hat() const noexcept {
  return vehicle_.mass_matrix() * estimate_.tau_md_hat;  // τ̂_D = M₀ τ̂_MD
}

}  // namespace uuvsmc::observer
