/// @file
/// Physical parameters of a 6-DOF underwater vehicle in Fossen's form [Paper, Sec. 2 and 5.1], [Fossen 2011].
#pragma once

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::model {

/// Parameters of M ν̇_r + C(ν_r)ν_r + D(ν_r)ν_r + g(η) = τ [Paper, Eq. (8)]. SI units; body frame B (x forward,
/// y starboard, z down) with origin CO; inertial frame N is NED. Hydrodynamic matrices are the *positive* matrices
/// that appear in (8) (docs/equations.md §3.1, register item 10): M_A = −diag(X_u̇, …), D_L = −diag(X_u, …).
struct VehicleParams {
  double mass{0.0};                         ///< m, kg
  Matrix3 inertia_cg{Matrix3::Zero()};      ///< I_g, inertia about the CG expressed in B, kg·m²
  Vector3 r_g{Vector3::Zero()};             ///< r_G, CG position in B from CO, m
  Vector3 r_b{Vector3::Zero()};             ///< r_B, CB position in B from CO, m
  double weight{0.0};                       ///< W = m g, N
  double buoyancy{0.0};                     ///< buoyancy force (Fossen's B), N
  Matrix6 added_mass{Matrix6::Zero()};      ///< M_A, symmetric positive semi-definite, kg and kg·m
  Matrix6 linear_damping{Matrix6::Zero()};  ///< D_L, dissipative: D_L + D_Lᵀ ⪰ 0 (N·s/m, N·m·s/rad)
  Vector6 quadratic_damping{Vector6::Zero()};  ///< diagonal d_N of D_N(ν) = diag(d_N,i |ν_i|), ≥ 0
  double gravity{9.81};  ///< g, m/s²: only the default of W = m g when a vehicle file gives no weight

  /// Throws InputError naming the first invalid field: mass, weight, buoyancy must be positive and finite, I_g
  /// symmetric positive definite, M_A symmetric positive semi-definite, D_L dissipative (D_L + D_Lᵀ ⪰ 0, so every
  /// diagonal entry ≥ 0), d_N ≥ 0, g positive, all finite.
  void Validate() const;

  /// The paper's platform [Paper, Sec. 5.1]; W = B = m g with g = 9.81 m/s² (docs/equations.md §3.2, item 11).
  [[nodiscard]] static VehicleParams Paper();

  /// The BlueROV2 in its Heavy configuration, from von Benzon et al. 2022, Table A1 (docs/vehicles.md
  /// "bluerov2-heavy" lists each number's source and the readings taken).
  [[nodiscard]] static VehicleParams BlueRov2Heavy();
};

/// A relative perturbation of named fields (docs/vehicles.md "Model mismatch"): Apply(p) scales each field of p by
/// (1 + r), r > −1: mass (the inertial mass only; W and B unchanged), inertia_cg, added_mass, linear_damping and
/// quadratic_damping (whole matrices and vectors).
struct VehiclePerturbation {
  double mass{0.0};
  double inertia{0.0};
  double added_mass{0.0};
  double linear_damping{0.0};
  double quadratic_damping{0.0};

  [[nodiscard]] bool any() const noexcept {
    return mass != 0.0 || inertia != 0.0 || added_mass != 0.0 || linear_damping != 0.0 || quadratic_damping != 0.0;
  }
  /// @throws InputError ("plant_perturbation.<field>", value, "a finite number > -1") for a ratio out of range.
  void Validate() const;
  /// p with each field scaled by (1 + r); validates this perturbation and the result.
  [[nodiscard]] VehicleParams Apply(const VehicleParams& p) const;
};

}  // namespace uuvsmc::model
