#include "uuvsmc/verify/assumptions.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

namespace uuvsmc::verify {

Vector6 RestoringStiffness(const model::VehicleParams& p) noexcept {
  // g = [−(W − B) f; f × a] with f = Rᵀe_z = (−sθ, cθ sφ, cθ cφ) and a = W r_G − B r_B (model/vehicle.cpp): at
  // η = 0, ∂f/∂φ = e_y and ∂f/∂θ = −e_x, so ∂g₄/∂φ = (e_y × a)ₓ = a_z and ∂g₅/∂θ = −(e_x × a)_y = a_z; the force
  // part has no diagonal term (∂g₁/∂x = ∂g₂/∂y = ∂g₃/∂z = 0) and g does not depend on ψ.
  const double a_z = p.weight * p.r_g[2] - p.buoyancy * p.r_b[2];
  Vector6 g = Vector6::Zero();
  g[3] = a_z;
  g[4] = a_z;
  return g;
}

namespace {

/// ‖[0 1; −k, −d]‖₂ (the largest singular value).
double BlockNorm(double k, double d) noexcept {
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -k, -d;
  return Eigen::JacobiSVD<Eigen::Matrix2d>(a).singularValues()(0);
}

}  // namespace

double DeriveLipschitz(const model::Vehicle& vehicle) noexcept {
  const Vector6 g = RestoringStiffness(vehicle.params());
  const Matrix6& m = vehicle.mass_matrix();
  double best = 0.0;
  for (int i = 0; i < kDof; ++i) {
    best = std::max(best, BlockNorm(g[i] / m(i, i), vehicle.params().linear_damping(i, i) / m(i, i)));
  }
  return best;
}

namespace {

/// The per-DOF rate bounds of the current and of M⁻¹τ̇_D (the computation DeriveXdot2Bound always did).
void RateComponents(const model::Vehicle& vehicle, const scenario::Scenario& scenario, Vector6* current_out,
                    Vector6* inertial_out) noexcept {
  const Matrix6& m = vehicle.mass_matrix();
  Vector6 current;
  Vector6 disturbance;  // |τ̇_D,j| ≤ |A_j ω_j|
  for (int i = 0; i < kDof; ++i) {
    current[i] = std::fabs(scenario.current.amplitude[i] * scenario.current.frequency[i]);
    disturbance[i] = std::fabs(scenario.disturbance.amplitude[i] * scenario.disturbance.frequency[i]);
  }
  // |(M⁻¹τ̇_D)_i| ≤ Σ_j |(M⁻¹)_ij| |τ̇_D,j|. A diagonal M (the paper's vehicle) divides by M_ii, exactly as
  // before; otherwise the elementwise |M⁻¹| times the bound vector (sharper than ‖M⁻¹‖₂ times its norm).
  const bool diagonal = (m - Matrix6(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
  Vector6 inertial;
  if (diagonal) {
    for (int i = 0; i < kDof; ++i) inertial[i] = disturbance[i] / m(i, i);
  } else {
    inertial = vehicle.mass_matrix_inverse().cwiseAbs() * disturbance;
  }
  *current_out = current;
  *inertial_out = inertial;
}

}  // namespace

double DeriveXdot2Bound(const model::Vehicle& vehicle, const scenario::Scenario& scenario) noexcept {
  Vector6 current;
  Vector6 inertial;
  RateComponents(vehicle, scenario, &current, &inertial);
  double sum = 0.0;
  for (int i = 0; i < kDof; ++i) sum += current[i] * current[i] + inertial[i] * inertial[i];
  return std::sqrt(sum);
}

std::array<double, 12> DeriveXdot2ComponentBounds(const model::Vehicle& vehicle,
                                                  const scenario::Scenario& scenario) noexcept {
  Vector6 current;
  Vector6 inertial;
  RateComponents(vehicle, scenario, &current, &inertial);
  std::array<double, 12> out{};
  for (int i = 0; i < kDof; ++i) {
    out[i] = current[i];
    out[kDof + i] = inertial[i];
  }
  return out;
}

std::array<double, 12> DeriveE2Initial(const model::Vehicle& vehicle, const scenario::Scenario& scenario) noexcept {
  const Vector6 v_f0 = scenario.current.Evaluate(0.0);
  const Vector6 tau_md0 = vehicle.mass_matrix_inverse() * scenario.disturbance.Evaluate(0.0);
  std::array<double, 12> out{};
  for (int i = 0; i < kDof; ++i) {
    out[i] = std::fabs(v_f0[i]);
    out[kDof + i] = std::fabs(tau_md0[i]);
  }
  return out;
}

void DeriveObserverAssumptions(const model::Vehicle& vehicle, const scenario::Scenario& scenario,
                               CertifyAssumptions* out) {
  out->xdot2_bound = DeriveXdot2ComponentBounds(vehicle, scenario);
  out->e2_initial = DeriveE2Initial(vehicle, scenario);
  out->angular_rate_bound = kDefaultAngularRateBound;
  out->provenance.push_back(fmt::format(
      "xdot2_bound = [{}]: derived from scenario {}: |A w| of the current (channels 0-5) and |M^-1| |A w| of the "
      "disturbance (channels 6-11)",
      fmt::join(out->xdot2_bound, ", "), scenario.name));
  out->provenance.push_back(fmt::format(
      "e2_initial = [{}]: derived from scenario {}: |v_f(0)| and |M^-1 tau_D(0)| (the observer starts at "
      "x2_hat(0) = 0)",
      fmt::join(out->e2_initial, ", "), scenario.name));
  out->provenance.push_back(fmt::format(
      "angular_rate_bound = {} rad/s: assumed (||omega||_2 of the body rate; not derived: the reference's rates do "
      "not bound the vehicle's)",
      out->angular_rate_bound));
}

DerivedAssumptions DeriveAssumptions(const model::Vehicle& vehicle, const scenario::Scenario& scenario) {
  DerivedAssumptions out;
  BoundAssumptions& a = out.assumptions;
  a.lipschitz = DeriveLipschitz(vehicle);
  a.xdot2_bound = DeriveXdot2Bound(vehicle, scenario);
  out.provenance = {
      fmt::format("weights = lambda1 {}, lambda2 {}: default (docs/verification.md Options)", a.weights.lambda1,
                  a.weights.lambda2),
      fmt::format("lipschitz = {}: largest spectral norm over DOF of [0 1; -G_ii/M_ii, -D_ii/M_ii] of the vehicle "
                  "(G = restoring stiffness at eta = 0, M = M_RB + M_A, D = linear damping)",
                  a.lipschitz),
      fmt::format("xdot2_bound = {}: ||[|A w| of the current; |M^-1| |A w| of the disturbance]|| of scenario {} "
                  "(|A w| / M_ii for a diagonal M)",
                  a.xdot2_bound, scenario.name),
      fmt::format("sgn_integral_bound = {} s: default", a.sgn_integral_bound),
      fmt::format("e2_bound_assumed = {}: default", a.e2_bound_assumed),
      fmt::format("gamma_dot_bound = {}: default", a.gamma_dot_bound),
      fmt::format("kappa_fraction = {}: default", a.kappa_fraction),
  };
  return out;
}

}  // namespace uuvsmc::verify
