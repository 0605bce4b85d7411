/// @file
/// The vehicle- and scenario-dependent constants of the bounds (BoundAssumptions), derived from the vehicle and
/// the scenario in use instead of the paper's defaults, each with a line saying where it came from
/// (docs/verification.md "Vehicle-derived assumptions").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"

namespace uuvsmc::verify {

/// BoundAssumptions with L_k and M_D derived, the other constants at their defaults, and one provenance line per
/// constant ("lipschitz = 6.094565615624448: …"), in the order of BoundAssumptions' fields.
struct DerivedAssumptions {
  BoundAssumptions assumptions;
  std::vector<std::string> provenance;
};

/// The restoring stiffness G_ii = ∂g_i/∂η_i at η = 0 of g(η) [Fossen 2011, Eq. (4.6)] (model::Vehicle::Restoring),
/// exactly: with a = W r_G − B r_B, G = diag(0, 0, 0, a_z, a_z, 0) (N/m for x, y, z; N·m/rad for φ, θ, ψ).
[[nodiscard]] Vector6 RestoringStiffness(const model::VehicleParams& params) noexcept;

/// L_k of Assumption 5: the largest spectral norm over the DOF of the per-DOF linearisation
/// [0 1; −G_ii/M_ii, −D_ii/M_ii] of (η_i, v_i) at x₁ = 0 (M = M_RB + M_A, D the linear damping), 1/s.
[[nodiscard]] double DeriveLipschitz(const model::Vehicle& vehicle) noexcept;

/// M_D ≥ ‖ẋ₂‖ of eq. (23): ‖[v̇_f; τ̇_MD]‖ with |v̇_f,i| ≤ |A_i ω_i| of the current and, for the disturbance
/// (a Signal6 term A sin(ωt + p), or A sin(ωt + p) sin(ωt + q) whose derivative is A ω sin(2ωt + p + q)),
/// |τ̇_MD,i| ≤ Σ_j |(M⁻¹)_ij| |A_j ω_j|: |A_i ω_i|/M_ii for a diagonal M (computed so, bit for bit), the elementwise
/// |M⁻¹| times the bound vector otherwise; as docs/verification.md states it; 1/s·(m/s, m/s²).
[[nodiscard]] double DeriveXdot2Bound(const model::Vehicle& vehicle, const scenario::Scenario& scenario) noexcept;

/// The per-channel rates δᵢ ≥ sup|ẋ₂,ᵢ| whose Euclidean norm DeriveXdot2Bound is (the same numbers, in the
/// observer's channel order): channels 0…5 |A_i ω_i| of the current v_f, channels 6…11 the bound on |τ̇_MD,i| (the
/// disturbance's |A_j ω_j| through M⁻¹ as in DeriveXdot2Bound). Certify mode's default
/// CertifyAssumptions::xdot2_bound.
[[nodiscard]] std::array<double, 12> DeriveXdot2ComponentBounds(const model::Vehicle& vehicle,
                                                                const scenario::Scenario& scenario) noexcept;

/// |e₂,ᵢ(0)| = |x₂,ᵢ(0)| with the observer's x̂₂(0) = 0 (docs/equations.md §5.2 [A]): |v_f,i(0)| of the current and
/// |(M⁻¹τ_D(0))_i| of the disturbance, at t = 0 of the scenario (exact values, not bounds). Certify mode's default
/// CertifyAssumptions::e2_initial.
[[nodiscard]] std::array<double, 12> DeriveE2Initial(const model::Vehicle& vehicle,
                                                     const scenario::Scenario& scenario) noexcept;

/// rad/s; the default of CertifyAssumptions::angular_rate_bound, ‖ω‖₂ of the body angular velocity. An assumption
/// (provenance "assumed"): nothing in the vehicle or the scenario bounds ω (the reference's rates bound ω_d, not the
/// vehicle's ω); 1 rad/s is several times the rates of the built-in missions.
inline constexpr double kDefaultAngularRateBound = 1.0;

/// Sets xdot2_bound, e2_initial (derived above) and angular_rate_bound (the default) of *out and appends their
/// provenance lines.
void DeriveObserverAssumptions(const model::Vehicle& vehicle, const scenario::Scenario& scenario,
                               CertifyAssumptions* out);

/// Both, with the provenance lines. The paper's vehicle and paper-s2 give L_k = 6.094566… and M_D = 0.028581…, the
/// defaults of BoundAssumptions rounded; `uuvsmc verify` and `tune` use the derived values for every vehicle, the
/// paper's included (its verdicts are those of the defaults: docs/verification.md "Vehicle-derived assumptions").
[[nodiscard]] DerivedAssumptions DeriveAssumptions(const model::Vehicle& vehicle, const scenario::Scenario& scenario);

}  // namespace uuvsmc::verify
