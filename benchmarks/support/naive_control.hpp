/// @file
/// A deliberately naive second transcription of one control period — ESHSMO step [Paper, Eq. (12)], FSTSMC law
/// [Paper, Eq. (41)], allocation with saturation [docs/equations.md §4.4] — written from docs/equations.md with
/// dynamic-size Eigen types (Eigen::MatrixXd / VectorXd, so every temporary is a heap allocation), R(Θ) as the
/// product R_z R_y R_x of elementary rotations, C(ν) and D(ν) as full matrices, every function computing its
/// own trigonometry, J(η)⁻¹ by a numeric 6×6 inverse (LU) instead of the closed form, and B⁺ = Bᵀ(BBᵀ)⁻¹ by a
/// numeric inverse. It is what a direct reading of the paper gives; BM_ControlStepNaive measures it beside
/// BM_ControlStep, and the fixture checks that both give the same outputs to 1e-9 relative.
///
/// Only the settings the benchmark uses are supported: the FSTSMC v̂̇_f feed in kFiltered mode.
#pragma once

#include <Eigen/Dense>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace uuvsmc::bench::naive {

/// M, C(ν), D(ν), g(η) and f(ν, η) = C(ν)ν + D(ν)ν + g(η) [Paper, Eqs. (8)–(9)], Fossen's general forms.
class Model {
 public:
  explicit Model(const model::VehicleParams& params);
  [[nodiscard]] const Eigen::MatrixXd& M() const { return m_; }
  [[nodiscard]] const Eigen::MatrixXd& MInverse() const { return m_inv_; }
  [[nodiscard]] Eigen::VectorXd F(const Eigen::VectorXd& nu, const Eigen::VectorXd& eta) const;

 private:
  model::VehicleParams p_;
  Eigen::MatrixXd m_;
  Eigen::MatrixXd m_inv_;
};

/// J(η) = blockdiag(R, T) and J̇(η, ν) = blockdiag(R S(ω), Ṫ) [docs/equations.md §2].
[[nodiscard]] Eigen::MatrixXd Jacobian(const Eigen::VectorXd& eta);
[[nodiscard]] Eigen::MatrixXd JacobianDerivative(const Eigen::VectorXd& eta, const Eigen::VectorXd& nu);

class Observer {
 public:
  Observer(const Model& model, const observer::EshsmoGains& gains) : model_(model), g_(gains) {}
  void Reset(const Eigen::VectorXd& eta0, const Eigen::VectorXd& v_r0);
  void Step(const Eigen::VectorXd& eta, const Eigen::VectorXd& v_r, const Eigen::VectorXd& tau_applied, double dt);
  [[nodiscard]] const Eigen::VectorXd& v_f_hat() const { return v_f_hat_; }
  [[nodiscard]] const Eigen::VectorXd& tau_md_hat() const { return tau_md_hat_; }
  [[nodiscard]] const Eigen::VectorXd& v_f_hat_dot() const { return v_f_hat_dot_; }

 private:
  const Model& model_;
  observer::EshsmoGains g_;
  Eigen::VectorXd eta_hat_, v_r_hat_, v_f_hat_, tau_md_hat_, int_eta_, int_v_, v_f_hat_dot_;
};

class Controller {
 public:
  Controller(const Model& model, const control::FstsmcGains& gains) : model_(model), g_(gains) {}
  void Reset(const Eigen::VectorXd& first_v_f_hat_dot);
  /// τ_cmd at one sample: η, v_r measured; η_d, η̇_d, η̈_d; v̂_f, τ̂_MD, raw v̂̇_f from the observer.
  Eigen::VectorXd Compute(const Eigen::VectorXd& eta, const Eigen::VectorXd& v_r, const Eigen::VectorXd& eta_d,
                          const Eigen::VectorXd& eta_d_dot, const Eigen::VectorXd& eta_d_ddot,
                          const Eigen::VectorXd& v_f_hat, const Eigen::VectorXd& tau_md_hat,
                          const Eigen::VectorXd& v_f_hat_dot, double dt);

 private:
  const Model& model_;
  control::FstsmcGains g_;
  Eigen::VectorXd zeta_;
  Eigen::VectorXd filter_;
};

class Allocator {
 public:
  explicit Allocator(const model::ThrusterLayout& layout);
  /// u = sat(B_W⁺ τ) clipped to each thruster's [min_i, max_i], τ_applied = B u.
  void Allocate(const Eigen::VectorXd& tau, Eigen::VectorXd* u, Eigen::VectorXd* tau_applied) const;

 private:
  Eigen::MatrixXd b_;
  Eigen::MatrixXd b_pinv_;
  Eigen::VectorXd min_;
  Eigen::VectorXd max_;
};

}  // namespace uuvsmc::bench::naive
