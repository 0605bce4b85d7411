#include "uuvsmc/control/stismc.hpp"

#include <cmath>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::control {
namespace {

[[nodiscard]] const StismcGains& Validated(const StismcGains& gains) {
  gains.Validate();
  return gains;
}

constexpr double kStaExponent = 0.5;  // ⌈σ⌋^½ of Levant's super-twisting algorithm [docs/baselines.md §2.1]

}  // namespace

Stismc::Stismc(const model::Vehicle& vehicle, const StismcGains& gains)
    : vehicle_(vehicle), gains_(Validated(gains)), feed_(gains.vf_dot_mode, gains.vf_dot_filter_time_constant) {}

void Stismc::Reset(const ControlInput& first) noexcept {
  nu_.setZero();  // ν(0) = 0 [docs/baselines.md §3.2]
  nu_used_.setZero();
  epsilon_.setZero();
  feed_.Reset(first.estimate.v_f_hat_dot);
  vf_dot_used_ = gains_.vf_dot_mode == VfDotMode::kOmit ? Vector6::Zero() : first.estimate.v_f_hat_dot;
  e_ = PoseError(first.eta, first.ref.eta_d);
  Vector6 e_dot_hat = Vector6::Zero();
  model::KinematicsTerms kin;
  if (model::ComputeKinematics(first.eta, first.v_r, &kin) == StepStatus::kOk) {
    e_dot_hat = kin.j * first.v_r + first.estimate.v_f_hat - first.ref.eta_d_dot;
  }
  if (gains_.variant == StismcGains::Variant::kIsm) {
    // ε(0) = −Λ⁻²(ė̂(0) + 2Λe(0)), so that σ(0) = 0: no reaching phase [docs/baselines.md §2.4, §3.2].
    const Vector6 lambda_sq = gains_.lambda.cwiseProduct(gains_.lambda);
    epsilon_ = -(e_dot_hat + 2.0 * gains_.lambda.cwiseProduct(e_)).cwiseQuotient(lambda_sq);
  }
  epsilon_used_ = epsilon_;
  if (gains_.variant == StismcGains::Variant::kPaperLike) {
    sigma_ = e_dot_hat + gains_.C.cwiseProduct(e_);
  } else {
    sigma_ = e_dot_hat + 2.0 * gains_.lambda.cwiseProduct(e_) +
             gains_.lambda.cwiseProduct(gains_.lambda).cwiseProduct(epsilon_);
  }
}

StepStatus Stismc::Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0) || !IsFinite(in)) return StepStatus::kNonFinite;
  model::KinematicsTerms kin;
  const StepStatus kinematics_status = model::ComputeKinematics(in.eta, in.v_r, &kin);
  if (kinematics_status != StepStatus::kOk) return kinematics_status;

  const Vector6 e = PoseError(in.eta, in.ref.eta_d);                                // [Paper, Eq. (34)]
  const Vector6 e_dot_hat = kin.j * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;  // [Paper, Eq. (35)]
  const bool paper_like = gains_.variant == StismcGains::Variant::kPaperLike;
  const Vector6& lambda = gains_.lambda;
  const Vector6 lambda_sq = lambda.cwiseProduct(lambda);

  Vector6 sigma;
  Vector6 surface_feedback;  // the derivative of σ − ė̂ along the nominal motion
  if (paper_like) {
    sigma = e_dot_hat + gains_.C.cwiseProduct(e);      // s = ė̂ + C e [docs/baselines.md §3.3]
    surface_feedback = gains_.C.cwiseProduct(e_dot_hat);  // C ė̂
  } else {
    sigma = e_dot_hat + 2.0 * lambda.cwiseProduct(e) + lambda_sq.cwiseProduct(epsilon_);  // [docs/baselines.md §3.2]
    surface_feedback = 2.0 * lambda.cwiseProduct(e_dot_hat) + lambda_sq.cwiseProduct(e);  // 2Λė̂ + Λ²e
  }

  Vector6 feed_next;
  const Vector6 vf_dot = feed_.Evaluate(in.estimate.v_f_hat_dot, dt, &feed_next);  // docs/equations.md §6.2 item 2

  // J̇v_r + v̂̇_f − η̈_d + (surface terms) + k₁⌈σ⌋^½ + ν [docs/baselines.md §3.2].
  const Vector6 bracket = kin.j_dot * in.v_r + vf_dot - in.ref.eta_d_ddot + surface_feedback +
                          gains_.k1.cwiseProduct(SignedPow<kDof>(sigma, kStaExponent)) + nu_;
  const Matrix6& m0 = vehicle_.mass_matrix();
  const Vector6 tau =
      vehicle_.F(in.v_r, in.eta) - m0 * in.estimate.tau_md_hat - m0 * (kin.j_inv * bracket);  // docs/baselines.md §3.2
  if (!tau.allFinite()) return StepStatus::kNonFinite;

  // ν̇ = k₂ sgn(σ) and ε̇ = e, explicit Euler over the control period [docs/baselines.md §3.2, §3.6].
  nu_used_ = nu_;
  epsilon_used_ = epsilon_;
  nu_ += dt * gains_.k2.cwiseProduct(Sgn<kDof>(sigma));
  if (!paper_like) epsilon_ += dt * e;
  feed_.Commit(feed_next);
  sigma_ = sigma;
  e_ = e;
  vf_dot_used_ = vf_dot;
  *tau_out = tau;
  return StepStatus::kOk;
}

}  // namespace uuvsmc::control
