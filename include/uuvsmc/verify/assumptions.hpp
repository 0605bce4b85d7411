/// @file
/// The vehicle- and scenario-dependent constants of the bounds (BoundAssumptions), derived from the vehicle and
/// the scenario in use instead of the paper's defaults, each with a line saying where it came from
/// (docs/verification.md "Vehicle-derived assumptions").
#pragma once

#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/bounds.hpp"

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

/// Both, with the provenance lines. The paper's vehicle and paper-s2 give L_k = 6.094566… and M_D = 0.028581…, the
/// defaults of BoundAssumptions rounded; `uuvsmc verify` and `tune` use the derived values for every vehicle, the
/// paper's included (its verdicts are those of the defaults: docs/verification.md "Vehicle-derived assumptions").
[[nodiscard]] DerivedAssumptions DeriveAssumptions(const model::Vehicle& vehicle, const scenario::Scenario& scenario);

}  // namespace uuvsmc::verify
